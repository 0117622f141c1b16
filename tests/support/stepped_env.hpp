#pragma once
// The paper's configuration on Table III's trace (trace_fixture.hpp), reset
// with seed 3 and stepped with the all-zero action: a DTEC environment with
// feedback behind it, for the learner tests that read a DecisionContext.
#include <vector>

#include "dtec/env/dtec_env.hpp"
#include "trace_fixture.hpp"

namespace dtec::test {

struct SteppedEnv {
  Config config = default_config();
  env::DtecEnv env;
  std::vector<float> action;
  /// `users` users (the configuration's K) over a trace of `slots` slots.
  SteppedEnv(int users, int slots)
      : env(config, table3_trace(users, slots)), action(static_cast<std::size_t>(4 * users), 0.0f) {
    env.reset(3);
  }
  void step() { env.step(action); }
};

}  // namespace dtec::test
