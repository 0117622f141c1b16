#pragma once
/// One row of the policy registry: everything the rest of the program knows
/// about an algorithm, so that a new one is a class plus a row
/// (registry::Registry, docs/extending.md).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "dtec/config/config.hpp"
#include "dtec/policy/decision_context.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/policy/policy_options.hpp"
#include "dtec/replay/replay_config.hpp"

namespace dtec::policy {

/// How an algorithm's curves and markers look in the figures (gnuplot).
struct PlotStyle {
  const char* color = "#777777";  ///< "#RRGGBB"; the built-ins use Okabe-Ito colours
  int dash = 1;                   ///< gnuplot dashtype
  int point = 7;                  ///< gnuplot pointtype of the sweep figures' markers
};

/// Whether and when a policy trains.
enum class Training {
  kNone,       ///< a fixed rule or a solver
  kContinual,  ///< every slot of every round (Algorithm 1)
  kOffline,    ///< on the first agent.offline_rounds rounds of twin data, then frozen
};

struct PolicyInfo;

/// Builds the policy of a deployable row `self` for a run: from the
/// configuration and the run's options only. It decides on a
/// DecisionContext, so it cannot read the world.
using PolicyFactory = std::unique_ptr<Policy> (*)(const PolicyInfo& self, const Config& config,
                                                  const PolicyOptions& options);

/// Builds the policy of a row that is not deployable (a bound): it also
/// receives the physical world's truth of the environment it will run in.
using TruthPolicyFactory = std::unique_ptr<Policy> (*)(const PolicyInfo& self,
                                                       const Config& config,
                                                       const PolicyOptions& options,
                                                       const WorldTruth& truth);

/// Bytes the policy of row `self` allocates, estimated without building it
/// (the memory pre-flight of a run).
using PolicyBytes = std::size_t (*)(const PolicyInfo& self, const Config& config,
                                    const PolicyOptions& options);

/// Relative run time of one round at `users` users, in units of one
/// base-setting uniform-replay learner round (only the order of a
/// reproduction's run list depends on it).
using RoundCost = double (*)(double users);

/// An algorithm: its names, its look, how to build it and what it is.
struct PolicyInfo {
  std::string name;          ///< the `--algorithm` value ([a-z0-9-], also in run directory names)
  std::string display_name;  ///< as the plots and REPORT.md name it
  PlotStyle style{};
  /// The factory of a deployable row: it uses only what the DTEC knows
  /// (the twin, its estimates, the past) and could run in a real system.
  PolicyFactory make = nullptr;
  /// The factory of a row that reads the world's truth (the oracle, the
  /// causal bound). A row has exactly one of the two factories.
  TruthPolicyFactory make_with_truth = nullptr;
  /// Replay of its agent (uniform for CDDPG, PER, FPER); none for rules.
  std::optional<replay::ReplayKind> replay = std::nullopt;
  Training training = Training::kNone;
  /// Among the algorithms the paper compares (the report checks the
  /// paper's statements about them).
  bool in_paper = false;
  RoundCost round_cost = nullptr;
  /// Memory beyond per-user scratch; nullptr: negligible.
  PolicyBytes bytes = nullptr;
  /// What the factory of a row made at run time needs besides the
  /// configuration and the options (a Python callable): the row carries it,
  /// since the factories are plain functions. Null for the built-in rows;
  /// shared by the copies a table made from this one holds.
  std::shared_ptr<const void> context = nullptr;

  /// Whether the policy is built without the world's truth.
  bool deployable() const { return make_with_truth == nullptr; }
  /// Whether it is a learner (continual or offline).
  bool learns() const { return training != Training::kNone; }
};

/// The factory of a policy built from the configuration alone (P(const Config&)).
template <class P>
std::unique_ptr<Policy> from_config(const PolicyInfo&, const Config& config,
                                    const PolicyOptions&) {
  return std::make_unique<P>(config);
}

}  // namespace dtec::policy
