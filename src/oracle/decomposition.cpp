// The dual decomposition of one combination (docs/oracle.md, "Method" 3;
// the nesting is explained in decomposition.hpp).
#include "decomposition.hpp"

#include <algorithm>
#include <cmath>

#include "dtec/model/equations.hpp"
#include "root_finding.hpp"

namespace dtec::oracle::detail {
namespace {

enum class Inner { kInterior, kSlack, kInfeasible };

/// Least-cost (or top) points of the served users at θ into `out`; sums.
bool extreme_points(const OracleSetup& setup, const SlotProblem& s, const Combination& c,
                    double th, bool top, std::vector<UserPoint>& out, double& sb, double& sf,
                    double& se) {
  bool ok = true;
  sb = sf = se = 0;
  for (int k = 0; k < setup.users; ++k) {
    if (!c.served(k)) continue;
    if (top) {
      top_point(problem_of(s, c, k), th, out[k]);
    } else if (c.mode[k] == kFloor) {
      ok = solve_user(problem_of(s, c, k), th, kInfinitePrice, setup.floor_qoe, out[k]) && ok;
    } else {
      bottom_point(problem_of(s, c, k), th, out[k]);
    }
    sb += out[k].b;
    sf += out[k].f;
    se += out[k].e;
  }
  return ok;
}

/// Inner root: λ with Σ E_k = 1 + θ at θ.
Inner solve_lambda(const OracleSetup& setup, const SlotProblem& s, Combination& c, double th,
                   double& lam) {
  const int users = setup.users;
  const double target = 1.0 + th;
  double sb, sf, gtop, gmin;
  extreme_points(setup, s, c, th, true, c.tmp, sb, sf, gtop);
  if (gtop <= target) {
    for (int k = 0; k < users; ++k) if (c.served(k)) c.pt[k] = c.tmp[k];
    lam = 0;
    return Inner::kSlack;
  }
  extreme_points(setup, s, c, th, false, c.tmp, sb, sf, gmin);
  if (gmin > target) {
    for (int k = 0; k < users; ++k) if (c.served(k)) c.pt[k] = c.tmp[k];
    lam = kInf;
    return Inner::kInfeasible;
  }
  double lam_lo = kInf, lam_hi = 0;
  for (int k = 0; k < users; ++k) {
    if (!c.served(k) || problem_of(s, c, k).nfree == 0) continue;
    lam_lo = std::min(lam_lo, price_keeping_top(problem_of(s, c, k), th));
    lam_hi = std::max(lam_hi, price_forcing_bottom(problem_of(s, c, k), th));
  }
  // Below lam_lo every user sits at its top (G = gtop > target), above
  // lam_hi at its least-cost point (G = gmin ≤ target); widen for rounding.
  double xa = std::log(lam_lo) - 1e-6, xb = std::log(std::max(lam_hi, lam_lo)) + 1e-6;
  double g = 0, dg = 0;
  auto eval = [&](double x) {
    const double l = std::exp(x);
    g = dg = 0;
    for (int k = 0; k < users; ++k) {
      if (!c.served(k)) continue;
      solve_user(problem_of(s, c, k), th, l, floor_of(setup, c, k), c.pt[k]);
      g += c.pt[k].e;
      dg += c.pt[k].de_dlog_price;
    }
    return g - target;
  };
  double x = (lam > 0 && std::isfinite(lam)) ? std::clamp(std::log(lam), xa, xb)
                                             : 0.5 * (xa + xb);
  for (int it = 0; it < 200; ++it) {
    const double r = eval(x);
    if (std::abs(r) <= 1e-14 * target) break;
    if (r > 0) xa = x; else xb = x;  // G falls with λ
    double xn = dg < 0 ? x - r / dg : 0.5 * (xa + xb);
    if (!(xn > xa && xn < xb)) xn = 0.5 * (xa + xb);
    if (xb - xa < 1e-14 * std::max(1.0, std::abs(x))) break;
    x = xn;
  }
  lam = std::exp(x);
  return Inner::kInterior;
}

/// Outer root on ln θ. Returns false if the combination turned out not to fit.
bool solve_nested(const OracleSetup& setup, const SlotProblem& s, Combination& c,
                  double theta_guess) {
  double lam = c.lambda;
  Inner status = Inner::kInterior;
  auto h = [&](double y) {
    status = solve_lambda(setup, s, c, std::exp(y), lam);
    double sb = 0, sf = 0;
    for (int k = 0; k < setup.users; ++k) {
      if (!c.served(k)) continue;
      sb += c.pt[k].b;
      sf += c.pt[k].f;
    }
    return std::log(sb) - std::log(sf);
  };
  double a, fa, b, fb;
  if (!find_bracket(h, std::log(theta_guess), 0.25, a, fa, b, fb)) return false;
  const double y = brent_root(h, a, fa, b, fb, 1e-13, 200);
  h(y);  // leaves pt at the root
  c.theta = std::exp(y);
  c.lambda = lam;
  if (status == Inner::kInfeasible) return false;
  c.saturated = status == Inner::kSlack;
  return true;
}

void final_shares(const OracleSetup& setup, Combination& c) {
  const int users = setup.users;
  double sum_b = 0, sum_f = 0;
  for (int k = 0; k < users; ++k) {
    if (!c.served(k)) continue;
    sum_b += c.pt[k].b;
    sum_f += c.pt[k].f;
  }
  for (int k = 0; k < users; ++k) {
    c.share_b[k] = c.served(k) ? c.pt[k].b * (1.0 - kBudgetGuard) / sum_b : 0.0;
    c.share_f[k] = c.served(k) ? c.pt[k].f * (1.0 - kBudgetGuard) / sum_f : 0.0;
  }
}

}  // namespace

Combination::Combination(int users) {
  const auto k = static_cast<std::size_t>(users);
  mode.assign(k, kOut);
  pt.resize(k);
  tmp.resize(k);
  tmp2.resize(k);
  share_b.assign(k, 0.0);
  share_f.assign(k, 0.0);
}

bool crossing(const OracleSetup& setup, const SlotProblem& s, Combination& c, bool top,
              double& th_out, double& v_out) {
  bool any = false;
  for (int k = 0; k < setup.users; ++k) any = any || c.served(k);
  if (!any) {
    th_out = 1.0;
    v_out = 0.0;
    return true;
  }
  bool ok = true;
  double sb = 0, sf = 0, se = 0;
  auto h = [&](double y) {
    ok = extreme_points(setup, s, c, std::exp(y), top, c.tmp, sb, sf, se) && ok;
    return std::log(sb) - std::log(sf);
  };
  double a, fa, b, fb;
  if (!find_bracket(h, 0.0, 1.0, a, fa, b, fb)) return false;
  const double y = brent_root(h, a, fa, b, fb, 1e-12, 200);
  h(y);
  th_out = std::exp(y);
  v_out = std::max(sb, sf);
  return ok;
}

bool fits(const OracleSetup& setup, const SlotProblem& s, Combination& c) {
  double th = 1, v = 0;
  return crossing(setup, s, c, false, th, v) && v <= 1.0 - kFeasibleGuard;
}

bool solve_combo(const OracleSetup& setup, SlotProblem& s, Combination& c) {
  const int users = setup.users;
  const bool psd = setup.psd;
  int n = 0;
  for (int k = 0; k < users; ++k) n += c.served(k);
  c.saturated = false;
  if (n == 0) {
    c.lambda = 0;
    c.saturated = true;
    final_shares(setup, c);
    return true;
  }
  const int iterations = psd ? 40 : 1;
  for (int iter = 0; iter < iterations; ++iter) {
    if (psd) for (int k = 0; k < users; ++k) if (c.served(k)) set_alpha(setup, s, k);
    double th_min = 1, v_min = 0, th_top = 1, v_top = 0;
    if (!crossing(setup, s, c, false, th_min, v_min) || v_min > 1.0 - kFeasibleGuard) return false;
    if (iter == 0) ++c.convex_solves;
    if (!crossing(setup, s, c, true, th_top, v_top)) v_top = kInf;
    if (v_top <= 1.0) {
      // Every served user fits at the top of its ranges: nothing to trade.
      double sb, sf, se;
      extreme_points(setup, s, c, th_top, true, c.pt, sb, sf, se);
      c.theta = th_top;
      c.lambda = 0;
      c.saturated = true;
    } else {
      if (!solve_nested(setup, s, c, std::sqrt(th_min * th_top))) return false;
    }
    final_shares(setup, c);
    if (!psd) break;
    // psd: a user's spectral efficiency depends on its own bandwidth;
    // iterate to the fixed point at which the model's rate is exact.
    double change = 0;
    for (int k = 0; k < users; ++k) {
      if (!c.served(k)) continue;
      const double bw = c.share_b[k] * setup.bmax;
      const double e = model::effective_amount(
                           model::user_rate_bps(setup.p, k, bw, s.truth->channel_gain[k]),
                           s.truth->rate_bias[k]) /
                       bw;
      change = std::max(change, std::abs(e / s.efficiency[k] - 1.0));
      s.efficiency[k] = e;
    }
    if (change < 1e-12) break;
  }
  return true;
}

}  // namespace dtec::oracle::detail
