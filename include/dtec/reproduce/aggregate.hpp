#pragma once
/// From the runs' metrics to each figure's numbers: means and 95% confidence
/// intervals over seeds, per round (Figs. 4, 6) or per setting over each
/// run's last rounds (Figs. 5, 7-10, the gap to the oracle). Written as
/// CSVs; the plots and the report read the same numbers.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dtec/experiment/round_metrics.hpp"
#include "dtec/reproduce/plan.hpp"
#include "dtec/reproduce/stats.hpp"

namespace dtec::reproduce {

/// Means over a run's last rounds, then over seeds.
struct Tail {
  MeanCi reward, latency_ms, delivery_rate, qoe, hfqoe;
  MeanCi greedy_reward;  ///< the greedy actions' reward on the same slots
  MeanCi delivered_latency_ms, p95_latency_ms;
  /// Per-user fairness, per round (metrics.csv): Jain's index of the users'
  /// delivered fractions, users starved, the longest starvation (slots).
  /// Not in the aggregate.csv files (their columns stay as they were):
  /// fig8/fairness.csv has them.
  MeanCi jain_delivered, starved_users, longest_starvation_slots;
};

/// A sweep algorithm run again with [fairness] mode = `mode` (profile key
/// reproduce.sweeps.fairness): a series of its own beside the plain one.
struct FairSeries {
  std::string algorithm;
  FairnessMode mode = FairnessMode::kGuarantee;
  std::vector<Tail> tail;     ///< [value]
  /// The price of fairness: this series' tail reward minus the plain
  /// (reward-maximising) one's, paired by seed, [value].
  std::vector<MeanCi> price;
  std::size_t plain = 0;      ///< the plain series: index into SweepResult::algorithms
};

/// One swept parameter: every algorithm at every value.
struct SweepResult {
  SweepParameter parameter;
  std::vector<double> values;
  std::vector<std::string> algorithms;
  std::vector<std::vector<Tail>> tail;                ///< [algorithm][value]
  std::vector<std::vector<std::vector<double>>> raw;  ///< [algorithm][value][seed] tail reward
  std::vector<std::vector<MeanCi>> curves;            ///< Fig. 6: [value][round], reward
  std::vector<FairSeries> fair = {};                  ///< Figs. 7-10's fairness variants
};

struct GapRow {
  std::string algorithm;
  MeanCi reward;
  MeanCi gap;          ///< oracle − algorithm, paired by seed
  double gap_percent;  ///< gap.mean / oracle's mean reward
  /// causal − algorithm, paired by seed: the part of the gap that a policy
  /// without the current fading can still close (when causal ran).
  std::optional<MeanCi> causal_gap = std::nullopt;
  bool deployable = false;  ///< the registry's: uses only what the DTEC knows
};

struct Aggregates {
  int curve_rounds = 0, curve_tail_rounds = 0, sweep_tail_rounds = 0;
  std::vector<std::string> curve_algorithms;
  std::vector<std::vector<MeanCi>> fig4;  ///< [algorithm][round], reward
  std::vector<Tail> fig5;                 ///< [algorithm]
  std::vector<GapRow> gaps;               ///< empty without the oracle among the curves
  std::vector<SweepResult> sweeps;        ///< in SweepParameter order
  std::optional<nlohmann::json> timing;   ///< Table IV (dtec bench --json), if measured

  const SweepResult* sweep(SweepParameter p) const;
  /// Index of an algorithm among curve_algorithms, or -1.
  int curve_index(const std::string& algorithm) const;
};

/// Every run's per-round metrics, by run id.
using RunData = std::map<std::string, std::vector<experiment::RoundMetrics>>;

/// Reads every run of the plan from runs_dir/ID/metrics.csv. InputError
/// naming the file if one is missing, unfinished (no summary.json), short or
/// malformed.
RunData load_runs(const Plan& plan, const std::filesystem::path& runs_dir);

/// The figures' numbers.
Aggregates aggregate(const Plan& plan, const RunData& data);

/// Writes figN/aggregate*.csv and figN/raw.csv, gap/aggregate.csv and
/// table4/table4.csv under out.
void write_aggregate_csvs(const Aggregates& a, const Plan& plan, const RunData& data,
                          const std::filesystem::path& out);

/// The folder and file stem of a swept parameter's figure: "fig6", "fig7",
/// "fig8", "fig8s" (users, resources scaled per user), "fig9", "fig10".
std::string sweep_figure(SweepParameter p);

/// How the plots and the report name a fairness variant's series:
/// "DT-Opt (fair)".
std::string fair_series_name(const std::string& display_name, FairnessMode mode);

/// The paper's symbol and unit of a swept parameter, for axes and tables.
std::string sweep_label(SweepParameter p);
/// A value as the plots show it (GHz, MHz, ms where that reads better).
double sweep_display_value(SweepParameter p, double v);

}  // namespace dtec::reproduce
