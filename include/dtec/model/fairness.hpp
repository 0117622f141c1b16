#pragma once
/// Horizon-fair QoE (eqs. 9–11) over a configurable horizon: from the start
/// of the run (Algorithm 1's L(t), H(t)), a sliding window of slots, or the
/// current DT-update round. Preallocated: update() does not allocate.
#include <cstdint>
#include <span>
#include <vector>

#include "dtec/config/config.hpp"

namespace dtec::model {

/// Tracks H(t), L(t) and avgQoE_k(t) and gives hfQoE(t).
class HorizonFairness {
public:
  HorizonFairness(int users, FairnessHorizon horizon, int window_slots);

  /// Forgets the history (start of a run).
  void reset();
  /// Start of a DT-update round; clears the history for the round horizon.
  void begin_round();
  /// Adds one slot's per-user QoE and returns hfQoE(t) (eq. 9).
  double update(std::span<const double> qoe_per_user);
  /// hfQoE after the last update (1 before any).
  double value() const { return value_; }
  double highest() const { return highest_; }  ///< H(t)
  double lowest() const { return lowest_; }    ///< L(t)
  FairnessHorizon horizon() const { return horizon_; }
  /// Σ QoE_k over the horizon's slots, per user; and those slots. With
  /// lowest() and highest() they let a caller compute update()'s result for
  /// a hypothetical slot without copying the tracker (oracle::ExpectedReward).
  std::span<const double> sum_per_user() const { return sum_per_user_; }
  std::int64_t count() const { return count_; }

  /// Full state, for checkpoints.
  struct State {
    std::vector<double> sum_per_user;
    std::vector<double> window_qoe;  ///< ring of [slot][user] (window horizon)
    std::vector<double> window_max, window_min;
    std::int64_t count = 0;
    std::int64_t head = 0;
    double highest = 0, lowest = 0, value = 1;
  };
  State state() const;
  void set_state(const State& s);

private:
  int users_;
  FairnessHorizon horizon_;
  int window_;
  std::vector<double> sum_per_user_;
  std::vector<double> mean_scratch_;
  std::vector<double> window_qoe_, window_max_, window_min_;
  std::int64_t count_ = 0;  ///< slots in the horizon
  std::int64_t head_ = 0;   ///< next ring position (window horizon)
  double highest_ = 0, lowest_ = 0, value_ = 1;
};

}  // namespace dtec::model
