#include "dtec/reproduce/runner.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "dtec/experiment/run.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/progress_ticker.hpp"

namespace dtec::reproduce {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

/// Thrown from a run's round observer to stop it once another run failed.
struct Cancelled {};

experiment::RunSpec spec_of(const RunItem& run, const Plan& plan) {
  experiment::RunSpec spec;
  spec.algorithm = run.algorithm;
  spec.profile = plan.profile.agent_profile;
  spec.rounds = run.rounds;
  spec.seed = run.seed;
  spec.checkpoint_every = plan.profile.checkpoint_every;
  return spec;
}

enum class Stored { kNone, kSame, kDifferent };

/// `text` (a to_toml output) up to its agent sections, which to_toml
/// writes last ([agent], then each profile's).
std::string_view before_agent_sections(std::string_view text) {
  const std::size_t at = text.find("\n[agent]\n");
  return at == std::string_view::npos ? text : text.substr(0, at + 1);
}

/// Whether the configuration stored with a run is the one the plan gives
/// it: the same text, or, for a controller that does not learn
/// (policy::Training::kNone), the same text outside the agent sections,
/// which no such controller reads. Changing a learner's profile thus reruns
/// the learners' runs and not dt-opt's, the heuristics', the oracle's or
/// causal's. A stored file is never read back at today's defaults: a key
/// added since, or a default changed since, would be taken for what the run
/// used.
bool same_config(const RunItem& run, const fs::path& file, const Plan& plan) {
  const std::string stored = read_file(file);
  const std::string want = to_toml(run.config);
  if (stored == want) return true;
  return plan.policies.at(run.algorithm).training == policy::Training::kNone &&
         before_agent_sections(stored) == before_agent_sections(want);
}

/// What runs_dir/ID holds compared with the plan's run.
Stored stored_run(const RunItem& run, const fs::path& dir, const Plan& plan) {
  std::error_code ec;
  if (!fs::exists(dir / "run.json", ec)) return Stored::kNone;
  const experiment::RunSpec want = spec_of(run, plan);
  try {
    const experiment::RunSpec have = experiment::read_run_spec(plan.policies, dir);
    if (have.algorithm != want.algorithm || have.profile != want.profile ||
        have.rounds != want.rounds || have.seed != want.seed ||
        have.checkpoint_every != want.checkpoint_every) {
      return Stored::kDifferent;
    }
    if (!fs::exists(dir / "config.toml", ec) || !same_config(run, dir / "config.toml", plan)) {
      return Stored::kDifferent;
    }
  } catch (const InputError&) {
    return Stored::kDifferent;
  }
  return Stored::kSame;
}

/// Runs done / total, rounds per second and ETA, shared by the workers.
class Progress {
public:
  Progress(const std::vector<const RunItem*>& runs, bool terminal)
      : terminal_(terminal), total_runs_(static_cast<int>(runs.size())), start_(Clock::now()) {
    for (const RunItem* r : runs) total_cost_ += r->cost;
  }

  void skipped(const RunItem& run) {
    std::lock_guard lock(mutex_);
    ++done_runs_;
    total_cost_ -= run.cost;  // no work left in it: leave it out of the ETA
    if (!terminal_) spdlog::info("[{}/{}] {}: already finished", done_runs_, total_runs_, run.id);
    draw(true);
  }

  void round(const RunItem& run) {
    std::lock_guard lock(mutex_);
    ++rounds_;
    done_cost_ += run.cost / run.rounds;
    draw(false);
  }

  void finished(const RunItem& run, double reward, double wall_s, bool resumed) {
    std::lock_guard lock(mutex_);
    ++done_runs_;
    if (!terminal_) {
      spdlog::info("[{}/{}] {}: {}reward {:.3f} over its last rounds ({:.1f} s)", done_runs_,
                   total_runs_, run.id, resumed ? "resumed, " : "", reward, wall_s);
    }
    draw(true);
  }

