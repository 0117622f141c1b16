#pragma once
/// Per-user fairness measures (docs/model.md, "Outputs of a run"): Jain's
/// index, and users.csv, one row per (round, user) beside metrics.csv.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/experiment/round_metrics.hpp"
#include "dtec/model/delivery_ledger.hpp"
#include "dtec/model/system.hpp"

namespace dtec::experiment {

/// Jain's fairness index (Σx)² / (K·Σx²) of K values x_k ≥ 0: 1 when every
/// user has the same, 1/K when one user has everything. A vector of zeros
/// (nobody received anything) and an empty one give 1: equal shares of
/// nothing are equal, and 0/0 must not reach a CSV as NaN.
/// std::invalid_argument for a negative or non-finite value.
double jain_index(std::span<const double> x);

/// A user's mean QoE_k as jain_qoe counts it: eq. (3) is negative where the
/// tiles get fewer bits than b_th, and Jain's index is defined on shares
/// x ≥ 0, so a negative mean counts as 0 (no quality).
inline double jain_qoe_share(double mean_qoe) { return mean_qoe > 0 ? mean_qoe : 0.0; }

/// One user's measures over one round: a row of users.csv. Plain data,
/// written to checkpoints as bytes.
struct UserRoundMetrics {
  /// share of the round's slots in which the user's FoV arrived (T_k ≤ T_th)
  double delivered_fraction = 0;
  double qoe = 0;  ///< the user's mean QoE_k over the round's slots
  /// the longest run of slots without a delivery seen in the round
  /// (model::DeliveryLedger::age_slots after each slot), a run that began
  /// in an earlier round counted whole
  std::int32_t longest_starvation_slots = 0;
};

/// One round's per-user sums: its users' rows and metrics.csv's fairness
/// columns. Allocates only when constructed.
class UserRoundAccumulator {
public:
  /// For `users` users; a user is starved in a round once it has gone
  /// `starvation_slots` slots in a row without a delivery
  /// (FairnessConfig::starvation_slots).
  UserRoundAccumulator(int users, int starvation_slots);
  /// Adds one executed slot: its physical outcome and the delivery ledger
  /// after it (which has counted the slot: its ages are the streaks up to
  /// and including it, from whichever round they began in).
  /// std::logic_error for another number of users.
  void add(const model::SlotOutcome& physical, const model::DeliveryLedger& ledger);
  /// Sets the round's jain_delivered, jain_qoe, starved_users and
  /// longest_starvation_slots in `m`, and the users' rows (rows()); resets
  /// the sums.
  void finish(RoundMetrics& m);
  /// The users' rows of the last finish(), user k at [k].
  std::span<const UserRoundMetrics> rows() const { return rows_; }

private:
  int starvation_slots_;
  int slots_ = 0;
  /// Per user, reset by finish(): slots delivered, Σ QoE_k, the largest
  /// ledger age seen.
  std::vector<int> delivered_, longest_;
  std::vector<double> qoe_;
  std::vector<UserRoundMetrics> rows_;
  std::vector<double> shares_;  ///< one value per user, for jain_index
};

/// users.csv text: header round,user,delivered_fraction,qoe,
/// longest_starvation_slots, then `rows` in order ([round·users + k]),
/// round and user counted from 1, reals with six decimals as metrics.csv.
/// std::logic_error if rows.size() is not a multiple of `users`.
std::string users_csv(std::span<const UserRoundMetrics> rows, int users);

/// Reads users.csv text back (as users_csv writes it, `users` rows per
/// round in order, finite numbers). InputError naming `name`, the line and
/// the column.
std::vector<UserRoundMetrics> parse_users_csv(std::string_view text, std::string_view name,
                                              int users);

}  // namespace dtec::experiment
