// What `dtec run` and `dtec reproduce` promise about their output
// directories besides the results: one writer at a time (DirLock), the
// provenance of the binary in run.json and summary.json, progress lines
// when stderr is not a terminal, and `--set` in the resolved config.toml.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "../support/lock.hpp"
#include "../support/run_command.hpp"
#include "../support/temp_dir.hpp"
#include "dtec/util/dir_lock.hpp"
#include "dtec/util/error.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class RunOutputs : public ::testing::Test {
protected:
  void SetUp() override {
    // Small networks and short rounds: a learning run of 40 rounds takes
    // about a second.
    std::ofstream(dir_ / "small.toml") << "[system]\nslots_per_round = 20\n"
                                          "[agent.paper]\nhidden_layers = 2\nhidden_units = 32\n"
                                          "batch_size = 16\nbuffer_size = 400\nlearning_starts = 40\n";
  }
  std::string run(const std::string& algorithm, const fs::path& out, int rounds,
                  const std::string& extra = "") const {
    return test::dtec_binary() + " run --config " + test::quoted((dir_ / "small.toml").string()) +
           " --profile paper --algorithm " + algorithm + " --rounds " + std::to_string(rounds) +
           " --out " + test::quoted(out.string()) + " " + extra;
  }
  test::TempDir dir_{"dtec-run-outputs"};
};

TEST_F(RunOutputs, ADirectoryInUseIsRefusedNamingItAndTheHolder) {
  const fs::path out = dir_ / "busy";
  fs::create_directories(out);
  const std::string pid = std::to_string(::getpid());
  {
    const DirLock held(out, "output directory");  // as a running dtec holds it
    EXPECT_TRUE(test::is_locked(out / DirLock::kFileName));
    for (const std::string extra : {"", "--force"}) {
      const auto r = test::run_command(run("avg", out, 2, "-q " + extra));
      EXPECT_EQ(r.exit_code, 2) << r.output;
      EXPECT_EQ(r.output, "dtec: " + out.string() +
                              ": output directory is in use by another dtec process (pid " + pid +
                              "); wait for it to finish, or choose another directory\n");
    }
    EXPECT_FALSE(fs::exists(out / "run.json"));
    const auto rep = test::run_command(test::dtec_binary() + " -q reproduce --profile smoke --out " +
                                       test::quoted(out.string()));
    EXPECT_EQ(rep.exit_code, 2) << rep.output;
    EXPECT_NE(rep.output.find(out.string() + ": output directory is in use by another dtec "
                              "process (pid " + pid + ")"),
              std::string::npos)
        << rep.output;
  }
  // Released: the directory is free again, and its lock file is gone.
  EXPECT_FALSE(fs::exists(out / DirLock::kFileName));
  const auto r = test::run_command(run("avg", out, 2, "-q"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / DirLock::kFileName));
  // A resume takes the lock too.
  fs::remove(out / "summary.json");
  {
    const DirLock held(out, "run directory");
    const auto resumed = test::run_command(test::dtec_binary() + " -q run --resume " +
                                           test::quoted(out.string()));
    EXPECT_EQ(resumed.exit_code, 2) << resumed.output;
    EXPECT_NE(resumed.output.find(": run directory is in use by another dtec process"),
              std::string::npos)
        << resumed.output;
  }
}

TEST_F(RunOutputs, TheLockIsExclusiveWithinOneProcessToo) {
  const DirLock first(dir_.path(), "output directory");
  try {
    const DirLock second(dir_.path(), "output directory");
    ADD_FAILURE() << "a second lock of the same directory was granted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by another dtec process"), std::string::npos);
  }
}

