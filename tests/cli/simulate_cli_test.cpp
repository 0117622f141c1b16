#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/run_command.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;


class SimulateCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dtec-sim-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  test::CommandResult sim(const std::string& args) {
    return test::run_command(test::dtec_binary() + " simulate --config " +
                             test::source_file("configs/paper.toml") + " " + args);
  }
  fs::path dir_;
};

TEST_F(SimulateCli, WritesMetricsSummaryAndResolvedConfig) {
  const auto r = sim("--policy avg --rounds 3 --seed 2 --out " + (dir_ / "a").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("outputs: "), std::string::npos);
  const auto summary = nlohmann::json::parse(test::slurp(dir_ / "a" / "summary.json"));
  EXPECT_EQ(summary["rounds"].get<int>(), 3);
  EXPECT_EQ(summary["algorithm"].get<std::string>(), "avg");
  EXPECT_TRUE(fs::exists(dir_ / "a" / "config.toml"));
  // `run` is the same code path: identical metrics for the same seed.
  const auto r2 = test::run_command(test::dtec_binary() + " run --config " +
                                    test::source_file("configs/paper.toml") + " --algorithm avg --rounds 3 --seed 2 --out " +
                                    (dir_ / "b").string());
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(test::slurp(dir_ / "a" / "metrics.csv"), test::slurp(dir_ / "b" / "metrics.csv"));
}

TEST_F(SimulateCli, BadArgumentsExitTwo) {
  struct Case {
    std::string args, message;
  };
  fs::create_directories(dir_ / "done");
  std::ofstream(dir_ / "done" / "metrics.csv") << "round\n";
  std::ofstream(dir_ / "file") << "x";
  const std::vector<Case> cases = {
      {"--policy fper --rounds 3 --out " + (dir_ / "x").string(), "unknown algorithm 'fper'"},
      {"--policy avg --rounds 0 --out " + (dir_ / "x").string(), "--rounds"},
      {"--policy avg --rounds abc", "--rounds"},
      {"--policy avg --out " + (dir_ / "x").string(), "--rounds is required"},
      {"--policy avg --rounds 2 --out " + (dir_ / "done").string(), "already holds a run"},
      {"--policy avg --rounds 2 --out " + (dir_ / "file").string(), "not a directory"},
      {"--policy avg --rounds 2 --seed -1", "--seed"},
  };
  for (const auto& c : cases) {
    const auto r = sim(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x"));  // nothing created for rejected arguments
}

TEST_F(SimulateCli, BadConfigExitsTwoNamingTheKey) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "bad.toml") << "[system]\nusers = -3\n";
  const auto r = test::run_command(test::dtec_binary() + " simulate --config " +
                                   (dir_ / "bad.toml").string() + " --policy avg --rounds 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.toml:2: system.users"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dtec
