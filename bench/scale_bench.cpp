// Scale: K = 2 … 64 users (docs/performance.md, "Scale to 64 users").
// The per-slot decision of the oracle, the causal bound and dt-opt on a
// running environment (the step between decisions is not timed), under
// both resource_scaling rules: fixed (Table II's budgets for the whole cell,
// the paper's setting: overloaded at large K) and per_user (K / 4 times
// them: each user keeps K = 4's share). Users beyond the listed four are
// placed by extend_uniform, as `dtec run` places them. Then the tuned
// FPER-CDDPG's gradient update at K's dimensions (guided actions: K).
// Arg 0: K; arg 1: 0 fixed, 1 per_user.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "dtec/learner/action_mapping.hpp"
#include "bench_support.hpp"
#include "dtec/agent/ddpg.hpp"
#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/oracle/risk_planner.hpp"
#include "dtec/util/rng.hpp"

namespace {

using dtec::ResourceScaling;

dtec::Config scale_config(const benchmark::State& state) {
  dtec::Config c = dtec::default_config();
  c.system.users = static_cast<int>(state.range(0));
  c.system.user_placement = dtec::UserPlacement::kExtendUniform;
  c.system.resource_scaling = state.range(1) ? ResourceScaling::kPerUser : ResourceScaling::kFixed;
  dtec::validate(c);
  return c;
}

enum class Controller { kOracle, kCausal, kDtOpt };

std::unique_ptr<dtec::policy::Policy> make(Controller which, const dtec::Config& c,
                                           const dtec::env::DtecEnv& env) {
  switch (which) {
    case Controller::kOracle: return std::make_unique<dtec::oracle::OraclePolicy>(c, env);
    case Controller::kCausal: return std::make_unique<dtec::oracle::ExpectedRewardPolicy>(c, env);
    case Controller::kDtOpt: break;
  }
  return std::make_unique<dtec::oracle::ExpectedRewardPolicy>(c);
}

/// Slots decided before timing: past the first, where a young hfQoE
/// horizon keeps the penalty searches busy (as BM_Oracle_Decide and
/// BM_DtOpt_Decide warm up). Fewer beyond K = 16, where a causal decision
/// takes seconds; the rest of the young horizon's cost is then in the
/// figure (docs/performance.md says so).
int warm_up_slots(Controller which, int users) {
  const int base = which == Controller::kOracle ? 1000 : 200;
  if (users <= 16) return base;
  const double shrink = 16.0 / users;
  return std::max(2, static_cast<int>(base * (which == Controller::kCausal ? shrink * shrink : shrink)));
}

template <Controller kWhich>
void BM_Scale_Decide(benchmark::State& state) {
  const dtec::Config c = scale_config(state);
  const int users = c.system.users;
  const int warm = warm_up_slots(kWhich, users);
  const int slots = warm + 2000;
  dtec::env::DtecEnv env(c, dtec::bench::trace_for(users, slots));
  env.reset(1);
  const auto policy = make(kWhich, c, env);
  dtec::model::Allocation a(users);
  const auto warm_up = [&] {
    for (int s = 0; s < warm; ++s) {
      policy->decide(env, a);
      env.step_allocation(a);
    }
  };
  warm_up();
  double delivered = 0, decisions = 0;
  for (auto _ : state) {
    policy->decide(env, a);
    benchmark::DoNotOptimize(a.bandwidth_hz.data());
    state.PauseTiming();
    const auto r = env.step_allocation(a);
    for (const auto& u : r.info->physical->users) delivered += u.delivered ? 1 : 0;
    decisions += 1;
    if (env.slot() + 1 >= slots) {
      env.reset(1);
      warm_up();
    }
    state.ResumeTiming();
  }
  state.counters["delivery_rate"] = delivered / (decisions * users);
  state.counters["warm_up_slots"] = warm;
}

void scale_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"K", "per_user"})->ArgsProduct({{2, 4, 8, 16, 32, 64}, {0, 1}});
  b->Unit(benchmark::kMicrosecond);
}
BENCHMARK(BM_Scale_Decide<Controller::kOracle>)->Name("BM_Scale_Oracle_Decide")->Apply(scale_args);
BENCHMARK(BM_Scale_Decide<Controller::kCausal>)->Name("BM_Scale_Causal_Decide")->Apply(scale_args);
BENCHMARK(BM_Scale_Decide<Controller::kDtOpt>)->Name("BM_Scale_DtOpt_Decide")->Apply(scale_args);

/// One gradient update of FPER-CDDPG with the tuned profile (3 × 256,
/// batch 64, guided actions: one miss risk per user) at K users, on a full
/// replay of random transitions. Arg 0: K.
void BM_Scale_FperCddpg_Update(benchmark::State& state) {
  const int users = static_cast<int>(state.range(0));
  const dtec::AgentConfig config = dtec::default_config().agent.tuned;
  const int s_dim = dtec::env::DtecEnv::state_dim_for(users);
  const int a_dim = dtec::learner::ActionMapping::dim_for(config.learner.action_space, users);
  dtec::agent::DdpgAgent agent(config, dtec::replay::ReplayKind::kFreshness, s_dim, a_dim, 1);
  dtec::Rng rng(2);
  std::vector<float> s(static_cast<std::size_t>(s_dim)), a(static_cast<std::size_t>(a_dim)),
      s2(static_cast<std::size_t>(s_dim));
  const auto fill = [&rng](std::vector<float>& v) {
    for (float& x : v) x = static_cast<float>(rng.uniform(-1.0, 1.0));
  };
  fill(s);
  for (int i = 0; i < config.replay.capacity; ++i) {
    fill(a);
    fill(s2);
    agent.store(s, a, rng.uniform(-1.0, 1.0), s2, false);
    std::swap(s, s2);
  }
  for (int i = 0; i < 20; ++i) agent.update();
  for (auto _ : state) benchmark::DoNotOptimize(agent.update());
  state.counters["state_dim"] = s_dim;
  state.counters["action_dim"] = a_dim;
}
BENCHMARK(BM_Scale_FperCddpg_Update)
    ->ArgName("K")->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);

}  // namespace
