// The users profile: Fig. 8 at many K with the cell's budgets fixed and
// scaled per user (Fig. 8s), the fairness variants of dt-opt and FPER-CDDPG
// as runs of their own, its bad keys, and a tiny version end to end (the
// scaled figure, the fair series, the price of fairness, shards merged).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "../support/temp_dir.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/plan.hpp"
#include "dtec/reproduce/profile.hpp"
#include "dtec/reproduce/reproduce.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::reproduce {
namespace {

namespace fs = std::filesystem;
const registry::Registry& kTable = registry::builtin();
const fs::path kSource = DTEC_SOURCE_DIR;
const fs::path kTinyUsers = kSource / "tests/data/reproduce/tiny-users.toml";

TEST(UsersProfile, ShippedProfileSweepsKBothWaysWithFairVariants) {
  const Profile p = load_profile(kTable, (kSource / "configs/reproduce/users.toml").string());
  EXPECT_TRUE(p.has_figures());
  EXPECT_TRUE(p.curve_algorithms.empty());  // sweeps only: no Figs. 4 and 5
  ASSERT_EQ(p.grids.size(), 2u);
  EXPECT_EQ(p.grids[0].parameter, SweepParameter::kUsers);
  EXPECT_EQ(p.grids[1].parameter, SweepParameter::kUsersScaled);
  const std::vector<double> ks = {2, 4, 8, 16, 32, 64};
  const std::vector<double> scaled_ks = ks;
  EXPECT_EQ(p.grids[0].values, ks);
  EXPECT_EQ(p.grids[1].values, scaled_ks);
  EXPECT_EQ(p.sweep_seeds, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(p.sweep_fairness, std::vector<FairnessMode>{FairnessMode::kGuarantee});
  EXPECT_EQ(p.fairness_algorithms, (std::vector<std::string>{"dt-opt", "fper-cddpg"}));
  // Causal takes seconds a slot at K = 64: never in this profile.
  for (const std::string& a : p.sweep_algorithms) EXPECT_NE(a, "causal");
  const Plan plan = build_plan(kTable, p);
  const std::size_t series = p.sweep_algorithms.size() + p.fairness_algorithms.size();
  EXPECT_EQ(plan.runs.size(), (ks.size() + scaled_ks.size()) * series * p.sweep_seeds.size());
  const int r = p.sweep_rounds;
  const RunItem& fixed = plan.find("dt-opt", "users=32", r, 1);
  const RunItem& scaled = plan.find("dt-opt", "users_scaled=32", r, 1);
  const RunItem& fair = plan.find("dt-opt", "users_scaled=32;fairness=guarantee", r, 1);
  EXPECT_EQ(fixed.config.system.resource_scaling, ResourceScaling::kFixed);
  EXPECT_EQ(scaled.config.system.resource_scaling, ResourceScaling::kPerUser);
  EXPECT_EQ(fair.config.system.resource_scaling, ResourceScaling::kPerUser);
  EXPECT_EQ(scaled.config.system.users, 32);
  EXPECT_EQ(scaled.config.system.user_placement, UserPlacement::kExtendUniform);
  EXPECT_EQ(scaled.config.fairness.mode, FairnessMode::kNone);
  EXPECT_EQ(fair.config.fairness.mode, FairnessMode::kGuarantee);
  std::set<std::string> ids;
  for (const RunItem& run : plan.runs) EXPECT_TRUE(ids.insert(run.id).second) << run.id;
  EXPECT_TRUE(ids.contains("dt-opt_users_scaled-32_fairness-guarantee_r" + std::to_string(r) + "_s1"));
  // Only dt-opt and FPER-CDDPG have fair variants.
  EXPECT_THROW((void)plan.find("avg", "users=8;fairness=guarantee", r, 1), std::logic_error);
}

TEST(UsersProfile, BadFairnessAndUsersKeysAreInputErrorsNamingTheKey) {
  const test::TempDir dir("dtec-users-bad");
  std::string tiny = read_file(kTinyUsers);
  tiny.replace(tiny.find("../../../configs/paper.toml"), 27, (kSource / "configs/paper.toml").string());
  struct Case {
    const char* name;
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"none_mode", "fairness = [\"guarantee\"]", "fairness = [\"none\"]",
       "reproduce.sweeps.fairness: expected fairness modes other than none"},
      {"twice", "fairness = [\"guarantee\"]", "fairness = [\"guarantee\", \"guarantee\"]",
       "reproduce.sweeps.fairness: expected distinct fairness modes"},
      {"not_swept", "fairness_algorithms = [\"dt-opt\", \"fper-cddpg\"]",
       "fairness_algorithms = [\"dt-opt\", \"avg\"]",
       "reproduce.sweeps.fairness_algorithms: expected names among reproduce.sweeps.algorithms"},
      {"no_algorithms", "fairness_algorithms = [\"dt-opt\", \"fper-cddpg\"]", "",
       "[reproduce.sweeps] needs the key 'fairness_algorithms'"},
      {"no_modes", "fairness = [\"guarantee\"]", "", "reproduce.sweeps.fairness: expected a mode"},
      {"misspelt", "fairness = [\"guarantee\"]", "fairnes = [\"guarantee\"]",
       "unknown key 'reproduce.sweeps.fairnes'"},
      {"fractional_k", "users_scaled = [2, 4]", "users_scaled = [2, 4.5]",
       "reproduce.sweeps.users_scaled: expected whole numbers of users"},
      {"already_fair", "[system]", "[fairness]\nmode = \"guarantee\"\n[system]",
       "reproduce.sweeps.fairness: expected no variants where the profile's own [fairness] mode"},
  };
  for (const Case& c : cases) {
    std::string text = tiny;
    text.replace(text.find(c.from), c.from.size(), c.to);
    const fs::path file = dir / (std::string(c.name) + ".toml");
    write_file_atomic(file, text);
    try {
      (void)build_plan(kTable, load_profile(kTable, file.string()));
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << c.name;
    }
  }
}

TEST(UsersProfile, ATinyReproductionDrawsFig8sWithFairSeriesAndPricesFairness) {
  const test::TempDir dir("dtec-users-e2e");
  ReproduceOptions o;
  o.profile = kTinyUsers.string();
  o.out = dir / "out";
  o.jobs = 2;
  const std::string md = read_file(reproduce(kTable, o));
  for (const char* s : {"## Fig. 8: scalability in the number of users", "![Fig. 8](fig8/fig8.png)",
                        "## Fig. 8s: the number of users, resources scaled per user",
                        "![Fig. 8s](fig8s/fig8s.png)", "resource_scaling = \"per_user\"",
                        " DT-Opt (fair) |", " FPER-CDDPG (fair) |", "## The price of fairness",
                        "### Fig. 8: users K, the cell's budgets fixed",
                        "### Fig. 8s: users K, resources scaled per user",
                        "| price of fairness |", "longest starvation (fair)",
                        "## Fig. 4: reward per DT-update round\n\nNot in this profile."}) {
    EXPECT_NE(md.find(s), std::string::npos) << s;
  }
  for (const char* f : {"fig8/fig8.png", "fig8s/fig8s.png", "fig8s/fig8s.svg", "fig8s/aggregate.csv",
                        "fig8s/fairness.csv", "fig8/price_of_fairness.csv",
                        "fig8s/price_of_fairness.csv", "fig8s/fairness_variants.csv"}) {
    EXPECT_TRUE(fs::exists(o.out / f)) << f;
  }
  EXPECT_FALSE(fs::exists(o.out / "fig4"));  // no curves in this profile
  // The fair series are runs of their own, beside the plain ones.
  for (const char* id : {"dt-opt_users_scaled-4_r3_s1", "dt-opt_users_scaled-4_fairness-guarantee_r3_s1",
                         "fper-cddpg_users-2_fairness-guarantee_r3_s2"}) {
    EXPECT_TRUE(fs::exists(o.out / "runs" / id / "summary.json")) << id;
  }
  EXPECT_NE(read_file(o.out / "runs/dt-opt_users_scaled-4_fairness-guarantee_r3_s1/config.toml")
                .find("mode = \"guarantee\""),
            std::string::npos);
  // Per K: one row per fair algorithm, paired over both seeds.
  const std::string price = read_file(o.out / "fig8s" / "price_of_fairness.csv");
  EXPECT_EQ(std::count(price.begin(), price.end(), '\n'), 1 + 2 * 2) << price;
  EXPECT_NE(price.find("\nusers_scaled,4,fper-cddpg,guarantee,2,"), std::string::npos) << price;
  // The plain rows of Fig. 8s's aggregate.csv are the sweep algorithms only.
  const std::string agg = read_file(o.out / "fig8s" / "aggregate.csv");
  EXPECT_EQ(std::count(agg.begin(), agg.end(), '\n'), 1 + 2 * 3) << agg;
  // Two shards merged give the same numbers.
  for (int i = 1; i <= 2; ++i) {
    ReproduceOptions s = o;
    s.out = dir / ("shard" + std::to_string(i));
    s.shard = {i, 2};
    EXPECT_TRUE(reproduce(kTable, s).empty());
  }
  (void)merge(kTable, dir / "merged", {dir / "shard1", dir / "shard2"}, false);
  for (const char* f : {"fig8s/price_of_fairness.csv", "fig8/fairness_variants.csv", "fig8s/aggregate.csv"}) {
    EXPECT_EQ(read_file(dir / "merged" / f), read_file(o.out / f)) << f;
  }
}

}  // namespace
}  // namespace dtec::reproduce