TEST_F(RunOutputs, TwoRunsStartedAtOnceOnOneOutExactlyOneRuns) {
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE(trial);
    const fs::path out = dir_ / ("both-" + std::to_string(trial));
    const fs::path log1 = dir_ / "log1", log2 = dir_ / "log2";
    // Seeds 1 and 2 on one --out, started together by one shell.
    // Appended, not "(" + std::string&&: GCC 12 at -O3 reports a false
    // -Wrestrict overlap in the inlined insert of that operator+.
    std::string both = "(";
    both += run("fper-cddpg", out, 40, "-q --seed 1") + " >" + test::quoted(log1.string()) +
            " 2>&1; echo a=$? >>" + test::quoted(log1.string()) + ") & (";
    both += run("fper-cddpg", out, 40, "-q --seed 2") + " >" + test::quoted(log2.string()) +
            " 2>&1; echo b=$? >>" + test::quoted(log2.string()) + ") & wait";
    const auto r = test::run_command(both);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string a = test::slurp(log1), b = test::slurp(log2);
    const bool a_ran = a.find("a=0\n") != std::string::npos;
    const bool b_ran = b.find("b=0\n") != std::string::npos;
    ASSERT_NE(a_ran, b_ran) << "exactly one must run:\n" << a << "\n" << b;
    const std::string& loser = a_ran ? b : a;
    EXPECT_NE(loser.find(a_ran ? "b=2\n" : "a=2\n"), std::string::npos) << loser;
    EXPECT_NE(loser.find("dtec: " + out.string()), std::string::npos) << loser;
    // The results are the winner's, whole.
    const json summary = json::parse(test::slurp(out / "summary.json"));
    EXPECT_EQ(summary["seed"].get<int>(), a_ran ? 1 : 2);
    EXPECT_EQ(summary["rounds"].get<int>(), 40);
  }
}

TEST_F(RunOutputs, RunJsonNamesTheCommitAndTheBuild) {
  const fs::path out = dir_ / "prov";
  ASSERT_EQ(test::run_command(run("avg", out, 2, "-q")).exit_code, 0);
  const json run_json = json::parse(test::slurp(out / "run.json"));
  const json summary = json::parse(test::slurp(out / "summary.json"));
  ASSERT_TRUE(run_json.contains("provenance")) << run_json.dump(2);
  const json& p = run_json["provenance"];
  EXPECT_EQ(summary["provenance"], p);  // one binary started and finished it
  const auto head = test::run_command("git -C " + test::quoted(test::source_dir()) +
                                      " rev-parse HEAD");
  // A source tree without git (an unpacked archive) records "unknown".
  const std::string commit =
      head.exit_code == 0 ? head.output.substr(0, head.output.find('\n')) : "unknown";
  EXPECT_EQ(p["git_commit"].get<std::string>(), commit);
  EXPECT_TRUE(p["git_dirty"].is_boolean());
  EXPECT_TRUE(std::regex_search(p["compiler"].get<std::string>(), std::regex(R"(\d+\.\d+)")))
      << p.dump();
  EXPECT_NE(p["build_flags"].get<std::string>(), "");
  EXPECT_NE(p["cpu_model"].get<std::string>(), "");
  const std::string kernels = p["product_kernels"].get<std::string>();
  EXPECT_TRUE(kernels == "dtec-avx512" || kernels == "dtec-avx2" || kernels == "eigen") << kernels;
}

TEST_F(RunOutputs, ProgressLinesWhenStderrIsNotATerminal) {
  // popen's stderr is a pipe: the progress is log lines, here every 1 ms, so
  // that even a machine that runs the 300 rounds in a few ms logs some after
  // the first round (a 40-round run took 30 ms on one CI machine).
  const auto r = test::run_command(run("fper-cddpg", dir_ / "p", 300, "--progress-every 0.001"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::regex line(R"(fper-cddpg: round (\d+)/300, [0-9.]+ rounds/s, ETA \d+ s)");
  EXPECT_TRUE(std::regex_search(r.output, line)) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "a terminal's live line in a log";
  // --quiet silences them (and every other log line): only the summary.
  const auto q = test::run_command(run("fper-cddpg", dir_ / "q", 40, "--progress-every 0.05 --quiet"));
  ASSERT_EQ(q.exit_code, 0) << q.output;
  EXPECT_EQ(q.output.find("rounds/s"), std::string::npos) << q.output;
  EXPECT_EQ(q.output.find('['), std::string::npos) << q.output;
}

TEST_F(RunOutputs, SetOverridesShowInTheResolvedConfig) {
  const fs::path out = dir_ / "set";
  const auto r = test::run_command(
      run("avg", out, 1, "-q --set system.deadline_s=0.2 --set 'system.cycles_per_bit=[700, 800, 900]' "
                         "--set gaze.neighbourhood=manhattan --set system.deadline_s=0.25"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string config = test::slurp(out / "config.toml");
  EXPECT_NE(config.find("deadline_s = 0.25  #"), std::string::npos);  // the later one wins
  EXPECT_NE(config.find("cycles_per_bit = [700.0, 800.0, 900.0]"), std::string::npos);
  EXPECT_NE(config.find("neighbourhood = \"manhattan\""), std::string::npos);
  EXPECT_NE(config.find("slots_per_round = 20"), std::string::npos);  // the file's keys stay
}

}  // namespace
}  // namespace dtec
