#pragma once
/// The run list of a reproduction: every (algorithm, setting, seed) that
/// Figs. 4-10 need, each run once even where figures share it, in a fixed
/// order, and its deterministic slicing into shards.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/profile.hpp"

namespace dtec::reproduce {

/// One run of the reproduction (a `dtec run` of its own, in runs/ID/).
struct RunItem {
  std::string id;          ///< directory name under runs/
  std::string algorithm;
  std::string setting;     ///< "base", "PARAMETER=VALUE",
                           ///< "PARAMETER=VALUE;fairness=MODE" (fairness_setting),
                           ///< "scenario=NAME" or "scenario=NAME;estimator=E" (scenario_setting)
  int rounds = 0;
  std::uint64_t seed = 0;
  Config config;
  double cost = 0;         ///< relative expected run time (scheduling only)
};

/// A setting of one swept parameter.
struct SweepPoint {
  SweepParameter parameter;
  double value;
  std::string setting;     ///< "alpha=0.5"
};

struct Plan {
  Profile profile;
  /// The table its algorithms are rows of: what builds, costs, names and
  /// draws them, from the runs to the report.
  registry::Registry policies;
  std::vector<RunItem> runs;           ///< distinct runs, most expensive first
  std::vector<SweepPoint> sweep_points;
  bool timing = false;                 ///< Table IV is measured (profile.timing_repetitions > 0)
  /// Run of (algorithm, setting, rounds, seed); figures look their data up here.
  const RunItem& find(const std::string& algorithm, const std::string& setting, int rounds,
                      std::uint64_t seed) const;
  std::map<std::string, std::size_t> index;  ///< lookup key -> runs[i]
};

/// "scenario=NAME;learner=PROFILE": a learner of a scenario with another agent profile.
std::string scenario_learner_setting(const std::string& scenario, const std::string& profile);
/// The setting of a scenario's run: "scenario=NAME", or for dt-opt with
/// another twin estimator "scenario=NAME;estimator=fitted".
std::string scenario_setting(const std::string& scenario,
                             std::optional<ChannelEstimator> estimator = std::nullopt);

/// The setting of a sweep run with [fairness] mode = MODE (a fairness
/// variant): "users=8;fairness=guarantee".
std::string fairness_setting(const std::string& setting, FairnessMode mode);

/// The plan of a profile whose algorithms are rows of `table`. Runs whose
/// configurations coincide (a sweep value that equals the base setting)
/// are run once.
Plan build_plan(const registry::Registry& table, const Profile& profile);

/// Slice I of N (1-based): the runs at positions I-1, I-1+N, ... of the plan's
/// order, so each shard gets a similar mix of long and short runs. Table IV's
/// timing goes with shard 1.
struct Shard {
  int index = 1;
  int count = 1;
};
std::vector<const RunItem*> shard_runs(const Plan& plan, Shard shard);
bool shard_has_timing(const Plan& plan, Shard shard);

/// Parses "I/N". InputError naming --shard.
Shard parse_shard(const std::string& text);

/// Algorithm of Fig. 6 (the paper sweeps its own algorithm's parameters).
inline constexpr const char* kProposedAlgorithm = policy::kFperCddpg;

}  // namespace dtec::reproduce
