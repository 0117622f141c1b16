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

// The run-time kernel choice: the JSON names the path that ran, --kernels
// forces one (generic runs everywhere), and a path that does not exist or
// that this CPU lacks is refused with exit status 2, by --kernels and by
// DTEC_KERNELS alike.
TEST(BenchCli, NamesAndForcesTheKernelPath) {
  const auto r = test::run_command(bench("--json --repetitions 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json out = json::parse(r.output);
  const std::string path = out["kernels"].get<std::string>();
  EXPECT_TRUE(path == "avx512" || path == "avx2" || path == "generic") << path;
  const auto g = test::run_command(bench("--json --repetitions 2 --kernels generic"));
  ASSERT_EQ(g.exit_code, 0) << g.output;
  EXPECT_EQ(json::parse(g.output)["kernels"], "generic");
  EXPECT_EQ(json::parse(g.output)["product_kernels"], "eigen");
  const auto e = test::run_command("DTEC_KERNELS=generic " + bench("--json --repetitions 2"));
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_EQ(json::parse(e.output)["kernels"], "generic");
  // Every path this CPU runs can be forced; the others are refused.
  for (const char* p : {"avx512", "avx2"}) {
    const auto f = test::run_command(bench(std::string("--json --repetitions 1 --kernels ") + p));
    if (f.exit_code == 0) {
      EXPECT_EQ(json::parse(f.output)["kernels"], p);
    } else {
      EXPECT_EQ(f.exit_code, 2) << f.output;
      EXPECT_NE(f.output.find("cannot run"), std::string::npos) << f.output;
    }
  }
  for (const std::string& bad : {std::string("--kernels avx1024"),
                                 std::string("DTEC_KERNELS=avx1024 ")}) {
    const bool env = bad.starts_with("DTEC");
    const auto b = test::run_command(env ? bad + bench("--repetitions 1") : bench(bad));
    EXPECT_EQ(b.exit_code, 2) << bad << ": " << b.output;
    EXPECT_NE(b.output.find("avx1024"), std::string::npos) << b.output;
  }
}

TEST(BenchCli, FloorReportsPeakFloorAndRatio) {
  const auto r = test::run_command(bench("--json --repetitions 2 --floor"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json f = json::parse(r.output)["floor"];
  ASSERT_TRUE(f.is_object()) << r.output;
  expect_positive_finite(f["update_mflop"], "update_mflop");
  // 185.76 MFLOP at K = 4 with the paper profile's 3 × 256 units, batch 64.
  EXPECT_NEAR(f["update_mflop"].get<double>(), 185.76, 0.01);
  if (f["fma_peak_gflops"].get<double>() > 0) {
    expect_positive_finite(f["floor_ms"], "floor_ms");
    expect_positive_finite(f["ratio_to_floor"], "ratio_to_floor");
  }
  const auto t = test::run_command(bench("--repetitions 2 --floor"));
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_NE(t.output.find("the floor"), std::string::npos) << t.output;
}

}  // namespace
}  // namespace dtec
