// A reproduction with the caller's table: a profile may name a row the
// built-in table lacks, and that row then costs, runs, names and reports
// the algorithm, as docs/extending.md's "uniform-lowest" does.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/temp_dir.hpp"
#include "../support/uniform_lowest.hpp"
#include "dtec/baseline/average_shares.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/aggregate.hpp"
#include "dtec/reproduce/plan.hpp"
#include "dtec/reproduce/plots.hpp"
#include "dtec/reproduce/profile.hpp"
#include "dtec/reproduce/report.hpp"
#include "dtec/reproduce/runner.hpp"
#include "dtec/util/error.hpp"

namespace dtec::reproduce {
namespace {

using test::UniformLowest;

registry::Registry with_uniform_lowest() {
  return registry::builtin().with({
      .name = "uniform-lowest",
      .display_name = "Uniform, lowest resolutions",
      .style = {"#F0E442", 4},
      .make = policy::from_config<UniformLowest>,
      // Dearer than the oracle's round: first in the run list.
      .round_cost = [](double) { return 10.0; },
  });
}

TEST(ReproduceTable, ARowOfTheCallersTableIsPlannedRunAndReported) {
  const test::TempDir dir("dtec-reproduce-table");
  const std::string profile = (dir / "profile.toml").string();
  std::ofstream(profile) << "[reproduce]\nbase_config = \"" << DTEC_SOURCE_DIR
                         << "/configs/paper.toml\"\ndescription = \"d\"\nagent_profile = "
                            "\"tuned\"\nseeds = [1, 2]\ncheckpoint_every = 1\n"
                            "timing_repetitions = 0\n[reproduce.curves]\nrounds = 2\n"
                            "tail_rounds = 1\nalgorithms = [\"avg\", \"uniform-lowest\", "
                            "\"oracle\"]\n[reproduce.sweeps]\nrounds = 2\ntail_rounds = 1\n"
                            "[system]\nslots_per_round = 20\n";
  // The built-in table does not know it: the profile's key is named.
  try {
    (void)load_profile(registry::builtin(), profile);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reproduce.curves.algorithms"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown algorithm 'uniform-lowest'"), std::string::npos)
        << e.what();
  }
  const registry::Registry table = with_uniform_lowest();
  const Plan plan = build_plan(table, load_profile(table, profile));
  ASSERT_EQ(plan.runs.size(), 6u);
  EXPECT_EQ(plan.runs[0].algorithm, "uniform-lowest");  // by its row's round cost
  EXPECT_EQ(plan.runs[1].algorithm, "uniform-lowest");
  EXPECT_EQ(plan.policies.names(), table.names());

  const RunnerSummary s = run_all(shard_runs(plan, {1, 1}), dir / "runs", plan, {});
  EXPECT_EQ(s.started, 6);
  const Aggregates a = aggregate(plan, load_runs(plan, dir / "runs"));
  ASSERT_EQ(a.gaps.size(), 2u);
  EXPECT_EQ(a.gaps[1].algorithm, "uniform-lowest");
  EXPECT_TRUE(a.gaps[1].deployable);
  const std::string md = report_markdown(a, plan, {});
  EXPECT_NE(md.find("| Uniform, lowest resolutions |"), std::string::npos);
  EXPECT_EQ(display_name(plan.policies, "uniform-lowest"), "Uniform, lowest resolutions");
  // Again: every run is found finished, through the same table.
  EXPECT_EQ(run_all(shard_runs(plan, {1, 1}), dir / "runs", plan, {}).skipped, 6);
}

}  // namespace
}  // namespace dtec::reproduce
