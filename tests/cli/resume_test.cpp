// Checkpoints and --resume: a run killed with SIGKILL at random moments and
// resumed produces results byte-identical to the uninterrupted run's; every
// file present after a kill is complete and valid; a run whose training
// diverges stops with exit code 3 and keeps its last good checkpoint. (Bad
// checkpoints and run.json files: tests/cli/bad_input_test.cpp.)
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "../support/lock.hpp"
#include "../support/run_command.hpp"
#include "dtec/config/config.hpp"
#include "dtec/experiment/checkpoint.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/dir_lock.hpp"
#include "dtec/util/rng.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;


class Resume : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dtec-resume-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Small networks and short rounds keep a learning run to about a second.
    std::ofstream(dir_ / "small.toml") << "[system]\nslots_per_round = 20\n"
                                          "[agent.paper]\nhidden_layers = 2\nhidden_units = 32\n"
                                          "batch_size = 16\nbuffer_size = 400\nlearning_starts = 40\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string run_args(const std::string& algorithm, const fs::path& out, int every) const {
    return test::dtec_binary() + " -q run --config " + (dir_ / "small.toml").string() +
           " --algorithm " + algorithm + " --profile paper --rounds 60 --seed 5 --out " +
           out.string() +
           " --checkpoint-every " + std::to_string(every);
  }

  static pid_t start(const std::string& command) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::setpgid(0, 0);
      ::execl("/bin/sh", "sh", "-c", ("exec " + command + " >/dev/null 2>&1").c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return pid;
  }

  /// Starts `command` through the shell and kills it with SIGKILL after
  /// `delay`; returns true if it was still running when killed.
  static bool run_and_kill(const std::string& command, std::chrono::microseconds delay) {
    const pid_t pid = start(command);
    int status = 0;
    bool running = true;
    const auto until = std::chrono::steady_clock::now() + delay;
    while (running && std::chrono::steady_clock::now() < until) {
      running = ::waitpid(pid, &status, WNOHANG) == 0;
      if (running) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (running) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
    return running;
  }

  /// How fast a checkpointing run goes on this machine (disk, tmpfs, a
  /// sanitizer build): from start to its first checkpoint round, and from
  /// one round to the next. Kill moments are fractions of these, so that
  /// they land where intended whatever the speed; nothing is asserted on
  /// them.
  struct Pace {
    std::chrono::microseconds startup{0}, round{0};
  };

  /// Starts `command`, waits until the run in `dir` has written new progress
  /// (metrics.csv grew; twice the first time, to measure `pace`), then kills
  /// it `fraction` of a round later: a random point between or inside the
  /// writes of metrics.csv and checkpoint.bin. Returns true if killed.
  static bool kill_in_round(const std::string& command, const fs::path& dir, double fraction,
                            Pace& pace) {
    std::error_code ec;
    const auto size_now = [&] {
      const auto n = fs::file_size(dir / "metrics.csv", ec);
      return ec ? std::uintmax_t{0} : n;
    };
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = start(command);
    int status = 0;
    const bool measure = pace.round.count() == 0;
    std::vector<std::chrono::steady_clock::time_point> growths;
    std::uintmax_t seen = size_now();
    const auto give_up = t0 + std::chrono::seconds(60);
    while (growths.size() < (measure ? 2u : 1u) && std::chrono::steady_clock::now() < give_up) {
      if (::waitpid(pid, &status, WNOHANG) != 0) return false;  // finished first
      if (const auto now = size_now(); now > seen) {
        seen = now;
        growths.push_back(std::chrono::steady_clock::now());
      }
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    if (measure && growths.size() == 2) {
      using std::chrono::duration_cast;
      pace.startup = duration_cast<std::chrono::microseconds>(growths[0] - t0);
      pace.round = duration_cast<std::chrono::microseconds>(growths[1] - growths[0]);
    }
    std::this_thread::sleep_for(
        std::chrono::microseconds(static_cast<long long>(fraction * pace.round.count())));
    const bool running = ::waitpid(pid, &status, WNOHANG) == 0;
    if (running) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
    return running;
  }

  /// Starts `first` (a run into `killed`), kills it at random moments of
  /// its rounds three times, then resumes it until it finishes; the kills
  /// that landed while it ran.
  static int run_with_kills(const std::string& first, const fs::path& killed, std::uint64_t seed) {
    Pace pace;
    Rng rng(seed);
    int kills = 0;
    for (int attempt = 0; attempt < 50 && !fs::exists(killed / "summary.json"); ++attempt) {
      const std::string command = fs::exists(killed / "run.json")
                                      ? test::dtec_binary() + " -q run --resume " + killed.string()
                                      : first;
      if (kills < 3) {
        kills += kill_in_round(command, killed, rng.uniform01(), pace) ? 1 : 0;
      } else {
        run_and_kill(command, std::chrono::minutes(2));
      }
    }
    return kills;
  }

  fs::path dir_;
};

/// summary.json without its wall_s, the one field that differs between a
/// run and its resumed twin (it is the time the last process took).
std::string summary_without_wall_time(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(test::slurp(file));
  j.erase("wall_s");
  return j.dump();
}

/// Every file a killed run left is complete and valid: each output is one
/// that dtec reads back without complaint (or a prefix of the uninterrupted
/// run's rows), and nothing else is there but the temporaries of writes the
/// kill interrupted (a resume sweeps them).
void expect_only_valid_files(const fs::path& dir, const fs::path& whole) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(entry.path().string());
    if (name.starts_with(".") && name.find(".tmp.") != std::string::npos) continue;
    if (name == "config.toml") {
      EXPECT_NO_THROW(load_config(entry.path().string()));
      EXPECT_EQ(test::slurp(entry.path()), test::slurp(whole / name));
    } else if (name == "run.json") {
      EXPECT_NO_THROW(experiment::read_run_spec(registry::builtin(), dir));
    } else if (name == "checkpoint.bin") {
      EXPECT_NO_THROW(experiment::read_checkpoint(entry.path()));
    } else if (name == "metrics.csv" || name == "users.csv") {
      const std::string partial = test::slurp(entry.path());
      const std::string expected = test::slurp(whole / name);
      EXPECT_EQ(expected.compare(0, partial.size(), partial), 0) << "a torn " << name;
      EXPECT_TRUE(!partial.empty() && partial.back() == '\n') << "a row cut short";
    } else if (name == "summary.json") {
      EXPECT_EQ(summary_without_wall_time(entry.path()), summary_without_wall_time(whole / name));
    } else if (name == DirLock::kFileName) {
      // The killed process's lock file: the kernel dropped its lock with it.
      EXPECT_FALSE(test::is_locked(entry.path())) << "a lock that outlived its process";
    } else {
      ADD_FAILURE() << "an unexpected file";
    }
  }
}

