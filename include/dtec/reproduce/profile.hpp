#pragma once
/// A reproduction profile (configs/reproduce/NAME.toml): how many rounds and
/// seeds each figure gets, the sweep grids, and any configuration keys that
/// override the base configuration. The file is a configuration file plus a
/// [reproduce] table, so overrides are checked by the configuration reader.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/registry/registry.hpp"

namespace dtec::reproduce {

/// A swept parameter, in the order of the paper's figures.
enum class SweepParameter {
  kAlpha,            ///< β1, degree of prioritisation (Fig. 6a)
  kBeta,             ///< β2, importance-sampling correction (Fig. 6b)
  kMu,               ///< μ, freshness discount (Fig. 6c)
  kDeadline,         ///< T_th (Fig. 7a)
  kHfqoeThreshold,   ///< hfQoE_th (Fig. 7b)
  kCompressionRatio, ///< ω (Fig. 7c)
  kUsers,            ///< K (Fig. 8), the cell's budgets B_max, f_max fixed (the paper)
  /// K (Fig. 8s) with B_max and f_max scaled per user ([system]
  /// resource_scaling = "per_user"): more users, not a fuller cell.
  kUsersScaled,
  kCpuMax,           ///< f_max (Fig. 9)
  kBandwidthMax,     ///< B_max (Fig. 10)
};
inline constexpr int kSweepParameters = 10;

/// The profile key of a parameter ("alpha", "deadline_s", ...).
std::string_view sweep_key(SweepParameter p);

struct SweepGrid {
  SweepParameter parameter;
  std::vector<double> values;
};

/// A world of a scenarios profile: a complete configuration file
/// (configs/scenarios/NAME.toml) that `dtec run --config` takes as it is.
struct Scenario {
  std::string name;  ///< the file's stem, as the report and the settings name it
  std::string path;  ///< as resolved (relative to the profile's folder)
  std::string text;  ///< its contents (stored with shard outputs)
  /// The scenario's file over the defaults, then the profile's own sections
  /// and `--set` on top.
  Config config;
};

struct Profile {
  std::string name;              ///< as given to --profile
  std::string path;              ///< the profile file
  std::string text;              ///< its contents (stored with shard outputs)
  std::string base_config_path;  ///< as resolved when the profile was read
  std::string base_config_text;
  std::vector<std::string> overrides;  ///< `--set` keys, applied after the profile's own
  Config config;                 ///< base configuration with the profile's and --set's keys
  std::string description;
  std::string agent_profile;     ///< [agent.NAME] every learner uses
  int checkpoint_every = 0;
  int timing_repetitions = 0;    ///< Table IV: timed updates per row (0: no Table IV)

  // Figs. 4 and 5 and the gap table: every algorithm on the base setting
  // (empty in a profile of sweeps only).
  int curve_rounds = 0;
  int curve_tail_rounds = 0;     ///< window of the per-run means (Fig. 5, gap table)
  std::vector<std::uint64_t> curve_seeds;
  std::vector<std::string> curve_algorithms;

  // Figs. 6-10: one parameter changed at a time.
  int sweep_rounds = 0;
  int sweep_tail_rounds = 0;
  std::vector<std::uint64_t> sweep_seeds;
  std::vector<std::string> sweep_algorithms;  ///< Figs. 7-10; Fig. 6 is FPER-CDDPG's
  std::vector<SweepGrid> grids;               ///< in SweepParameter order, absent ones omitted
  /// [reproduce.sweeps] fairness and fairness_algorithms: these sweep
  /// algorithms again at every value of Figs. 7-10, once per mode, with
  /// [fairness] mode set to it (their own series, paired by seed with the
  /// reward-maximising runs: the price of fairness).
  std::vector<FairnessMode> sweep_fairness;
  std::vector<std::string> fairness_algorithms;

  // [reproduce.scenarios]: every controller in every world (docs/scenarios.md).
  // A profile needs at least one of curves, sweeps and scenarios.
  std::vector<Scenario> scenarios;            ///< in the profile's order
  int scenario_rounds = 0;
  int scenario_tail_rounds = 0;
  std::vector<std::uint64_t> scenario_seeds;
  std::vector<std::string> scenario_algorithms;
  /// dt-opt again, once per estimator, with [twin] channel_estimator set to it.
  std::vector<ChannelEstimator> scenario_estimators;
  /// The learners among the algorithms again with each of these agent
  /// profiles (`learner_profiles`; their runs' agent_profile section is
  /// that profile's).
  std::vector<std::string> scenario_learner_profiles;

  /// Figs. 4-10: the curves, the sweeps or both.
  bool has_figures() const { return !curve_algorithms.empty() || !grids.empty(); }
};

/// Scenario files' texts by resolved path: what `dtec merge` reads from shard
/// outputs instead of the files (empty: read the files).
using StoredFiles = std::map<std::string, std::string>;

/// Finds a profile by name (configs/reproduce/NAME.toml, looked up in the
/// working directory, then in the source tree dtec was built from) or by
/// path (anything ending in .toml). InputError if there is none.
std::filesystem::path find_profile(const std::string& name_or_path);

/// Reads a profile file and its base configuration, then applies
/// `overrides` (`--set section.key=value`, configuration keys only; a sweep
/// still sets its own parameter). InputError naming the file, line and key,
/// also for an algorithm that is not a name of `table`.
Profile load_profile(const registry::Registry& table, const std::string& name_or_path,
                     const std::vector<std::string>& overrides = {});

/// The same from stored texts (what `dtec merge` reads from shard outputs).
Profile parse_profile(const registry::Registry& table, const std::string& name,
                      const std::string& path, const std::string& text,
                      const std::string& base_config_path, const std::string& base_config_text,
                      const std::vector<std::string>& overrides = {},
                      const StoredFiles& scenario_files = {});

}  // namespace dtec::reproduce
