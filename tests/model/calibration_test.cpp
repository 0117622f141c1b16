// The rendering calibration (docs/model.md, "Rendering calibration"):
// on Table III's first slot with uniform allocation, mean gain and no bias,
// the 2K baseline's worst user sits at 125–135 ms and the top resolutions
// miss T_th for the farthest user, so the deadline binds.
#include <gtest/gtest.h>

#include "dtec/model/system.hpp"

namespace dtec::model {
namespace {

const gaze::TileCounts kTable3[4] = {{0, 13, 3}, {4, 11, 1}, {7, 8, 1}, {11, 4, 1}};

TEST(Calibration, TwoKWorstUserNear130ms) {
  const SystemParams p(default_config().system);
  double worst = 0;
  for (int k = 0; k < 4; ++k) {
    const double r = 4.0 / 9.0;
    const auto o = evaluate_user(p, k, kTable3[k], {r, r, r}, 2.5e6, 3.75e9, 1.0, 0, 0);
    EXPECT_TRUE(o.delivered);
    worst = std::max(worst, o.t_total_s);
  }
  EXPECT_GE(worst, 0.125);
  EXPECT_LE(worst, 0.135);
}

TEST(Calibration, TopResolutionsMissTheDeadlineForTheFarthestUser) {
  const SystemParams p(default_config().system);
  const auto far = evaluate_user(p, 0, kTable3[0], {0.25, 0.5, 1.0}, 2.5e6, 3.75e9, 1.0, 0, 0);
  EXPECT_FALSE(far.delivered);
  EXPECT_GT(far.t_total_s, 0.150);
}

}  // namespace
}  // namespace dtec::model
