#pragma once
/// A run as a user starts it: output directory checks, the stored
/// configuration and run description (so that `--resume DIR` needs nothing
/// else), periodic checkpoints, and exact resumption after a crash.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "dtec/config/config.hpp"
#include "dtec/experiment/simulation.hpp"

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

/// Starts a run in `dir` (refused if it holds another run's results unless
/// `force`). Writes config.toml and run.json first, then checkpoint.bin every
/// checkpoint_every rounds (with metrics.csv so far), and at the end
/// metrics.csv and summary.json.
RunResult start_run(const Config& config, const RunSpec& spec, const std::filesystem::path& dir,
                    bool force, bool progress, const RoundObserver& on_round = {});

/// Continues the run stored in `dir` from its last checkpoint, or from its
/// beginning if it has none yet; the result equals an uninterrupted run's.
/// Sets *finished (and does nothing) when the run had already finished.
RunResult resume_run(const std::filesystem::path& dir, bool progress, bool* finished,
                     const RoundObserver& on_round = {});

/// Reads run.json of a run directory. InputError if missing or malformed.
RunSpec read_run_spec(const std::filesystem::path& dir);

}  // namespace dtec::experiment
