// "Deployable" is a type, not a promise: a deployable row's factory has no
// parameter for the world, its policy decides and steps on a context that
// holds none, and only the bounds' factories get the truth they read.
#include <gtest/gtest.h>

#include <memory>
#include <span>
#include <type_traits>

#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/policy/policy_info.hpp"
#include "dtec/registry/registry.hpp"

namespace dtec::experiment {
namespace {

// A deployable factory cannot receive the truth: its type has no place for it.
static_assert(std::is_same_v<policy::PolicyFactory,
                             std::unique_ptr<policy::Policy> (*)(const policy::PolicyInfo&,
                                                                 const Config&,
                                                                 const policy::PolicyOptions&)>);
static_assert(!std::is_invocable_v<policy::PolicyFactory, const policy::PolicyInfo&,
                                   const Config&, const policy::PolicyOptions&,
                                   const policy::WorldTruth&>);

/// The truth of an environment, counting who asks for it.
class CountingTruth final : public policy::WorldTruth {
public:
  explicit CountingTruth(const env::DtecEnv& env) : env_(env) {}
  const world::PhysicalWorld& world() const override {
    ++calls;
    return env_.world();
  }
  mutable int calls = 0;

private:
  const env::DtecEnv& env_;
};

/// An Environment that is only that: it forwards to a DtecEnv but is no
/// WorldTruth, so a policy stepped on it cannot reach the world even by a cast.
class ContextOnly final : public policy::Environment {
public:
  explicit ContextOnly(env::DtecEnv& env) : env_(env) {}
  int slot() const override { return env_.slot(); }
  std::span<const float> observation() const override { return env_.observation(); }
  int state_dim() const override { return env_.state_dim(); }
  int action_dim() const override { return env_.action_dim(); }
  const model::SystemParams& params() const override { return env_.params(); }
  const twin::DigitalTwin& twin() const override { return env_.twin(); }
  const model::HorizonFairness& fairness() const override { return env_.fairness(); }
  const model::HorizonFairness& twin_fairness() const override { return env_.twin_fairness(); }
  const world::Feedback& last_feedback() const override { return env_.last_feedback(); }
  const model::DeliveryLedger& deliveries() const override { return env_.deliveries(); }
  void map_action(std::span<const float> a, model::Allocation& out) const override {
    env_.map_action(a, out);
  }
  void action_of(const model::Allocation& a, std::span<float> out) const override {
    env_.action_of(a, out);
  }
  policy::StepResult execute(const model::Allocation& a) override { return env_.execute(a); }

private:
  env::DtecEnv& env_;
};

TEST(Deployable, FactoriesOfDeployableRowsNeverReceiveTheWorld) {
  Config c = default_config();
  c.system.slots_per_round = 10;
  c.agent.paper.learner.offline_rounds = 2;  // offline DDPG trains briefly in prepare
  const auto trace = make_attention_trace(c, 40, 1);
  int deployable = 0, bounds = 0;
  for (const policy::PolicyInfo& row : registry::builtin().rows()) {
    env::DtecEnv env(c, trace);
    env.reset(1);
    CountingTruth truth(env);
    policy::PolicyOptions options{"paper", 1, env.state_dim(), env.action_dim(), 0};
    auto p = make_policy(registry::builtin(), row.name, c, options, truth);
    p->prepare(c, trace, 1);
    ContextOnly context(env);
    for (int t = 0; t < 20; ++t) p->step(context);
    if (row.deployable()) {
      ++deployable;
      EXPECT_TRUE(row.make != nullptr && row.make_with_truth == nullptr) << row.name;
      EXPECT_EQ(truth.calls, 0) << row.name << " read the world";
    } else {
      ++bounds;
      EXPECT_TRUE(row.make == nullptr && row.make_with_truth != nullptr) << row.name;
      EXPECT_GT(truth.calls, 0) << row.name << " is a bound: it plans on the truth";
    }
  }
  EXPECT_EQ(bounds, 2);  // the oracle and the causal bound
  EXPECT_GE(deployable, 7);
  EXPECT_TRUE(registry::builtin().at(policy::kDtOpt).deployable());
  EXPECT_FALSE(registry::builtin().at(policy::kCausal).deployable());
}

}  // namespace
}  // namespace dtec::experiment
