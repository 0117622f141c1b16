// The C++ side of python/tests/test_equality.py: a scripted action sequence
// through DtecEnv and through the run loop, with nothing of the Python
// module in between.
//
//   dtec-python-reference steps CONFIG ROUNDS SEED    one line per slot:
//                                                     twin and physical reward (%.17g)
//   dtec-python-reference metrics CONFIG ROUNDS SEED  metrics.csv of a run of the same actions
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/experiment/round_metrics.hpp"
#include "dtec/experiment/simulation.hpp"
#include "dtec/util/error.hpp"

namespace {

/// The scripted actor output of slot t, exactly representable arithmetic so
/// that Python computes the same floats (python/tests/test_equality.py).
void scripted_action(int t, std::vector<float>& a) {
  for (int i = 0; i < static_cast<int>(a.size()); ++i) {
    a[i] = static_cast<float>(((t * 7 + i * 13) % 41) / 20.0 - 1.0);
  }
}

class Scripted final : public dtec::policy::Policy {
public:
  std::string_view name() const override { return "scripted"; }
  void decide(const dtec::policy::DecisionContext&, dtec::model::Allocation&) override {}
  dtec::policy::StepResult step(dtec::policy::Environment& env) override {
    action_.resize(env.action_dim());
    if (allocation_.users() != env.params().users()) allocation_.resize(env.params().users());
    scripted_action(env.slot(), action_);
    env.map_action(action_, allocation_);  // as DtecEnv::step(action) does
    return env.execute(allocation_);
  }

private:
  std::vector<float> action_;
  dtec::model::Allocation allocation_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s steps|metrics CONFIG ROUNDS SEED\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  const dtec::Config config = dtec::load_config(argv[2]);
  const int rounds = std::atoi(argv[3]);
  const auto seed = std::strtoull(argv[4], nullptr, 10);
  const auto trace =
      dtec::experiment::make_attention_trace(config, rounds * config.system.slots_per_round, seed);
  dtec::env::DtecEnv env(config, trace);
  if (mode == "steps") {
    env.reset(seed);
    std::vector<float> a(env.action_dim());
    for (int t = 0; t < env.total_slots(); ++t) {
      scripted_action(t, a);
      const auto r = env.step(a);
      std::printf("%.17g %.17g\n", r.info->twin_reward, r.info->physical_reward);
    }
    return 0;
  }
  Scripted policy;
  dtec::experiment::RunOptions o;
  o.algorithm = "scripted";
  o.rounds = rounds;
  o.seed = seed;
  const auto result = dtec::experiment::simulate(config, o, policy, env);
  std::fputs(dtec::experiment::metrics_csv(result.rounds).c_str(), stdout);
  return 0;
}