TEST_F(Resume, KilledAtRandomMomentsRunsResumeToTheUninterruptedResult) {
  constexpr int kKills = 20;
  for (const std::string algorithm : {"fper-cddpg", "avg"}) {
    SCOPED_TRACE(algorithm);
    const fs::path whole = dir_ / (algorithm + "-whole");
    ASSERT_EQ(test::run_command(run_args(algorithm, whole, 0)).exit_code, 0);
    const std::string expected = test::slurp(whole / "metrics.csv");
    ASSERT_EQ(std::count(expected.begin(), expected.end(), '\n'), 61);

    Rng rng(algorithm.size());
    Pace pace;
    int kills = 0;
    // Usually one run takes all the kills. On a machine where rounds are
    // much faster than starting a process (tmpfs, where fsync is free) a
    // run may finish first; then another run takes the rest, and each run
    // must end as the uninterrupted one did.
    for (int run = 0; kills < kKills; ++run) {
      ASSERT_LT(run, 10) << "runs finish before they can be killed";
      const fs::path killed = dir_ / (algorithm + "-killed-" + std::to_string(run));
      for (int attempt = 0; attempt < 200 && !fs::exists(killed / "summary.json"); ++attempt) {
        // A fresh start until run.json exists (a kill may land before it is
        // written), then --resume.
        const std::string command =
            fs::exists(killed / "run.json")
                ? test::dtec_binary() + " -q run --resume " + killed.string()
                : run_args(algorithm, killed, 1);
        if (kills < kKills) {
          // Every third kill (once the pace is known) at a random moment of
          // the start: configuration, attention data, the first
          // checkpoint's writes. The others at a random point of the round
          // after progress was seen, which often falls inside the fsync'd
          // writes of metrics.csv and checkpoint.bin.
          const double fraction = rng.uniform01();
          const auto start_and_round = (pace.startup + pace.round).count();
          const bool killed_it =
              pace.round.count() > 0 && attempt % 3 == 2
                  ? run_and_kill(command, std::chrono::microseconds(
                                              static_cast<long long>(fraction * start_and_round)))
                  : kill_in_round(command, killed, fraction, pace);
          kills += killed_it ? 1 : 0;
        } else {
          run_and_kill(command, std::chrono::minutes(2));  // let it finish
        }
        if (fs::exists(killed)) expect_only_valid_files(killed, whole);
      }
      ASSERT_TRUE(fs::exists(killed / "summary.json"));
      for (const auto& entry : fs::directory_iterator(killed)) {  // stale temporaries are swept
        EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos)
            << entry.path();
      }
      EXPECT_EQ(test::slurp(killed / "metrics.csv"), expected);
      EXPECT_EQ(test::slurp(killed / "users.csv"), test::slurp(whole / "users.csv"));
      EXPECT_EQ(summary_without_wall_time(killed / "summary.json"),
                summary_without_wall_time(whole / "summary.json"));
    }
  }
}

