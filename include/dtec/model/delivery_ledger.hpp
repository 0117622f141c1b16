#pragma once
/// Each user's delivery history as the DTEC learns it from the users'
/// acknowledgements (docs/fairness.md): how many slots in a row it has gone
/// without a delivery, and the virtual queue of its delivery floor.
/// Preallocated: update() allocates nothing.
#include <span>
#include <vector>

#include "dtec/model/system.hpp"

namespace dtec::model {

class DeliveryLedger {
public:
  /// For `users` users; `delivery_floor` is ρ of the virtual queues.
  DeliveryLedger(int users, double delivery_floor);

  /// Forgets the history (start of a run).
  void reset();
  /// Adds one executed slot: which users received their FoV in time.
  /// The virtual queue of user k (Neely's, on a floor relative to the cell):
  /// Q_k ← max(0, Q_k + ρ·D̄ − d_k), d_k = 1 if delivered, D̄ the slot's
  /// mean of d over users. Σ_k (ρ·D̄ − d_k) ≤ 0, so the floor is always
  /// feasible; a queue grows only while its user falls behind the others.
  void update(const SlotOutcome& outcome);

  int users() const { return static_cast<int>(age_slots_.size()); }
  /// Consecutive slots, up to the last one, in which user k received nothing.
  int age_slots(int k) const { return age_slots_[static_cast<std::size_t>(k)]; }
  /// Q_k: user k's delivery deficit against the floor, in FoVs.
  double deficit(int k) const { return deficit_[static_cast<std::size_t>(k)]; }
  std::span<const int> age_slots() const { return age_slots_; }
  std::span<const double> deficits() const { return deficit_; }

  /// Full state, for checkpoints.
  struct State {
    std::vector<int> age_slots;
    std::vector<double> deficit;
  };
  State state() const { return {age_slots_, deficit_}; }
  /// std::invalid_argument on a wrong size, a negative age or deficit.
  void set_state(const State& s);

private:
  double floor_;
  std::vector<int> age_slots_;
  std::vector<double> deficit_;
};

}  // namespace dtec::model
