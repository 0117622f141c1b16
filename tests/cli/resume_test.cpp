// Checkpoints and --resume: a run killed with SIGKILL at random moments and
// resumed produces a metrics.csv byte-identical to the uninterrupted run;
// every file present after a kill is complete; a corrupt or truncated
// checkpoint is refused with exit code 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../support/run_command.hpp"
#include "dtec/experiment/checkpoint.hpp"
#include "dtec/util/rng.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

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
  /// `delay_ms`; returns true if it was still running when killed.
  static bool run_and_kill(const std::string& command, int delay_ms) {
    const pid_t pid = start(command);
    int status = 0;
    bool running = true;
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(delay_ms);
    while (running && std::chrono::steady_clock::now() < until) {
      running = ::waitpid(pid, &status, WNOHANG) == 0;
      if (running) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (running) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
    return running;
  }

  /// Starts `command`, waits until the run in `dir` has written new
  /// progress (metrics.csv grew), then kills it `jitter_ms` later, so that
  /// each kill lands mid-run at a random point between or inside
  /// checkpoint writes whatever the machine's speed. Returns true if killed.
  static bool kill_after_progress(const std::string& command, const fs::path& dir, int jitter_ms) {
    std::error_code ec;
    const auto size_now = [&] {
      const auto n = fs::file_size(dir / "metrics.csv", ec);
      return ec ? std::uintmax_t{0} : n;
    };
    const std::uintmax_t before = size_now();
    const pid_t pid = start(command);
    int status = 0;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < give_up) {
      if (::waitpid(pid, &status, WNOHANG) != 0) return false;  // finished first
      if (size_now() > before) break;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(jitter_ms));
    const bool running = ::waitpid(pid, &status, WNOHANG) == 0;
    if (running) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
    return running;
  }

  fs::path dir_;
};

TEST_F(Resume, KilledRunsResumeToTheUninterruptedResult) {
  for (const std::string algorithm : {"fper-cddpg", "avg"}) {
    const fs::path whole = dir_ / (algorithm + "-whole");
    ASSERT_EQ(test::run_command(run_args(algorithm, whole, 0)).exit_code, 0);
    const std::string expected = slurp(whole / "metrics.csv");
    ASSERT_EQ(std::count(expected.begin(), expected.end(), '\n'), 61);

    const fs::path killed = dir_ / (algorithm + "-killed");
    Rng rng(algorithm.size());
    int kills = 0;
    bool started = false;
    for (int attempt = 0; attempt < 60 && !fs::exists(killed / "summary.json"); ++attempt) {
      const std::string command =
          started ? test::dtec_binary() + " -q run --resume " + killed.string()
                  : run_args(algorithm, killed, 1);
      if (kills < 8) {
        kills += kill_after_progress(command, killed, static_cast<int>(rng.uniform_index(5)))
                     ? 1
                     : 0;
      } else {
        run_and_kill(command, 120000);  // let it finish
      }
      started = started || fs::exists(killed / "run.json");
      // Whatever is on disk after a kill is complete and valid.
      if (fs::exists(killed / "checkpoint.bin")) {
        EXPECT_NO_THROW(experiment::read_checkpoint(killed / "checkpoint.bin"));
      }
      if (fs::exists(killed / "metrics.csv")) {
        const std::string partial = slurp(killed / "metrics.csv");
        EXPECT_EQ(expected.compare(0, partial.size(), partial), 0) << "a torn metrics.csv";
      }
    }
    ASSERT_TRUE(fs::exists(killed / "summary.json")) << algorithm;
    for (const auto& entry : fs::directory_iterator(killed)) {  // stale temporaries are swept
      EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos)
          << entry.path();
    }
    EXPECT_EQ(slurp(killed / "metrics.csv"), expected) << algorithm;
    EXPECT_EQ(kills, 8) << algorithm << ": the run finished before it could be killed 8 times";
  }
}

TEST_F(Resume, ResumeWithoutCheckpointStartsFromTheBeginning) {
  const fs::path a = dir_ / "a", b = dir_ / "b";
  ASSERT_EQ(test::run_command(run_args("cddpg", a, 0)).exit_code, 0);
  ASSERT_EQ(test::run_command(run_args("cddpg", b, 0)).exit_code, 0);
  fs::remove(b / "summary.json");
  fs::remove(b / "metrics.csv");
  const auto r = test::run_command(test::dtec_binary() + " -q run --resume " + b.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(a / "metrics.csv"), slurp(b / "metrics.csv"));
  const auto again = test::run_command(test::dtec_binary() + " -q run --resume " + b.string());
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.output.find("already finished"), std::string::npos) << again.output;
}

TEST_F(Resume, CorruptOrTruncatedCheckpointIsRefused) {
  const fs::path run = dir_ / "run";
  // Kill after the first checkpoints so that a checkpoint exists.
  std::string command = run_args("fper-cddpg", run, 1);
  for (int i = 0; i < 50 && !fs::exists(run / "checkpoint.bin"); ++i) run_and_kill(command, 300);
  ASSERT_TRUE(fs::exists(run / "checkpoint.bin"));
  fs::remove(run / "summary.json");
  const std::string good = slurp(run / "checkpoint.bin");
  struct Case {
    std::string bytes, message;
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x5A;
  std::string version = good;
  version[8] = 9;
  const std::vector<Case> cases = {
      {flipped, "checksum mismatch"},
      {good.substr(0, good.size() - 100), "truncated"},
      {good.substr(0, 10), "not a dtec checkpoint"},
      {"hello world, not a checkpoint at all", "not a dtec checkpoint"},
      {version, "version 9"},
  };
  for (const auto& c : cases) {
    std::ofstream(run / "checkpoint.bin", std::ios::binary) << c.bytes;
    const auto r = test::run_command(test::dtec_binary() + " -q run --resume " + run.string());
    EXPECT_EQ(r.exit_code, 2) << c.message << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("checkpoint.bin"), std::string::npos) << r.output;
  }
  const auto bad = test::run_command(test::dtec_binary() + " run --resume " + (dir_ / "nothing").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("run.json"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace dtec
