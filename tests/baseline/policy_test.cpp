#include "dtec/baseline/policy.hpp"

#include <gtest/gtest.h>

#include "../support/trace_fixture.hpp"
#include "dtec/env/dtec_env.hpp"

namespace dtec::baseline {
namespace {

TEST(Baseline, TwoKAverage) {
  const Config c = default_config();
  env::DtecEnv env(c, test::table3_trace(4, 10));
  env.reset(1);
  TwoKAverage policy(c.baseline);
  model::Allocation a(4);
  policy.decide(env, a);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(a.bandwidth_hz[k], 2.5e6);
    EXPECT_DOUBLE_EQ(a.cpu_hz[k], 3.75e9);
    for (int l = 0; l < 3; ++l) EXPECT_DOUBLE_EQ(a.resolution[k][l], 4.0 / 9.0);
  }
}

TEST(Baseline, AdaptiveAverageMeetsItsMarginInTheTwin) {
  Config c = default_config();
  c.system.slots_per_round = 20;
  env::DtecEnv env(c, test::table3_trace(4, 400));
  env.reset(4);
  AdaptiveAverage policy(c.baseline);
  model::Allocation a(4);
  const double budget = (1 - c.baseline.adaptive_margin) * c.system.deadline_s;
  int at_top = 0;
  for (int t = 0; t < 400; ++t) {
    policy.decide(env, a);
    const auto r = env.step_allocation(a);
    for (int k = 0; k < 4; ++k) {
      const auto& u = r.info->twin->users[k];
      ASSERT_GE(a.resolution[k][0], 0.125);
      ASSERT_LE(a.resolution[k][0], 0.25);
      ASSERT_GE(a.resolution[k][1], 0.25);
      ASSERT_LE(a.resolution[k][1], 0.5);
      const bool lowest = a.resolution[k][0] == 0.125 && a.resolution[k][1] == 0.25;
      if (!lowest) {
        ASSERT_LE(u.t_total_s, budget * (1 + 1e-9));
      }
      at_top += a.resolution[k][0] == 0.25 && a.resolution[k][1] == 0.5;
    }
  }
  EXPECT_GT(at_top, 0);  // light users get the top of their ranges
}

TEST(Baseline, BuiltFromTheConfigurationAsFromItsSection) {
  // The registry builds the baselines from the whole configuration
  // (tests/experiment/policy_registry_test.cpp checks their names there).
  Config c = default_config();
  c.system.slots_per_round = 5;
  env::DtecEnv env(c, test::table3_trace(4, 10));
  env.reset(2);
  model::Allocation from_config(4), from_section(4);
  AdaptiveAverage(c).decide(env, from_config);
  AdaptiveAverage(c.baseline).decide(env, from_section);
  EXPECT_EQ(from_config.resolution, from_section.resolution);
  TwoKAverage(c).decide(env, from_config);
  TwoKAverage(c.baseline).decide(env, from_section);
  EXPECT_EQ(from_config.resolution, from_section.resolution);
  EXPECT_EQ(TwoKAverage(c).name(), "avg2k");
  EXPECT_EQ(AdaptiveAverage(c).name(), "avg");
}

}  // namespace
}  // namespace dtec::baseline
