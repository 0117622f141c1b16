// `dtec reproduce` of the tiny users profile (Figs. 8 and 8s with fairness
// variants, no curves): a killed reproduction resumes to the same numbers,
// and a misspelt profile key exits 2 naming it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "../support/run_command.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;

const std::string kTinyUsersPath = test::source_dir() + "/tests/data/reproduce/tiny-users.toml";

/// The figures' CSVs of a reproduction, by path relative to it.
std::map<std::string, std::string> figure_csvs(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (!rel.starts_with("runs") && e.path().extension() == ".csv") out[rel] = test::slurp(e.path());
  }
  return out;
}

class UsersReproduce : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dtec-users-cli-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string command(const fs::path& out) const {
    return test::dtec_binary() + " -q reproduce --profile " + test::quoted(kTinyUsersPath) +
           " --jobs 2 --out " + out.string();
  }
  fs::path dir_;
};

TEST_F(UsersReproduce, AKilledReproductionResumesToTheSameNumbers) {
  const auto ref = test::run_command(command(dir_ / "ref"));
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  const auto want = figure_csvs(dir_ / "ref");
  ASSERT_TRUE(want.contains("fig8s/price_of_fairness.csv"));
  const fs::path out = dir_ / "killed";
  int kills = 0;
  for (int attempt = 0; attempt < 20 && kills < 2; ++attempt) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", ("exec " + command(out) + " >/dev/null 2>&1").c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Kill once a run of a fair variant has a checkpoint or has finished.
    bool done = false;
    for (int i = 0; i < 400; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (::waitpid(pid, nullptr, WNOHANG) == pid) {
        done = true;
        break;
      }
      bool progress = false;
      if (fs::exists(out / "runs")) {
        for (const auto& e : fs::directory_iterator(out / "runs")) {
          progress = progress || fs::exists(e.path() / "checkpoint.bin") ||
                     fs::exists(e.path() / "summary.json");
        }
      }
      if (progress && i % 5 == attempt % 5) break;
    }
    if (done) break;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    ++kills;
  }
  EXPECT_GE(kills, 1);
  const auto r = test::run_command(command(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(figure_csvs(out), want);
  const auto again = test::run_command(
      test::dtec_binary() + " reproduce --profile " + test::quoted(kTinyUsersPath) +
      " --jobs 2 --out " + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("0 runs started, 0 resumed, 40 already finished"), std::string::npos)
      << again.output;
}

TEST_F(UsersReproduce, AMisspeltKeyExitsTwoNamingIt) {
  std::string p = test::slurp(kTinyUsersPath);
  p.replace(p.find("../../../configs/paper.toml"), 27, test::source_dir() + "/configs/paper.toml");
  p.replace(p.find("fairness_algorithms ="), 21, "fair_algorithms =");
  const fs::path file = dir_ / "misspelt.toml";
  std::ofstream(file) << p;
  const auto r = test::run_command(test::dtec_binary() + " reproduce --profile " + file.string() +
                                   " --out " + (dir_ / "x").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown key 'reproduce.sweeps.fair_algorithms'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dtec
