// The Table IV timing library: dimensions agree with the environment, the
// prepared agent trains at once, and the JSON has the documented shape.
// Times are checked for being positive and finite only: speed goals live in
// `make bench` and docs/performance.md, not in tests.
#include "dtec/experiment/update_timing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../support/trace_fixture.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

Config config_with_users(int users) {
  Config c = default_config();
  c.system.users = users;
  while (static_cast<int>(c.system.user_positions_m.size()) < users) {
    const double i = static_cast<double>(c.system.user_positions_m.size());
    c.system.user_positions_m.push_back({5.0 + i, 2.0 + 0.5 * i});
  }
  return c;
}

TEST(UpdateTiming, DimensionsAreTheEnvironments) {
  for (const int k : {1, 2, 4, 8, 16}) {
    const env::DtecEnv env(config_with_users(k), test::table3_trace(k, 10));
    EXPECT_EQ(dtec_state_dim(k), env.state_dim()) << k << " users";
    EXPECT_EQ(dtec_action_dim(k), env.action_dim()) << k << " users";
  }
}

TEST(UpdateTiming, PreparedAgentHasAFullReplayAndTrains) {
  AgentConfig c = default_config().agent.paper;
  c.ddpg.hidden_units = 16;
  c.replay.capacity = 300;
  c.ddpg.learning_starts = 200;
  auto agent = make_update_ready_agent(c, replay::ReplayKind::kFreshness, 2, 1);
  EXPECT_EQ(agent->replay().size(), 300u);
  EXPECT_TRUE(agent->update().updated);
}

TEST(UpdateTiming, TableIvShape) {
  Config c = default_config();
  for (AgentConfig* a : {&c.agent.paper, &c.agent.tuned}) {  // small and quick
    a->ddpg.hidden_units = 16;
    a->replay.capacity = 200;
    a->ddpg.learning_starts = 100;
  }
  UpdateTimingOptions o;
  o.repetitions = 3;
  o.warmup = 1;
  const nlohmann::json t = table_iv_timings(c, o);
  for (const char* k : {"cddpg", "per-cddpg", "fper-cddpg"}) {
    ASSERT_TRUE(t["update_ms"][k].is_number()) << k;
    const double x = t["update_ms"][k].get<double>();
    EXPECT_TRUE(std::isfinite(x) && x > 0) << k << ": " << x;
  }
  ASSERT_EQ(t["fper_cddpg_update_ms_by_users"].size(), 4u);
  for (const char* k : {"2", "4", "8", "16"}) {
    const double x = t["fper_cddpg_update_ms_by_users"][k].get<double>();
    EXPECT_TRUE(std::isfinite(x) && x > 0) << k << " users: " << x;
  }
  EXPECT_EQ(t["settings"]["profile"], "paper");
  EXPECT_EQ(t["settings"]["hidden_units"], 16);
}

TEST(UpdateTiming, RejectsBadOptions) {
  UpdateTimingOptions o;
  o.repetitions = 0;
  EXPECT_THROW(o.validate(), InputError);
  o.repetitions = 1;
  o.warmup = -1;
  EXPECT_THROW(o.validate(), InputError);
  o.warmup = 0;
  o.profile = "nope";
  EXPECT_THROW(table_iv_timings(default_config(), o), InputError);
}

}  // namespace
}  // namespace dtec::experiment
