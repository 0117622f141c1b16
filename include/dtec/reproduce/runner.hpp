#pragma once
/// Runs a reproduction's runs on worker threads. Each run is an ordinary
/// run directory (runs/ID/, as `dtec run` writes it, with checkpoints), so an
/// interrupted reproduction resumes: finished runs are skipped, half-finished
/// ones continue from their last checkpoint. Runs are independent and each
/// is deterministic for its seed, so the results do not depend on the number
/// of workers or on the order in which they finish.
#include <filesystem>
#include <functional>
#include <vector>

#include "dtec/reproduce/plan.hpp"

namespace dtec::reproduce {

struct RunnerOptions {
  int jobs = 1;            ///< worker threads
  bool force = false;      ///< restart runs whose stored run differs from the plan's
  bool terminal = false;   ///< a live progress line (else one log line per finished run)
  double progress_every_s = 0;  ///< not terminal: also a progress log line this often (0: none)
  /// Called after each finished run (under a lock: one at a time).
  std::function<void()> after_run;
};

struct RunnerSummary {
  int started = 0;   ///< runs started from round 0
  int resumed = 0;   ///< runs continued from a checkpoint
  int skipped = 0;   ///< runs already finished
  double wall_s = 0;
};

/// Runs `runs` into runs_dir/ID/. Stops at the first failure (the other
/// workers stop after their current round, keeping their checkpoints) and
/// rethrows it.
RunnerSummary run_all(const std::vector<const RunItem*>& runs, const std::filesystem::path& runs_dir,
                      const Plan& plan, const RunnerOptions& options);

/// True when runs_dir/ID holds this run, finished (summary.json, same
/// run.json and config.toml as the plan's).
bool run_finished(const RunItem& run, const std::filesystem::path& runs_dir, const Plan& plan);

}  // namespace dtec::reproduce
