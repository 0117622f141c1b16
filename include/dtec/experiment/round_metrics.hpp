#pragma once
/// One round's metrics (docs/model.md, "Metrics") and metrics.csv, the file
/// of one row per round. The columns are described once, in
/// metric_columns(): the writer, the reader, summary.json and the
/// reproduction's aggregates all go by that table.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace dtec::experiment {

/// One row of metrics.csv: means over the round's slots (and users), all
/// measured in the physical world except the twin_* columns. Plain data,
/// written to checkpoints as bytes.
struct RoundMetrics {
  int round = 0;
  double reward = 0;            ///< eq. (13), physical, of the executed actions
  /// eq. (13), physical, of the greedy actions on the same slots (same
  /// fading, biases and hfQoE horizon): a learner's reward without its
  /// exploration noise; equal to reward for every other policy.
  double greedy_reward = 0;
  double latency_ms = 0;        ///< mean T_k over users and slots (finite ones)
  double delivery_rate = 0;     ///< share of (user, slot) with T_k ≤ T_th
  /// mean T_k over the delivered (user, slot) pairs (T_k ≤ T_th); T_th in a
  /// round without one (delivered_latency_ms())
  double delivered_latency_ms = 0;
  /// nearest-rank 95th percentile of min(T_k, kLatencyCap_ms) over every
  /// (user, slot) pair, T_k = +∞ included (p95_latency_ms())
  double p95_latency_ms = 0;
  double qoe = 0;               ///< mean QoE_k per user
  double hfqoe = 0;             ///< hfQoE at the round's last slot
  double twin_reward = 0;       ///< eq. (13) in the twin (the learning signal)
  double desync_ms = 0;         ///< mean |T_k twin − T_k physical|
  double twin_latency_ms = 0;   ///< mean T_k predicted by the twin
  double qoe_penalty_rate = 0;  ///< share of (user, slot) with QoE_k < QoE_th
  double hfqoe_penalty_rate = 0;  ///< share of slots with hfQoE < hfQoE_th
  double rate_bias_true = 0;    ///< mean true ρ_R over users and slots
  double rate_bias_est = 0;     ///< mean DTEC estimate ρ̂_R
  double cpu_bias_true = 0;
  double cpu_bias_est = 0;
  int infinite_latencies = 0;   ///< (user, slot) pairs with T_k = +∞
  double critic_loss = 0;       ///< learners: mean critic loss of the round's updates
  double mean_abs_td = 0;       ///< learners: mean |δ|
  std::uint64_t updates = 0;    ///< learners: gradient updates in the round
  double actor_q = 0;           ///< learners: mean Q(s, μ(s)) of the round's updates
  // Per-user fairness (docs/model.md, "Outputs of a run"); users.csv has
  // each user's own numbers.
  /// Jain's index (jain_index) over users of each one's delivered fraction
  /// in the round
  double jain_delivered = 0;
  /// Jain's index over users of each one's mean QoE_k (negative means as 0,
  /// jain_qoe_share)
  double jain_qoe = 0;
  /// users that went fairness.starvation_slots slots or more in a row
  /// without a delivery at some slot of the round
  int starved_users = 0;
  /// the longest run of slots without a delivery of any user at any slot of
  /// the round (model::DeliveryLedger::age_slots), counted from its start
  /// even if that was in an earlier round
  int longest_starvation_slots = 0;
};

/// Where p95_latency_ms caps T_k (1000 s): +∞ (never delivered) must rank
/// above every finite latency yet be written as a finite number. Far above
/// the latencies of starved users (tens of seconds at K = 16), so a p95 at
/// the cap says "5% or more of the round's FoVs took ≥ 1000 s or never
/// arrived".
inline constexpr double kLatencyCap_ms = 1e6;

/// delivered_latency_ms of a round (docs/model.md, "Outputs of a run"): the
/// mean of the `delivered` pairs' T_k (their sum `delivered_sum_s`), in ms;
/// a round without a delivered FoV writes T_th, the largest latency a
/// delivered FoV can have, so that such a round never lowers a mean over
/// rounds (its delivery_rate is 0).
double delivered_latency_ms(double delivered_sum_s, int delivered, double deadline_s);

/// p95_latency_ms of a round (docs/model.md, "Outputs of a run"): the
/// nearest-rank 95th percentile, the ⌈0.95·n⌉-th smallest of the n values
/// min(T_k, kLatencyCap_ms) of `latencies_s` (+∞ allowed, NaN a bug), in
/// ms; 0 for n = 0. Reorders `latencies_s` in place and allocates nothing.
double p95_latency_ms(std::span<double> latencies_s);

/// One column of metrics.csv.
struct MetricColumn {
  /// How a cell is written (fixed, so that equal runs give equal bytes).
  enum class Format {
    kRound,    ///< the round, counted from 1 in the file (from 0 in RoundMetrics)
    kFixed,    ///< six decimals
    kGeneral,  ///< six significant digits (learner statistics span many magnitudes)
    kCount,    ///< an integer
  };
  std::string_view name;
  std::variant<int RoundMetrics::*, double RoundMetrics::*, std::uint64_t RoundMetrics::*> member;
  Format format;
  bool in_summary;  ///< summary.json gives its means over rounds
};

/// metrics.csv's columns, in file order (every member of RoundMetrics).
std::span<const MetricColumn> metric_columns();

/// The column of a real-valued member; std::logic_error if it has none.
const MetricColumn& metric_column(double RoundMetrics::*member);

/// metrics.csv text.
std::string metrics_csv(const std::vector<RoundMetrics>& rounds);

/// Reads metrics.csv text back (as metrics_csv writes it: same header, one
/// row per round from 1, finite numbers). InputError naming `name`, the line
/// and the column.
std::vector<RoundMetrics> parse_metrics_csv(std::string_view text, std::string_view name);

}  // namespace dtec::experiment