  void end() const {
    if (terminal_) std::fprintf(stderr, "\n");
  }

private:
  void draw(bool force) {
    if (!terminal_) return;
    const auto now = Clock::now();
    if (!force && now - last_draw_ < std::chrono::milliseconds(500)) return;
    last_draw_ = now;
    std::fprintf(stderr, "\r%s   ", line(now).c_str());
    std::fflush(stderr);
  }

public:
  /// For the log (not a terminal): the same line, from the ticker.
  void log() {
    std::lock_guard lock(mutex_);
    spdlog::info("{}", line(Clock::now()));
  }

private:
  std::string line(Clock::time_point now) const {
    const double s = std::chrono::duration<double>(now - start_).count();
    const double rate = s > 0 ? rounds_ / s : 0;
    std::string eta = "--";
    if (done_cost_ > 0 && s > 1) {
      const double left = std::max(0.0, (total_cost_ - done_cost_) * s / done_cost_);
      eta = fmt::format("{}m{:02}s", static_cast<int>(left) / 60, static_cast<int>(left) % 60);
    }
    return fmt::format("reproduce: runs {}/{} done, {:.1f} rounds/s, elapsed {}m{:02}s, ETA {}",
                       done_runs_, total_runs_, rate, static_cast<int>(s) / 60,
                       static_cast<int>(s) % 60, eta);
  }

  std::mutex mutex_;
  bool terminal_;
  int total_runs_;
  int done_runs_ = 0;
  long long rounds_ = 0;
  double total_cost_ = 0, done_cost_ = 0;
  Clock::time_point start_, last_draw_{};
};

double tail_reward(const experiment::RunResult& result) {
  const auto& r = result.rounds;
  const std::size_t from = r.size() > 100 ? r.size() - 100 : 0;
  double s = 0;
  for (std::size_t i = from; i < r.size(); ++i) s += r[i].reward;
  return r.size() > from ? s / static_cast<double>(r.size() - from) : 0.0;
}

}  // namespace

bool run_finished(const RunItem& run, const fs::path& runs_dir, const Plan& plan) {
  const fs::path dir = runs_dir / run.id;
  std::error_code ec;
  return stored_run(run, dir, plan) == Stored::kSame && fs::exists(dir / "summary.json", ec);
}

RunnerSummary run_all(const std::vector<const RunItem*>& runs, const fs::path& runs_dir,
                      const Plan& plan, const RunnerOptions& options) {
  RunnerSummary summary;
  const auto start = Clock::now();
  // Refuse before any work: a run directory that holds another run.
  if (!options.force) {
    for (const RunItem* run : runs) {
      if (stored_run(*run, runs_dir / run->id, plan) == Stored::kDifferent) {
        throw InputError(fmt::format(
            "{}: holds a different run than this profile asks for (its run.json or config.toml "
            "differ); use another --out, or --force to run it again",
            (runs_dir / run->id).string()));
      }
    }
  }
  Progress progress(runs, options.terminal);
  std::optional<ProgressTicker> ticker;
  if (!options.terminal && options.progress_every_s > 0 &&
      spdlog::should_log(spdlog::level::info)) {
    ticker.emplace(std::chrono::duration<double>(options.progress_every_s),
                   [&progress] { progress.log(); });
  }
  std::mutex after_run_mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  std::atomic<int> started{0}, resumed{0}, skipped{0};

  auto worker = [&] {
    for (;;) {
      if (stop) return;
      const std::size_t i = next++;
      if (i >= runs.size()) return;
      const RunItem& run = *runs[i];
      const fs::path dir = runs_dir / run.id;
      try {
        const auto observer = [&](int) {
          if (stop) throw Cancelled{};
          progress.round(run);
        };
        const Stored stored = stored_run(run, dir, plan);
        std::error_code ec;
        if (stored == Stored::kSame && fs::exists(dir / "summary.json", ec)) {
          ++skipped;
          progress.skipped(run);
          continue;
        }
        experiment::RunResult result;
        const auto run_start = Clock::now();
        const bool resume = stored == Stored::kSame;
        if (resume) {
          bool finished = false;
          result = experiment::resume_run(plan.policies, dir, false, &finished, observer);
          ++resumed;
        } else {
          // Nothing of this run is there (or --force): start it afresh.
          result = experiment::start_run(plan.policies, run.config, spec_of(run, plan), dir, true,
                                         false, observer);
          ++started;
        }
        // The run's whole time, offline training included (result.wall_s is its rounds').
        progress.finished(run, tail_reward(result),
                          std::chrono::duration<double>(Clock::now() - run_start).count(), resume);
        if (options.after_run) {
          std::lock_guard lock(after_run_mutex);
          options.after_run();
        }
      } catch (const Cancelled&) {
        return;
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(runs.size())));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  progress.end();
  if (error) std::rethrow_exception(error);
  summary.started = started;
  summary.resumed = resumed;
  summary.skipped = skipped;
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace dtec::reproduce
