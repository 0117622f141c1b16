// The feedback state features: what they hold after each slot, that a
// slot's feedback is absorbed once however often the state is written, and
// that a checkpoint carries them.
#include "dtec/learner/feedback_features.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "../support/stepped_env.hpp"

namespace dtec::learner {
namespace {

constexpr int kUsers = 4;

double log_gain(double h) { return std::clamp(std::log10(h), -4.0, 2.0) / 2.0; }

struct World : test::SteppedEnv {
  World() : SteppedEnv(kUsers, 50) {}
};

std::vector<float> written(FeedbackFeatures& f, const policy::DecisionContext& context) {
  std::vector<float> out(static_cast<std::size_t>(f.dim()));
  f.write(context, out);
  return out;
}

TEST(FeedbackFeatures, TwinStatesHaveNone) {
  EXPECT_EQ(FeedbackFeatures::dim_for(StateFeatures::kTwin, kUsers), 0);
  EXPECT_EQ(FeedbackFeatures::dim_for(StateFeatures::kFeedback, kUsers),
            FeedbackFeatures::kPerUser * kUsers);
}

TEST(FeedbackFeatures, HoldTheMeasuredGainsAndTheirAveragesAbsorbedOncePerSlot) {
  World run;
  FeedbackFeatures f(StateFeatures::kFeedback, kUsers);
  const std::vector<float> first = written(f, run.env);
  for (int k = 0; k < kUsers; ++k) {
    for (int i = 0; i < 4; ++i) EXPECT_EQ(first[5 * k + i], 0.0f) << "nothing measured at slot 0";
  }
  run.step();
  const double g1 = log_gain(run.env.last_feedback().channel_gain[0]);
  const std::vector<float> after_one = written(f, run.env);
  EXPECT_NEAR(after_one[0], g1, 1e-6);
  EXPECT_NEAR(after_one[1], g1, 1e-6) << "the averages start at the first measurement";
  EXPECT_NEAR(after_one[2], g1, 1e-6);
  EXPECT_EQ(written(f, run.env), after_one) << "the same slot's state again: nothing absorbed twice";
  run.step();
  const double g2 = log_gain(run.env.last_feedback().channel_gain[0]);
  ASSERT_NE(g1, g2);
  const std::vector<float> after_two = written(f, run.env);
  EXPECT_NEAR(after_two[0], g2, 1e-6);
  EXPECT_NEAR(after_two[1], g1 + 0.3 * (g2 - g1), 1e-6);
  EXPECT_NEAR(after_two[2], g1 + 0.05 * (g2 - g1), 1e-6);
  EXPECT_NEAR(after_two[3],
              run.env.last_feedback().rate_bias_fraction[0] - run.env.twin().rate_bias_estimate(0),
              1e-6);
  EXPECT_EQ(after_two[4], static_cast<float>(run.env.deliveries().age_slots(0) / 20.0));
}

TEST(FeedbackFeatures, ANewRunStartsThemAfresh) {
  World run;
  FeedbackFeatures f(StateFeatures::kFeedback, kUsers);
  written(f, run.env);
  run.step();
  run.step();
  written(f, run.env);
  run.env.reset(3);
  const std::vector<float> fresh = written(f, run.env);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(fresh[i], 0.0f);
}

TEST(FeedbackFeatures, ACheckpointCarriesThem) {
  World run;
  FeedbackFeatures f(StateFeatures::kFeedback, kUsers);
  for (int t = 0; t < 5; ++t) {
    written(f, run.env);
    run.step();
  }
  std::stringstream saved;
  f.save(saved);
  FeedbackFeatures restored(StateFeatures::kFeedback, kUsers);
  restored.load(saved);
  EXPECT_EQ(written(restored, run.env), written(f, run.env));
  // Without features nothing is written: the twin-state learner's format.
  std::stringstream none;
  FeedbackFeatures(StateFeatures::kTwin, kUsers).save(none);
  EXPECT_TRUE(none.str().empty());
}

}  // namespace
}  // namespace dtec::learner
