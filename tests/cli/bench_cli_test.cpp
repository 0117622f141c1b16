// `dtec bench --json`: the documented shape (Table IV's rows), every value a
// positive finite number of milliseconds. No timing thresholds: speed goals
// live in `make bench` and docs/performance.md.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/run_command.hpp"

namespace dtec {
namespace {

using nlohmann::json;

std::string bench(const std::string& args) {
  return test::dtec_binary() + " --quiet bench --config " +
         test::source_file("configs/paper.toml") + " " + args;
}

void expect_positive_finite(const json& v, const std::string& what) {
  ASSERT_TRUE(v.is_number()) << what << ": " << v.dump();
  const double x = v.get<double>();
  EXPECT_TRUE(std::isfinite(x) && x > 0) << what << ": " << x;
}

TEST(BenchCli, JsonHasTableIvsShape) {
  const auto r = test::run_command(bench("--json --repetitions 3"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json out = json::parse(r.output);
  ASSERT_TRUE(out["update_ms"].is_object());
  EXPECT_EQ(out["update_ms"].size(), 3u);
  for (const char* k : {"cddpg", "per-cddpg", "fper-cddpg"}) {
    expect_positive_finite(out["update_ms"][k], k);
  }
  ASSERT_TRUE(out["fper_cddpg_update_ms_by_users"].is_object());
  EXPECT_EQ(out["fper_cddpg_update_ms_by_users"].size(), 4u);
  for (const char* k : {"2", "4", "8", "16"}) {
    expect_positive_finite(out["fper_cddpg_update_ms_by_users"][k], std::string("K = ") + k);
  }
  // The FPER entry at K = 4 is one measurement, reported in both objects.
  EXPECT_EQ(out["update_ms"]["fper-cddpg"], out["fper_cddpg_update_ms_by_users"]["4"]);
  EXPECT_EQ(out["settings"]["repetitions"], 3);
  EXPECT_EQ(out["settings"]["threads"], 1);
}

TEST(BenchCli, TextTableAndProfile) {
  const auto r = test::run_command(bench("--repetitions 2 --profile tuned"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("FPER-CDDPG"), std::string::npos) << r.output;
}

TEST(BenchCli, BadArgumentsExitWithTwo) {
  for (const char* args : {"--repetitions 0", "--profile fast", "--bogus"}) {
    const auto r = test::run_command(bench(args));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
  }
  const auto r = test::run_command(test::dtec_binary() + " bench --config /nonexistent.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace dtec
