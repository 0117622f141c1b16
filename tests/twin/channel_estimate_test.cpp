#include "dtec/twin/channel_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "dtec/util/rng.hpp"

namespace dtec::twin {
namespace {

TwinConfig estimator(ChannelEstimator kind, int window = 1000) {
  TwinConfig c;
  c.channel_estimator = kind;
  c.channel_window_slots = window;
  return c;
}

TEST(ChannelEstimate, TheMeanEstimatorHasNoEstimate) {
  EXPECT_THROW(ChannelEstimate(2, estimator(ChannelEstimator::kMean)), std::invalid_argument);
}

TEST(ChannelEstimate, BelievesThePapersRayleighUntilItHasEnoughResiduals) {
  ChannelEstimate e(1, estimator(ChannelEstimator::kLast));
  const std::vector<double> gain{0.01};
  // The first gain gives no residual: kMinResiduals + 1 gains are needed.
  for (int i = 0; i <= ChannelEstimate::kMinResiduals; ++i) {
    EXPECT_DOUBLE_EQ(e.survival(0, 0.5), std::exp(-0.5));
    EXPECT_DOUBLE_EQ(e.quantile(0, 0.1), -std::log(0.9));
    EXPECT_DOUBLE_EQ(e.mean(0), 1.0);
    e.record(gain);
  }
  EXPECT_EQ(e.residuals(0), ChannelEstimate::kMinResiduals);
  // A constant gain: every residual of "last" is 0, so the belief sits at it.
  EXPECT_NEAR(e.mean(0), 0.01, 1e-12);
  EXPECT_NEAR(e.quantile(0, 0.5), 0.01, 1e-12);
}

TEST(ChannelEstimate, QuantileAndSurvivalAreInverses) {
  for (auto kind : {ChannelEstimator::kLast, ChannelEstimator::kEwma, ChannelEstimator::kFitted}) {
    ChannelEstimate e(2, estimator(kind, 200));
    Rng rng(5);
    std::vector<double> g(2);
    for (int t = 0; t < 500; ++t) {
      g[0] = rng.exponential();
      g[1] = 0.3 * rng.exponential();
      e.record(g);
    }
    for (int k = 0; k < 2; ++k) {
      for (double q : {1e-4, 0.001, 0.003, 0.05, 0.5, 0.9, 0.999, 0.99999}) {
        const double h = e.quantile(k, q);
        ASSERT_GT(h, 0.0);
        EXPECT_NEAR(e.survival(k, h), 1.0 - q, 1e-9) << "q = " << q;
      }
      EXPECT_EQ(e.survival(k, 0.0), 1.0);
      EXPECT_EQ(e.survival(k, INFINITY), 0.0);
      EXPECT_GT(e.survival(k, 0.1), e.survival(k, 0.2));  // decreasing
    }
    EXPECT_THROW(e.quantile(0, 1.0), std::invalid_argument);
  }
}

// Calibration: a miss risk planned with the estimate is the miss rate met
// (each prediction is made before its gain is drawn).
double miss_rate(ChannelEstimator kind, double q, bool correlated) {
  ChannelEstimate e(1, estimator(kind));
  Rng rng(11);
  double shadow_db = 0;
  int misses = 0, planned = 0;
  std::vector<double> g(1);
  for (int t = 0; t < 60000; ++t) {
    // Correlated: 6 dB log-normal shadowing, AR(1) with 0.95 per slot.
    if (correlated) shadow_db = 0.95 * shadow_db + 6.0 * std::sqrt(1 - 0.95 * 0.95) * rng.normal();
    g[0] = std::pow(10.0, shadow_db / 10) * rng.exponential();
    if (t >= 2000) {
      ++planned;
      misses += g[0] < e.quantile(0, q);
    }
    e.record(g);
  }
  return static_cast<double>(misses) / planned;
}

TEST(ChannelEstimate, MeetsThePlannedMissRisk) {
  for (auto kind : {ChannelEstimator::kLast, ChannelEstimator::kEwma, ChannelEstimator::kFitted}) {
    for (bool correlated : {false, true}) {
      // q = 0.05 over 58,000 slots: binomial σ ≈ 0.0009; the window's
      // sampling error adds some, hence ±0.006.
      EXPECT_NEAR(miss_rate(kind, 0.05, correlated), 0.05, 0.006)
          << static_cast<int>(kind) << " correlated " << correlated;
    }
  }
}

TEST(ChannelEstimate, FittedPredictsAShadowedGainBetterThanThePaperTwinKnows) {
  // Slow shadowing is predictable: the fitted estimator's 1% quantile sits
  // far above Exp(1)'s (0.01) in a good shadow, and below it in a bad one.
  ChannelEstimate e(1, estimator(ChannelEstimator::kFitted));
  Rng rng(3);
  double s = 0;
  std::vector<double> g(1);
  double above = 0, below = 0;
  for (int t = 0; t < 20000; ++t) {
    s = 0.99 * s + 8.0 * std::sqrt(1 - 0.99 * 0.99) * rng.normal();
    g[0] = std::pow(10.0, s / 10);  // no small-scale fading
    e.record(g);
    if (t > 2000) {
      if (s > 8) above = std::max(above, e.quantile(0, 0.01));
      if (s < -8) below = std::max(below, e.quantile(0, 0.01));
    }
  }
  EXPECT_GT(above, 1.0);
  EXPECT_LT(below, 0.5);
}

TEST(ChannelEstimate, ScoredKeepsThePapersRayleighWhereTheChannelIsRayleigh) {
  // i.i.d. Exp(1) gains: Exp(1) is the truth, so it keeps the higher log
  // score and the belief stays exactly the paper's.
  ChannelEstimate e(4, estimator(ChannelEstimator::kScored));
  Rng rng(11);
  std::vector<double> g(4);
  int own = 0, scored = 0;
  for (int t = 0; t < 20000; ++t) {
    for (double& x : g) x = rng.exponential();
    e.record(g);
    for (int k = 0; k < 4; ++k) {
      if (e.residuals(k) < ChannelEstimate::kMinResiduals) continue;
      ++scored;
      if (e.believes_own(k)) ++own;
      if (!e.believes_own(k)) {
        ASSERT_EQ(e.quantile(k, 0.05), model::rayleigh_fading().quantile(k, 0.05));
      }
    }
  }
  EXPECT_GT(scored, 70000);
  EXPECT_LT(own, scored / 100) << "fitted's belief held in " << own << " of " << scored;
  EXPECT_LT(e.log_score_difference(0), 0.0);
}

TEST(ChannelEstimate, ScoredBelievesTheFittedEstimateWhereTheChannelHasMemory) {
  // Slow shadowing (8 dB) under Rayleigh fading: fitted predicts the
  // shadow, Exp(1) cannot, and the score hands the belief to fitted.
  ChannelEstimate scored(1, estimator(ChannelEstimator::kScored));
  ChannelEstimate fitted(1, estimator(ChannelEstimator::kFitted));
  Rng rng(5);
  double s = 0;
  std::vector<double> g(1);
  int own = 0, after = 0, first_own = -1;
  for (int t = 0; t < 5000; ++t) {
    s = 0.99 * s + 8.0 * std::sqrt(1 - 0.99 * 0.99) * rng.normal();
    g[0] = std::pow(10.0, s / 10) * rng.exponential();
    scored.record(g);
    fitted.record(g);
    if (scored.believes_own(0) && first_own < 0) first_own = t;
    if (t >= 500) {
      ++after;
      if (scored.believes_own(0)) {
        ++own;
        ASSERT_EQ(scored.quantile(0, 0.01), fitted.quantile(0, 0.01)) << "slot " << t;
      }
    }
  }
  EXPECT_GE(first_own, ChannelEstimate::kMinResiduals);
  EXPECT_LT(first_own, 300);
  EXPECT_GT(own, after * 95 / 100) << "fitted's belief held in " << own << " of " << after;
}

TEST(ChannelEstimate, ItsStateRoundTrips) {
  for (const ChannelEstimator kind : {ChannelEstimator::kFitted, ChannelEstimator::kScored}) {
    ChannelEstimate a(3, estimator(kind, 100));
    Rng rng(8);
    std::vector<double> g(3);
    for (int t = 0; t < 257; ++t) {
      for (double& x : g) x = rng.exponential();
      a.record(g);
    }
    std::stringstream bytes;
    bin::ArchiveWriter w(bytes, "test");
    a.save_state(w);
    ChannelEstimate b(3, estimator(kind, 100));
    bin::ArchiveReader r(bytes, "test");
    b.load_state(r);
    for (int t = 0; t < 50; ++t) {
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(a.quantile(k, 0.01), b.quantile(k, 0.01));
        ASSERT_EQ(a.mean(k), b.mean(k));
        ASSERT_EQ(a.log_score_difference(k), b.log_score_difference(k));
      }
      for (double& x : g) x = rng.exponential();
      a.record(g);
      b.record(g);
    }
  }
}

}  // namespace
}  // namespace dtec::twin
