// The per-user subproblem against brute force: a fine grid over the free
// ln r for max QoE − λ·E(u; θ), with and without a QoE floor, and the
// closed-form least cost against the latency it buys.
#include "dtec/oracle/user_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dtec/util/rng.hpp"

namespace dtec::oracle {
namespace {

UserProblem random_user(Rng& rng, int nfree) {
  UserProblem u;
  const double lo[3] = {std::log(0.125), std::log(0.25), 0.0};
  const double hi[3] = {std::log(0.25), std::log(0.5), 0.0};
  for (int a = 0; a < 3; ++a) {
    u.alpha[a] = rng.uniform(0.002, 0.02);
    u.beta[a] = rng.uniform(0.002, 0.03);
    u.slope[a] = rng.uniform(0.2, 3.0);
    u.ulo[a] = lo[a];
    u.uhi[a] = hi[a];
  }
  u.nfree = nfree;
  u.level[0] = 0;
  u.level[1] = 1;
  u.a_fixed = u.alpha[2] + (nfree < 2 ? u.alpha[1] * 0.5 : 0.0);
  u.c_fixed = u.beta[2] + (nfree < 2 ? u.beta[1] * 0.5 : 0.0);
  u.q_fixed = rng.uniform(5, 10);
  u.deadline_s = 0.15;
  u.qoe_lo = u.qoe(u.ulo);
  u.qoe_hi = u.qoe(u.uhi);
  return u;
}

double objective(const UserProblem& up, double theta, double price, const double* u) {
  UserPoint p;
  p.u[0] = u[0];
  p.u[1] = u[1];
  evaluate_point(up, theta, p);
  return p.qoe - price * p.e;
}

TEST(UserProblem, LeastCostMeetsTheDeadlineExactly) {
  Rng rng(3);
  for (int i = 0; i < 50; ++i) {
    const UserProblem up = random_user(rng, 2);
    const double theta = std::exp(rng.uniform(-3, 3));
    UserPoint p;
    p.u[0] = rng.uniform(up.ulo[0], up.uhi[0]);
    p.u[1] = rng.uniform(up.ulo[1], up.uhi[1]);
    evaluate_point(up, theta, p);
    const double a = up.a_fixed + up.alpha[0] * std::exp(p.u[0]) + up.alpha[1] * std::exp(p.u[1]);
    const double c = up.c_fixed + up.beta[0] * std::exp(p.u[0]) + up.beta[1] * std::exp(p.u[1]);
    EXPECT_NEAR(a / p.b + c / p.f, up.deadline_s, 1e-12);
    EXPECT_NEAR(p.b + theta * p.f, p.e, 1e-12 * p.e);
    // Any other split of the same latency costs more.
    for (double x : {0.3, 0.5, 0.7}) {
      const double b = a / (x * up.deadline_s), f = c / ((1 - x) * up.deadline_s);
      EXPECT_GE(b + theta * f, p.e * (1 - 1e-12));
    }
  }
}

TEST(UserProblem, SolveMatchesGridSearch) {
  Rng rng(4);
  for (int i = 0; i < 60; ++i) {
    const int nfree = 1 + static_cast<int>(rng.uniform_index(2));
    const UserProblem up = random_user(rng, nfree);
    const double theta = std::exp(rng.uniform(-2, 2));
    const double price = std::exp(rng.uniform(0, 6));
    const bool with_floor = i % 3 == 0;
    const double floor = with_floor ? rng.uniform(up.qoe_lo, up.qoe_hi) : kNoFloor;
    UserPoint p;
    ASSERT_TRUE(solve_user(up, theta, price, floor, p));
    EXPECT_GE(p.qoe, floor - 1e-9);
    const double got = objective(up, theta, price, p.u);
    double best = -1e300;
    const int n = 400;
    for (int x = 0; x <= n; ++x) {
      for (int y = 0; y <= (nfree == 2 ? n : 0); ++y) {
        double u[2] = {up.ulo[0] + (up.uhi[0] - up.ulo[0]) * x / n,
                       up.ulo[1] + (up.uhi[1] - up.ulo[1]) * y / n};
        if (up.qoe(u) < floor) continue;
        best = std::max(best, objective(up, theta, price, u));
      }
    }
    EXPECT_GE(got, best - 1e-9) << "case " << i;
    if (with_floor) continue;
    // KKT in the box: zero gradient inside, pointing outwards at a bound.
    for (int j = 0; j < nfree; ++j) {
      const double h = 1e-6;
      double up_u[2] = {p.u[0], p.u[1]}, dn_u[2] = {p.u[0], p.u[1]};
      up_u[j] += h;
      dn_u[j] -= h;
      const double g =
          (objective(up, theta, price, up_u) - objective(up, theta, price, dn_u)) / (2 * h);
      const double tol = 1e-5 * (1 + up.slope[j]);
      if (p.u[j] <= up.ulo[j] + 1e-12) {
        EXPECT_LE(g, tol) << "case " << i;
      } else if (p.u[j] >= up.uhi[j] - 1e-12) {
        EXPECT_GE(g, -tol) << "case " << i;
      } else {
        EXPECT_NEAR(g, 0.0, tol) << "case " << i;
      }
    }
  }
}

TEST(UserProblem, PriceLimitsAndDemandSlope) {
  Rng rng(5);
  const UserProblem up = random_user(rng, 2);
  const double theta = 1.3;
  UserPoint top, bottom, mid, mid2;
  solve_user(up, theta, 0.0, kNoFloor, top);
  solve_user(up, theta, kInfinitePrice, kNoFloor, bottom);
  EXPECT_DOUBLE_EQ(top.qoe, up.qoe_hi);
  EXPECT_DOUBLE_EQ(bottom.qoe, up.qoe_lo);
  // Inside the price range the demand falls with the price, at the slope
  // reported (at a price where some level is strictly inside its range).
  const double lo = price_keeping_top(up, theta), hi = price_forcing_bottom(up, theta);
  ASSERT_LT(lo, hi);
  double price = 0;
  for (int i = 1; i < 20 && price == 0; ++i) {
    const double cand = lo * std::pow(hi / lo, i / 20.0);
    solve_user(up, theta, cand, kNoFloor, mid);
    if (mid.de_dlog_price < 0) price = cand;
  }
  ASSERT_GT(price, 0);
  mid2 = mid;
  solve_user(up, theta, price * (1 + 1e-6), kNoFloor, mid2);
  EXPECT_LT(mid2.e, mid.e);
  EXPECT_NEAR((mid2.e - mid.e) / std::log1p(1e-6), mid.de_dlog_price,
              1e-3 * std::abs(mid.de_dlog_price));
  // The floor binds when it is above the free optimum, and cannot exceed the top.
  UserPoint fl = mid;
  ASSERT_TRUE(solve_user(up, theta, price, 0.5 * (mid.qoe + up.qoe_hi), fl));
  EXPECT_NEAR(fl.qoe, 0.5 * (mid.qoe + up.qoe_hi), 1e-9);
  EXPECT_TRUE(fl.floor_active);
  UserPoint none = mid;
  EXPECT_FALSE(solve_user(up, theta, price, up.qoe_hi + 0.1, none));
}

}  // namespace
}  // namespace dtec::oracle
