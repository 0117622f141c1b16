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
};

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
