#pragma once
/// The scenarios profile's results: every controller in every world of
/// [reproduce.scenarios] (docs/scenarios.md). Per world: each controller's
/// tail means with 95% CIs over seeds, its gap to the oracle and its
/// difference to dt-opt, both paired by seed; dt-opt on the paper's twin
/// against dt-opt on each other twin estimator; the twin's desynchronisation;
/// and the statistics of the world's channel against Rayleigh fading, drawn
/// from its channel process directly (no run needed).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/reproduce/aggregate.hpp"
#include "dtec/reproduce/plan.hpp"
#include "dtec/reproduce/report.hpp"

namespace dtec::reproduce {

/// What the causal controller is in a world: it plans on the channel
/// process's distribution(), which is a bound only where that is all a
/// controller can know of the fading and the rest of the model is the one it
/// plans with. Under render contention the oracle, too, is a plan that knows
/// the load-dependence, not a proven bound (docs/oracle.md).
struct CausalNote {
  std::string short_text;  ///< for the controller's label: "bound", "not a bound", ...
  std::string text;        ///< the sentence of the report, after "The causal controller here"
  bool bound = true;
  bool oracle_bound = true;
  std::string oracle_short_text;  ///< the oracle's label where it is no bound
};
/// Read from the configuration (channel model, shadowing, blockage, render
/// contention), so that it stays right as the worlds change.
CausalNote causal_note(const Config& config);

/// The channel's statistics, pooled over users: the distribution of h_k on a
/// logarithmic grid and the autocorrelation of h_k over slot lags.
struct ChannelStats {
  int slots = 0;
  int users = 0;
  std::vector<double> x;            ///< grid of h, log-spaced
  std::vector<double> cdf, ccdf;    ///< P(h ≤ x), P(h > x), empirical
  std::vector<double> autocorrelation;  ///< lags 0..kChannelLags, mean over users
  double mean = 0;                  ///< E[h] (Rayleigh: 1)
  double deep_fade = 0;             ///< P(h < 0.1) (Rayleigh: 1 − e^{−0.1} ≈ 0.095)
};
inline constexpr int kChannelLags = 20;
inline constexpr int kChannelSlots = 4000;

/// Drives the world's channel process (world::make_channel_process) from
/// reset(seed) for `slots` slots.
ChannelStats channel_statistics(const Config& config, std::uint64_t seed = 1,
                                int slots = kChannelSlots);

/// One controller of one world.
struct ScenarioRow {
  std::string algorithm;
  std::optional<ChannelEstimator> estimator;  ///< dt-opt on another twin estimator
  std::string learner_profile;  ///< a learner with another agent profile (learner_profiles)
  std::string setting;
  std::string name;           ///< "DT-Opt (fitted twin)", "Causal", ... (the same in every world)
  std::string label;          ///< the name with the world's note: "Causal (not a bound)"
  bool learner = false;       ///< greedy and executed rewards differ
  bool deployable = false;
  MeanCi reward, greedy_reward, desync_ms, latency_ms, delivery_rate, hfqoe;
  std::optional<MeanCi> gap;        ///< oracle − this, paired by seed (oracle ran)
  std::optional<MeanCi> vs_dt_opt;  ///< this − dt-opt (paper twin), paired by seed
};

struct ScenarioResult {
  std::string name;
  std::string path;
  CausalNote causal;
  /// The profile's algorithms, then dt-opt per estimator, then the learners
  /// per learner profile.
  std::vector<ScenarioRow> rows;
  /// dt-opt (paper twin) − dt-opt (ESTIMATOR twin), paired by seed.
  std::vector<std::pair<ChannelEstimator, MeanCi>> twin_headlines;
  ChannelStats channel;
};

/// The row of `algorithm` on the paper's twin with the profile's
/// agent_profile (or with `learner_profile`), or null.
const ScenarioRow* find_row(const ScenarioResult& result, std::string_view algorithm,
                            std::string_view learner_profile = {});

/// "above", "below" or "inconclusive": the sign of a paired difference where
/// its 95% CI excludes 0, else inconclusive (also with one seed).
std::string_view difference_word(const MeanCi& d);

/// Every world's numbers (the runs' last scenario_tail_rounds rounds) and
/// channel statistics.
std::vector<ScenarioResult> aggregate_scenarios(const Plan& plan, const RunData& data);

/// scenarios/aggregate.csv, scenarios/raw.csv and per world
/// scenarios/NAME/channel_*.dat with its figure (channel.png, .svg, PDFs).
void write_scenario_outputs(const std::vector<ScenarioResult>& results, const Plan& plan,
                            const RunData& data, const std::filesystem::path& out);

/// dir/channel_distribution.dat, dir/channel_autocorrelation.dat and the
/// figure drawn from them (channel.png, .svg, -page.pdf, -column.pdf, .gp):
/// (a) P(h ≤ x) and (b) P(h > x) on log axes beside Exp(1), (c) the
/// autocorrelation over slot lags beside Rayleigh's. InputError if gnuplot fails.
void draw_channel_figure(const ScenarioResult& result, const std::filesystem::path& dir);

/// The per-world sections and the gap table (appended to a report with figures).
std::string scenario_sections_markdown(const std::vector<ScenarioResult>& results,
                                       const Plan& plan);
/// The learner profiles' sections (learner_profiles; empty without any):
/// each profile's learner against dt-opt's twins and the bound, and the
/// paper's learning claims (scenarios_learning.cpp).
std::string scenario_learning_markdown(const std::vector<ScenarioResult>& results,
                                       const Plan& plan);
/// REPORT.md of a profile with scenarios only.
std::string scenario_report_markdown(const std::vector<ScenarioResult>& results,
                                     const Plan& plan, const ReportContext& ctx);

}  // namespace dtec::reproduce
