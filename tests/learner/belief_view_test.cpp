// The learner's view of a slot: the twin's own with channel_belief = "twin";
// with an estimator, the learner's own estimate, fed each slot's measured
// gains once, reset by a new run and carried by a checkpoint.
#include "dtec/learner/belief_view.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "../support/stepped_env.hpp"

namespace dtec::learner {
namespace {

constexpr int kUsers = 4;

struct World : test::SteppedEnv {
  World() : SteppedEnv(kUsers, 400) {}
};

model::SlotConditions view_of(const BeliefView& b, const policy::DecisionContext& context) {
  model::SlotConditions out(kUsers);
  b.conditions(context, out);
  return out;
}

TEST(BeliefView, TheTwinsBeliefIsTheTwinsView) {
  World run;
  BeliefView b(run.config, ChannelBelief::kTwin);
  EXPECT_FALSE(b.own());
  b.trust(true);
  EXPECT_FALSE(b.trusted()) << "no belief of its own to trust";
  for (int t = 0; t < 3; ++t) {
    b.observe(run.env);
    model::SlotConditions twin(kUsers);
    run.env.twin().conditions(run.env.slot(), twin);
    const model::SlotConditions v = view_of(b, run.env);
    EXPECT_EQ(v.fading, twin.fading);
    EXPECT_EQ(v.channel_gain, twin.channel_gain);
    EXPECT_EQ(v.tiles, twin.tiles);
    run.step();
  }
  std::stringstream none;
  b.save(none);
  EXPECT_TRUE(none.str().empty()) << "the format without a belief of its own";
}

TEST(BeliefView, AnOwnBeliefLearnsEachMeasuredGainOnce) {
  World run;
  BeliefView b(run.config, ChannelBelief::kLast);
  TwinConfig last = run.config.twin;
  last.channel_estimator = ChannelEstimator::kLast;
  twin::ChannelEstimate expected(kUsers, last);
  EXPECT_TRUE(b.own());
  EXPECT_FALSE(b.trusted()) << "the twin's view until its plan selector trusts it";
  for (int t = 0; t < twin::ChannelEstimate::kMinResiduals + 5; ++t) {
    b.observe(run.env);
    b.observe(run.env);  // a second look at the same slot records nothing
    if (t > 0) expected.record(run.env.last_feedback().channel_gain);
    run.step();
  }
  b.observe(run.env);
  expected.record(run.env.last_feedback().channel_gain);
  model::SlotConditions twin(kUsers);
  run.env.twin().conditions(run.env.slot(), twin);
  EXPECT_EQ(view_of(b, run.env).fading, twin.fading) << "untrusted: the twin's";
  b.trust(true);
  const model::SlotConditions v = view_of(b, run.env);
  EXPECT_NE(v.fading, twin.fading);
  EXPECT_EQ(v.tiles, twin.tiles) << "only the channel is the learner's own";
  EXPECT_EQ(v.rate_bias, twin.rate_bias);
  for (int k = 0; k < kUsers; ++k) {
    EXPECT_EQ(v.channel_gain[k], expected.point_gain(k));
    EXPECT_EQ(v.fading->quantile(k, 0.01), expected.quantile(k, 0.01));
    EXPECT_NE(v.fading->quantile(k, 0.01), twin.fading->quantile(k, 0.01));
  }
}

TEST(BeliefView, ANewRunStartsItAfreshAndACheckpointCarriesIt) {
  World run;
  BeliefView b(run.config, ChannelBelief::kScored);
  for (int t = 0; t < 120; ++t) {
    b.observe(run.env);
    run.step();
  }
  b.observe(run.env);
  std::stringstream saved;
  b.save(saved);
  BeliefView restored(run.config, ChannelBelief::kScored);
  restored.load(saved);
  b.trust(true);
  restored.trust(true);
  for (int t = 0; t < 30; ++t) {
    restored.observe(run.env);
    b.observe(run.env);
    const model::SlotConditions x = view_of(b, run.env), y = view_of(restored, run.env);
    for (int k = 0; k < kUsers; ++k) {
      ASSERT_EQ(x.fading->quantile(k, 0.02), y.fading->quantile(k, 0.02));
      ASSERT_EQ(x.channel_gain[k], y.channel_gain[k]);
    }
    run.step();
  }
  run.env.reset(3);
  b.observe(run.env);
  const model::SlotConditions fresh = view_of(b, run.env);
  for (int k = 0; k < kUsers; ++k) {
    EXPECT_EQ(fresh.fading->quantile(k, 0.02), model::rayleigh_fading().quantile(k, 0.02));
  }
}

}  // namespace
}  // namespace dtec::learner
