#pragma once
/// One row of the policy registry: everything the rest of the program knows
/// about an algorithm, so that a new one is a class plus a row
/// (experiment::policies(), docs/extending.md).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "dtec/config/config.hpp"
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

/// Builds the policy of row `self` for a run.
using PolicyFactory = std::unique_ptr<Policy> (*)(const PolicyInfo& self, const Config& config,
                                                  const PolicyOptions& options);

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
  PolicyFactory make = nullptr;
  /// Replay of its agent (uniform for CDDPG, PER, FPER); none for rules.
  std::optional<replay::ReplayKind> replay = std::nullopt;
  Training training = Training::kNone;
  /// Uses only what the DTEC knows (the twin, its estimates, the past):
  /// could run in a real system. The oracle, which reads the physical
  /// world's truth, is not.
  bool deployable = false;
  /// Among the algorithms the paper compares (the report checks the
  /// paper's statements about them).
  bool in_paper = false;
  RoundCost round_cost = nullptr;
  /// Memory beyond per-user scratch; nullptr: negligible.
  PolicyBytes bytes = nullptr;
};

/// The factory of a policy built from the configuration alone (P(const Config&)).
template <class P>
std::unique_ptr<Policy> from_config(const PolicyInfo&, const Config& config,
                                    const PolicyOptions&) {
  return std::make_unique<P>(config);
}

}  // namespace dtec::policy
