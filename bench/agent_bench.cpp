// The agent's hot paths at the paper's network size (profile "paper": 3 × 256
// hidden units, batch 64) and the DTEC dimensions for K users (state 14K + 1,
// action 4K): one full update per replay variant (Table IV), action
// selection, and a whole round of Algorithm 1 (100 slots of explore, env
// step, store and update).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "bench_support.hpp"
#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/learner/learner_policy.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/experiment/update_timing.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/rng.hpp"

namespace {

using dtec::replay::ReplayKind;

/// Arg 0: replay kind (0 uniform/CDDPG, 1 PER, 2 FPER); arg 1: K.
void BM_Agent_Update(benchmark::State& state) {
  const auto kind = static_cast<ReplayKind>(state.range(0));
  const int users = static_cast<int>(state.range(1));
  const dtec::AgentConfig config = dtec::default_config().agent.paper;
  auto agent = dtec::experiment::make_update_ready_agent(config, kind, users, 1);
  for (int i = 0; i < 20; ++i) agent->update();
  for (auto _ : state) benchmark::DoNotOptimize(agent->update());
  state.SetLabel(kind == ReplayKind::kUniform       ? "cddpg"
                 : kind == ReplayKind::kPrioritized ? "per-cddpg"
                                                    : "fper-cddpg");
}
BENCHMARK(BM_Agent_Update)
    ->ArgNames({"replay", "K"})
    ->ArgsProduct({{static_cast<long>(ReplayKind::kUniform), static_cast<long>(ReplayKind::kPrioritized),
                    static_cast<long>(ReplayKind::kFreshness)},
                   {2, 4, 8, 16}})
    ->Unit(benchmark::kMillisecond);

/// μ(s) for one state (DdpgAgent::act, the deterministic policy), K = 4.
void BM_Agent_Act(benchmark::State& state) {
  const int users = static_cast<int>(state.range(0));
  const dtec::AgentConfig config = dtec::default_config().agent.paper;
  dtec::agent::DdpgAgent agent(config, ReplayKind::kFreshness,
                               dtec::experiment::dtec_state_dim(users),
                               dtec::experiment::dtec_action_dim(users), 1);
  dtec::Rng rng(2);
  std::vector<float> s(static_cast<std::size_t>(dtec::experiment::dtec_state_dim(users)));
  std::vector<float> a(static_cast<std::size_t>(dtec::experiment::dtec_action_dim(users)));
  for (float& x : s) x = static_cast<float>(rng.uniform(-1, 1));
  for (auto _ : state) {
    agent.act(s, a);
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(BM_Agent_Act)->ArgName("K")->Arg(4)->Arg(16)->Unit(benchmark::kMicrosecond);

/// One round of Algorithm 1 with FPER-CDDPG at K = 4: 100 slots, each
/// explore + environment step + store + one update, after the replay has
/// passed learning_starts (the steady state of a run).
void BM_Algorithm1_Round(benchmark::State& state) {
  const int users = 4;
  const int rounds = 200;
  const dtec::Config c = dtec::bench::config_for(users);
  const int per_round = c.system.slots_per_round;
  const auto trace = dtec::bench::trace_for(users, rounds * per_round + 1);
  dtec::env::DtecEnv env(c, trace);
  env.reset(1);
  dtec::learner::LearnerPolicy policy(dtec::registry::builtin().at(dtec::policy::kFperCddpg), c,
                                      c.agent.paper, env.state_dim(), 1);
  auto run_round = [&] {
    for (int i = 0; i < per_round; ++i) benchmark::DoNotOptimize(policy.step(env));
  };
  // Past learning_starts and a few updates.
  while (policy.agent().updates() < 200) run_round();
  for (auto _ : state) {
    if (env.slot() + per_round >= env.total_slots()) {
      state.PauseTiming();
      env.reset(1);
      state.ResumeTiming();
    }
    run_round();
  }
}
BENCHMARK(BM_Algorithm1_Round)->Unit(benchmark::kMillisecond);

}  // namespace
