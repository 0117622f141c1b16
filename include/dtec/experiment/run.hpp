#pragma once
/// A run as a user starts it: output directory checks, the stored
/// configuration and run description (so that `--resume DIR` needs nothing
/// else), periodic checkpoints, and exact resumption after a crash.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/episode.hpp"
#include "dtec/experiment/simulation.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/registry/registry.hpp"

namespace dtec::experiment {

/// What a run is, besides its configuration (stored as run.json).
struct RunSpec {
  std::string algorithm;
  std::string profile;        ///< agent profile (learners)
  int rounds = 0;
  std::uint64_t seed = 1;
  int checkpoint_every = 0;   ///< rounds between checkpoints; 0: none
};

/// Called after every finished round (after its checkpoint, if any); an
/// exception it throws stops the run there (a reproduction's cancellation).
using RoundObserver = std::function<void(int round)>;

/// Starts a run in `dir` (refused, before any work, if the directory is not
/// writable or holds another run unless `force`). Builds the run in memory
/// (so a bad gaze input leaves nothing behind), then writes config.toml and
/// run.json, checkpoint.bin every checkpoint_every rounds (with metrics.csv
/// and users.csv so far), and at the end metrics.csv, users.csv and
/// summary.json, each atomically.
/// A run whose training diverges throws RunFailure naming the round and
/// leaves the last checkpoint as it was. Bad arguments are InputErrors
/// naming them as `names` spells them (the CLI's flags, or Python's).
/// spec.algorithm is a row of `table`.
RunResult start_run(const registry::Registry& table, const Config& config, const RunSpec& spec,
                    const std::filesystem::path& dir, bool force, bool progress,
                    const RoundObserver& on_round = {},
                    const ArgumentNames& names = kCliArguments);

/// Continues the run stored in `dir` from its last checkpoint, or from its
/// beginning if it has none yet; the result equals an uninterrupted run's.
/// Sets *finished (and does nothing) when the run had already finished.
/// The policy is built again from its row in `table`.
RunResult resume_run(const registry::Registry& table, const std::filesystem::path& dir,
                     bool progress, bool* finished, const RoundObserver& on_round = {});

/// Reads run.json of a run directory strictly: InputError naming the file
/// and key if missing, malformed, of another dtec version or holding an
/// unknown key, an algorithm that is not a name of `table` or a value out
/// of range.
RunSpec read_run_spec(const registry::Registry& table, const std::filesystem::path& dir);

/// A run's checkpoint payload, as sections (util/sections.hpp), in this
/// order: kRunSection (algorithm, profile, seed, rounds), kMetricsSection
/// (the metric rows so far and their users' rows), the environment's three (env::DtecEnv::save:
/// environment, world, twin) and the policy's (experiment/policy_file.hpp).
std::string checkpoint_payload(const RunSpec& spec, const RunResult& result,
                               const env::DtecEnv& env, const policy::Policy& policy);
inline constexpr std::string_view kRunSection = "run";
inline constexpr std::uint32_t kRunSectionVersion = 1;
inline constexpr std::string_view kMetricsSection = "metrics";
/// The rows are RoundMetrics's and UserRoundMetrics's memory images: a new
/// member is a new version. 2: the fairness columns and the users' rows.
inline constexpr std::uint32_t kMetricsSectionVersion = 2;

/// Restores a payload written by checkpoint_payload into an environment and
/// policy built from `spec` and `config`, as a resume does. InputError
/// naming `name` (and the section at fault) unless the payload is exactly
/// such a state, of this run, with each section of the version this build
/// reads and no other section.
void restore_checkpoint(std::string_view payload, std::string_view name, const RunSpec& spec,
                        const Config& config, RunResult& result, env::DtecEnv& env,
                        policy::Policy& policy);

}  // namespace dtec::experiment
