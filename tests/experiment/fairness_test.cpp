// The fairness guarantee end to end: dt-opt in the paper's overloaded cell
// (K = 16, the paper's B_max and f_max), with and without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/policy/policy_info.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

struct Served {
  std::vector<int> delivered;  ///< per user
  int longest_gap = 0;         ///< most consecutive undelivered slots of any user
  double reward = 0;           ///< mean physical reward per slot
};

Served run(FairnessMode mode, int users, const char* algorithm, int slots, int warmup) {
  Config c = default_config();
  c.system.users = users;
  c.system.user_placement = UserPlacement::kExtendUniform;
  c.fairness.mode = mode;
  const auto trace = make_attention_trace(c, slots + warmup, 1);
  env::DtecEnv env(c, trace);
  env.reset(1);
  policy::PolicyOptions options{"tuned", 1, env.state_dim(), env.action_dim(), 0};
  auto p = make_policy(registry::builtin(), algorithm, c, options, env);
  p->prepare(c, trace, 1);
  Served s;
  s.delivered.assign(static_cast<std::size_t>(users), 0);
  for (int t = 0; t < warmup + slots; ++t) {
    const policy::StepResult r = p->step(env);
    if (t < warmup) continue;
    s.reward += r.info->physical_reward / slots;
    for (int k = 0; k < users; ++k) {
      s.delivered[k] += r.info->physical->users[k].delivered ? 1 : 0;
      s.longest_gap = std::max(s.longest_gap, env.deliveries().age_slots(k));
    }
  }
  return s;
}

double jain(const std::vector<int>& x) {
  double sum = 0, sq = 0;
  for (int v : x) {
    sum += v;
    sq += static_cast<double>(v) * v;
  }
  return sq > 0 ? sum * sum / (static_cast<double>(x.size()) * sq) : 1.0;
}

// 300 slots after 200 of warm-up (the first round's bias estimates are
// the defaults, and the young hfQoE horizon pays its penalty).
constexpr int kSlots = 300, kWarmup = 200;

TEST(FairnessGuarantee, DtOptStarvesNoUserAtK8) {
  const Served none = run(FairnessMode::kNone, 8, "dt-opt", kSlots, kWarmup);
  const Served fair = run(FairnessMode::kGuarantee, 8, "dt-opt", kSlots, kWarmup);
  EXPECT_GT(none.longest_gap, 2);  // without it, some user waits
  EXPECT_LE(fair.longest_gap, 2);  // max_starvation_slots
  EXPECT_GE(jain(fair.delivered), 0.95);
  EXPECT_GE(fair.reward, 0.95 * none.reward);
}

TEST(FairnessGuarantee, DtOptServesEveryUserInTheOverloadedCellAtK16) {
  // About 5.7 users fit per slot at the lowest resolutions; a gap of at most
  // 2 slots needs 16 / 3 = 5.3 on every three slots, so gaps of 3 remain on
  // the slots with fewer (docs/fairness.md).
  const Served none = run(FairnessMode::kNone, 16, "dt-opt", kSlots, kWarmup);
  const Served fair = run(FairnessMode::kGuarantee, 16, "dt-opt", kSlots, kWarmup);
  EXPECT_LT(jain(none.delivered), 0.95);
  EXPECT_GT(none.longest_gap, 10);
  EXPECT_GE(jain(fair.delivered), 0.95);
  EXPECT_LE(fair.longest_gap, 3);
  EXPECT_GE(fair.reward, 0.9 * none.reward);
}

TEST(FairnessGuarantee, TheGuidedLearnerServesTheRequiredUsers) {
  // Before it learns (its actor explores uniformly), the guided learner's
  // mapping already solves with the admission.
  const Served fair = run(FairnessMode::kGuarantee, 16, "fper-cddpg", 150, 100);
  EXPECT_GE(jain(fair.delivered), 0.95);
  EXPECT_LE(fair.longest_gap, 4);
}

TEST(FairnessGuarantee, TheDirectActionSpaceIsRefused) {
  Config c = default_config();
  c.fairness.mode = FairnessMode::kGuarantee;
  const auto trace = make_attention_trace(c, 10, 1);
  env::DtecEnv env(c, trace);
  env.reset(1);
  policy::PolicyOptions options{"paper", 1, env.state_dim(), env.action_dim(), 0};
  EXPECT_THROW(make_policy(registry::builtin(), "fper-cddpg", c, options, env), InputError);
}

}  // namespace
}  // namespace dtec::experiment
