// The learners' action spaces: what the actor's values mean and that each
// becomes a valid allocation of the slot it was read for.
#include "dtec/learner/action_mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "../support/trace_fixture.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/model/fading.hpp"

namespace dtec::learner {
namespace {

/// Half the bandwidth of Table III, so that the deadline binds and the
/// risk a plan takes shows in its resolutions.
Config tight_config() {
  Config c = default_config();
  c.system.bandwidth_max_hz = 5e6;
  return c;
}

struct Slot {
  Config config = tight_config();
  env::DtecEnv env{config, test::table3_trace(4, 50)};
  PlannedRiskSolve planned{config};
  BeliefView belief{config, ChannelBelief::kTwin};
  Slot() {
    env.reset(7);
    std::vector<float> a(16, 0.0f);
    for (int t = 0; t < 3; ++t) env.step(a);  // a twin with feedback behind it
  }
};

LearnerConfig learner_for(ActionSpace space) {
  LearnerConfig l;
  l.action_space = space;
  l.guided_miss_risk_range = {1e-4, 0.09};
  return l;
}

void expect_within_budget(const Config& c, const model::Allocation& a) {
  double b = 0, f = 0;
  for (int k = 0; k < a.users(); ++k) {
    EXPECT_GE(a.bandwidth_hz[k], 0.0);
    EXPECT_GE(a.cpu_hz[k], 0.0);
    b += a.bandwidth_hz[k];
    f += a.cpu_hz[k];
  }
  EXPECT_LE(b, c.system.bandwidth_max_hz * (1 + 1e-12));
  EXPECT_LE(f, c.system.cpu_max_hz * (1 + 1e-12));
}

TEST(ActionSpace, SizesAndAgentSettings) {
  EXPECT_EQ(ActionMapping::dim_for(ActionSpace::kDirect, 4), 16);
  EXPECT_EQ(ActionMapping::dim_for(ActionSpace::kGuided, 4), 4);
  EXPECT_EQ(ActionMapping::dim_for(ActionSpace::kResidual, 4), 16);
  const agent::ActorStart residual = ActionMapping::actor_start(ActionSpace::kResidual);
  EXPECT_EQ(residual.final_layer_bound, 0.0);
  EXPECT_FALSE(residual.uniform_warmup);
  for (const ActionSpace space : {ActionSpace::kGuided, ActionSpace::kDirect}) {
    const agent::ActorStart start = ActionMapping::actor_start(space);
    EXPECT_EQ(start.final_layer_bound, agent::ActorStart{}.final_layer_bound);
    EXPECT_TRUE(start.uniform_warmup);
  }
}

TEST(ActionSpace, DirectIsTheEnvironmentsMapping) {
  Slot s;
  ActionMapping m(s.config, learner_for(ActionSpace::kDirect), s.planned, s.belief);
  std::vector<float> a(16);
  for (int i = 0; i < 16; ++i) a[static_cast<std::size_t>(i)] = -1.0f + 0.12f * static_cast<float>(i);
  model::Allocation ours(4), env_s(4);
  m.map(s.env, a, ours);  // direct reads nothing per slot
  s.env.map_action(a, env_s);
  EXPECT_EQ(ours.bandwidth_hz, env_s.bandwidth_hz);
  EXPECT_EQ(ours.cpu_hz, env_s.cpu_hz);
  EXPECT_EQ(ours.resolution, env_s.resolution);
}

// Guided: the actor's [-1, 1] spans the risk range log-linearly, and the
// allocation of risk q delivers each user with probability >= 1 - q on the
// twin's view it was planned on.
TEST(ActionSpace, GuidedPlansEachUserAtItsMissRisk) {
  Slot s;
  ActionMapping m(s.config, learner_for(ActionSpace::kGuided), s.planned, s.belief);
  EXPECT_NEAR(m.miss_risk(-1.0f), 1e-4, 1e-12);
  EXPECT_NEAR(m.miss_risk(1.0f), 0.09, 1e-12);
  EXPECT_NEAR(m.miss_risk(0.0f), 3e-3, 1e-9);
  EXPECT_NEAR(m.miss_risk(7.0f), 0.09, 1e-12);  // clamped like the direct mapping
  model::SlotConditions view(4);
  s.env.twin().conditions(s.env.slot(), view);
  m.begin_slot(s.env);
  model::Allocation out(4);
  const std::vector<float> a{-1.0f, -0.3f, 0.4f, 1.0f};
  m.map(s.env, a, out);
  expect_within_budget(s.config, out);
  const model::SystemParams p(s.config.system);
  for (int k = 0; k < 4; ++k) {
    ASSERT_GT(out.bandwidth_hz[k], 0.0) << "user " << k << " is not served";
    const double q = m.miss_risk(a[static_cast<std::size_t>(k)]);
    EXPECT_GE(model::delivery_probability(p, view, k, out), 1.0 - q - 1e-6) << "user " << k;
  }
  // The lowest risk buys safety with resolution: user 0 (q = 1e-4) is not
  // sent above what user 3's q = 0.09 would get in its place.
  model::Allocation safe(4), risky(4);
  m.map(s.env, std::vector<float>(4, -1.0f), safe);
  m.map(s.env, std::vector<float>(4, 1.0f), risky);
  double qoe_safe = 0, qoe_risky = 0;
  for (int k = 0; k < 4; ++k) {
    qoe_safe += model::delivered_qoe(p, view.tiles[k], safe.resolution[k]);
    qoe_risky += model::delivered_qoe(p, view.tiles[k], risky.resolution[k]);
  }
  EXPECT_LT(qoe_safe, qoe_risky);
  std::vector<float> bad(4, 0.0f);
  bad[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(m.map(s.env, bad, out), std::invalid_argument);
  EXPECT_THROW(m.map(s.env, std::vector<float>(16, 0.0f), out), std::invalid_argument);
}

// Residual: a zero correction executes dt-opt's planned allocation with the
// whole budget spread in its proportions (never less for any user), and the
// mapping refuses a slot it has not read.
TEST(ActionSpace, ResidualStartsFromDtOpt) {
  Slot s;
  ActionMapping m(s.config, learner_for(ActionSpace::kResidual), s.planned, s.belief);
  model::Allocation out(4), dt_opt(4);
  const std::vector<float> zero(16, 0.0f);
  EXPECT_THROW(m.map(s.env, zero, out), std::logic_error);
  m.begin_slot(s.env);
  m.map(s.env, zero, out);
  // dt-opt's solve at its planned risk (not its 2K fallback, whose UHD
  // level lies outside the 4K values' image).
  oracle::RiskPlanner reference = oracle::make_twin_planner(s.config);
  model::SlotConditions view(4);
  s.env.twin().conditions(s.env.slot(), view);
  const std::vector<double> risk(4, s.config.baseline.dt_opt_miss_risk);
  reference.solve_at(view, risk, dt_opt);
  expect_within_budget(s.config, out);
  for (int k = 0; k < 4; ++k) {
    for (int l = 0; l < 3; ++l) EXPECT_NEAR(out.resolution[k][l], dt_opt.resolution[k][l], 1e-6);
    EXPECT_GE(out.bandwidth_hz[k], dt_opt.bandwidth_hz[k] * (1 - 1e-6));
    EXPECT_GE(out.cpu_hz[k], dt_opt.cpu_hz[k] * (1 - 1e-6));
  }
  // A correction moves the allocation the direct mapping's way.
  std::vector<float> down(16, 0.0f);
  down[1] = -0.5f;
  model::Allocation moved(4);
  m.map(s.env, down, moved);
  EXPECT_LT(moved.resolution[0][1], out.resolution[0][1]);
  s.env.step_allocation(out);
  EXPECT_THROW(m.map(s.env, zero, out), std::logic_error);  // a new slot, not read
}

// What a mapping read for the slot is what the learner prices it on: the
// twin's view (guided, residual) and, in residual, dt-opt's plan at its
// planned risk, exactly as a fresh read and solve give them. direct reads
// neither.
TEST(ActionSpace, SharesTheViewAndPlanItRead) {
  Slot s;
  model::SlotConditions view(4);
  s.env.twin().conditions(s.env.slot(), view);
  oracle::RiskPlanner reference = oracle::make_twin_planner(s.config);
  model::Allocation dt_opt(4);
  reference.solve_at(view, std::vector<double>(4, s.config.baseline.dt_opt_miss_risk), dt_opt);
  for (const ActionSpace space : {ActionSpace::kDirect, ActionSpace::kGuided, ActionSpace::kResidual}) {
    ActionMapping m(s.config, learner_for(space), s.planned, s.belief);
    m.begin_slot(s.env);
    const model::SlotConditions* v = m.planning_view();
    ASSERT_EQ(v != nullptr, space != ActionSpace::kDirect) << to_string(space);
    if (v) {
      EXPECT_EQ(v->tiles, view.tiles);
      EXPECT_EQ(v->channel_gain, view.channel_gain);
      EXPECT_EQ(v->rate_bias, view.rate_bias);
      EXPECT_EQ(v->cpu_bias, view.cpu_bias);
      EXPECT_EQ(v->bias_unit, view.bias_unit);
    }
    // The learner's one planned-risk solve (residual solved it in
    // begin_slot; the baseline reads the same), as a fresh solve gives it.
    const model::Allocation& plan = s.planned.at(view);
    EXPECT_EQ(plan.resolution, dt_opt.resolution) << to_string(space);
    EXPECT_EQ(plan.bandwidth_hz, dt_opt.bandwidth_hz) << to_string(space);
    EXPECT_EQ(plan.cpu_hz, dt_opt.cpu_hz) << to_string(space);
  }
}

}  // namespace
}  // namespace dtec::learner