// The worlds where the twin is wrong carry state across slots (correlated
// fading, shadowing, blockage, the twin's channel estimate): a run killed
// mid-round and resumed draws and learns exactly what the whole run did.
TEST_F(Resume, KilledRunsInTheWorldsWhereTheTwinIsWrongResumeToTheUninterruptedResult) {
  std::ofstream(dir_ / "small.toml", std::ios::app)
      << "[world]\nchannel = \"rician\"\nrician_k_factor_db = [7.0, 3.0, 0.0, 9.0]\n"
         "fading_correlation = \"jakes\"\nuser_speed_mps = 0.1\nshadowing_std_db = [3.0]\n"
         "blockage = \"markov\"\nrender_contention = \"knee\"\n"
         "[twin]\nchannel_estimator = \"fitted\"\nchannel_window_slots = 100\n";
  for (const std::string algorithm : {"dt-opt", "fper-cddpg"}) {
    SCOPED_TRACE(algorithm);
    const fs::path whole = dir_ / (algorithm + "-whole");
    ASSERT_EQ(test::run_command(run_args(algorithm, whole, 0)).exit_code, 0);
    const std::string expected = test::slurp(whole / "metrics.csv");
    const fs::path killed = dir_ / (algorithm + "-killed");
    EXPECT_GE(run_with_kills(run_args(algorithm, killed, 1), killed, 3), 1);
    EXPECT_EQ(test::slurp(killed / "metrics.csv"), expected);
    EXPECT_EQ(test::slurp(killed / "users.csv"), test::slurp(whole / "users.csv"));
  }
}

