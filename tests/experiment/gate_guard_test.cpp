// The deployment gate's hfQoE guard: with a gate_hfqoe_margin above 0 and
// the measured hfQoE history under the threshold plus it, a gated learner
// executes dt-opt's own decision (with its 2K fallback), so a world it runs
// in evolves exactly as under dt-opt; without the guard (margin 0, the
// default), or with a history above it, it executes the gate's choice
// (dt-opt's plan, or its own action on the probes).
#include <gtest/gtest.h>

#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/learner/learner_policy.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"

namespace dtec {
namespace {

constexpr int kSlotsPerRound = 20;
constexpr int kRounds = 3;

Config gated_config(double hfqoe_th, double margin) {
  Config c = default_config();
  c.system.slots_per_round = kSlotsPerRound;
  c.system.hfqoe_th = hfqoe_th;
  AgentConfig& a = c.agent.gated;
  a.ddpg.hidden_units = 16;
  a.ddpg.batch_size = 8;
  a.ddpg.learning_starts = 10;
  a.learner.gate_hfqoe_margin = margin;
  // Probes enough that the 60 slots are sure to hold some (at a share of
  // 0.05, seed 1's 60 slots all executed dt-opt's plan).
  a.learner.gate_probe_share = 0.3;
  return c;
}

/// The physical reward of every slot of kRounds rounds under `policy`.
std::vector<double> physical_rewards(const Config& c, policy::Policy& policy) {
  env::DtecEnv env(c, experiment::make_attention_trace(c, kRounds * kSlotsPerRound, 1));
  env.reset(1);
  std::vector<double> out;
  for (int t = 0; t < kRounds * kSlotsPerRound; ++t) {
    out.push_back(policy.step(env).info->physical_reward);
  }
  return out;
}

std::vector<double> dt_opt_rewards(const Config& c) {
  const policy::PolicyInfo& row = registry::builtin().at(policy::kDtOpt);
  const auto dt_opt = row.make(row, c, policy::PolicyOptions{});
  return physical_rewards(c, *dt_opt);
}

std::vector<double> gated_rewards(const Config& c) {
  const env::DtecEnv probe(c, experiment::make_attention_trace(c, kSlotsPerRound, 1));
  learner::LearnerPolicy learner(registry::builtin().at(policy::kFperCddpg), c, c.agent.gated,
                                 probe.state_dim(), 1);
  return physical_rewards(c, learner);
}

TEST(DeploymentGate, ItsHfqoeGuardExecutesDtOptsOwnDecisionNearTheThreshold) {
  // A guard above every history (hfQoE is in [0, 1]): every slot is dt-opt's.
  const Config guarded = gated_config(0.97, 0.1);
  EXPECT_EQ(gated_rewards(guarded), dt_opt_rewards(guarded));
  // No guard (the default), and one under every history: the gate's own
  // choice executes, which is not dt-opt's decision on every slot (the
  // probes are the learner's).
  EXPECT_EQ(default_config().agent.gated.learner.gate_hfqoe_margin, 0.0);
  for (const Config& unguarded : {gated_config(0.97, 0.0), gated_config(0.0, 1e-9)}) {
    EXPECT_NE(gated_rewards(unguarded), dt_opt_rewards(unguarded));
  }
}

}  // namespace
}  // namespace dtec