// A learner behind the deployment gate (its window, its draws, whether it
// is open), with the feedback features and its own scored channel belief
// resumes to the same run.
TEST_F(Resume, KilledRunsBehindTheDeploymentGateResumeToTheUninterruptedResult) {
  // small.toml ends in [agent.paper]: these keys are that profile's.
  std::ofstream(dir_ / "small.toml", std::ios::app)
      << "gamma = 0.0\nreward_source = \"physical\"\nreward_baseline = \"dt_opt_measured\"\n"
         "state_features = \"feedback\"\naction_space = \"guided\"\ndeployment = \"gated\"\n"
         "gate_window_rounds = 4\ngate_probe_share = 0.3\nchannel_belief = \"scored\"\n"
         "[world]\nshadowing_std_db = [8.0]\nshadowing_decorrelation_m = 2.0\n";
  const fs::path whole = dir_ / "gated-whole";
  ASSERT_EQ(test::run_command(run_args("fper-cddpg", whole, 0)).exit_code, 0);
  const fs::path killed = dir_ / "gated-killed";
  EXPECT_GE(run_with_kills(run_args("fper-cddpg", killed, 1), killed, 5), 1);
  EXPECT_EQ(test::slurp(killed / "metrics.csv"), test::slurp(whole / "metrics.csv"));
}

TEST_F(Resume, ResumeWithoutCheckpointStartsFromTheBeginning) {
  const fs::path a = dir_ / "a", b = dir_ / "b";
  ASSERT_EQ(test::run_command(run_args("cddpg", a, 0)).exit_code, 0);
  ASSERT_EQ(test::run_command(run_args("cddpg", b, 0)).exit_code, 0);
  fs::remove(b / "summary.json");
  fs::remove(b / "metrics.csv");
  fs::remove(b / "users.csv");
  const auto r = test::run_command(test::dtec_binary() + " -q run --resume " + b.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::slurp(a / "metrics.csv"), test::slurp(b / "metrics.csv"));
  EXPECT_EQ(test::slurp(a / "users.csv"), test::slurp(b / "users.csv"));
  const auto again = test::run_command(test::dtec_binary() + " -q run --resume " + b.string());
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.output.find("already finished"), std::string::npos) << again.output;
}

TEST_F(Resume, DivergedTrainingStopsWithExitThreeAndKeepsTheLastCheckpoint) {
  // No injected fault: rewards scaled by 1e30 are finite in float but their
  // squares are not, so at the first update (round 5: learning_starts = 100
  // at 20 slots per round) the critic's Adam second moment overflows and its
  // weights turn NaN.
  std::ofstream(dir_ / "diverge.toml") << "[system]\nslots_per_round = 20\n"
                                          "[agent.paper]\nhidden_layers = 2\nhidden_units = 32\n"
                                          "batch_size = 16\nbuffer_size = 400\n"
                                          "learning_starts = 100\nreward_scale = 1e30\n";
  const fs::path run = dir_ / "diverged";
  const auto r = test::run_command(test::dtec_binary() + " -q run --config " +
                                   (dir_ / "diverge.toml").string() +
                                   " --algorithm fper-cddpg --profile paper --rounds 30 --seed 5 "
                                   "--checkpoint-every 2 --out " + run.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_EQ(r.output.rfind("dtec: " + run.string() + ": training diverged in round 5 of 30: ", 0),
            0u)
      << r.output;
  EXPECT_NE(r.output.find(" is not finite (seen as "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the last good checkpoint, " + (run / "checkpoint.bin").string() +
                          " (after round 4), is kept"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
  EXPECT_FALSE(fs::exists(run / "summary.json"));
  const std::string metrics = test::slurp(run / "metrics.csv");
  EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'), 5);  // header and rounds 1-4
  const std::string checkpoint = test::slurp(run / "checkpoint.bin");
  EXPECT_NO_THROW(experiment::read_checkpoint(run / "checkpoint.bin"));

  // A resume restores round 4 and diverges in round 5 again, the same way;
  // the checkpoint stays as it was.
  const auto again = test::run_command(test::dtec_binary() + " -q run --resume " + run.string());
  EXPECT_EQ(again.exit_code, 3) << again.output;
  EXPECT_EQ(again.output, r.output);
  EXPECT_EQ(test::slurp(run / "checkpoint.bin"), checkpoint);
}

}  // namespace
}  // namespace dtec
