// The oracle's solver (docs/oracle.md has the derivation).
//
// Units inside: bandwidth in units of B_max, CPU in units of f_max, so both
// budgets are 1 and the prices are O(1). For a fixed combination (which
// users are served, which are held at QoE ≥ QoE_th) the problem is convex;
// its KKT point is found by nesting two monotone 1-D root finds:
//   outer, on ln θ (θ = CPU price / bandwidth price): ln ΣB − ln Σf = 0;
//   inner, on ln λ: Σ_k E_k(λ; θ) = 1 + θ (the budget B + θ·f),
// where E_k = B_k + θ·f_k is user k's least cost at its optimum. At the
// root ΣB = Σf = 1: both budgets bind with positive prices, which with the
// per-user optimality is the KKT system of the convex problem.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "dtec/model/equations.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/oracle/user_problem.hpp"

namespace dtec::oracle {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The oracle aims at T_th·(1 − 1e-9) so that rounding in the physical
/// evaluation (delivered = T_k ≤ T_th) cannot miss the deadline.
constexpr double kDeadlineGuard = 1e-9;
/// Shares are scaled by 1 − 1e-12 so that rounding never exceeds a budget.
constexpr double kBudgetGuard = 1e-12;
/// A combination counts as feasible only with this slack at its least-cost
/// point, so that its dual solution has finite prices.
constexpr double kFeasibleGuard = 1e-9;
/// Floors aim a little above QoE_th: the final re-derivation of the
/// resolutions from rounded shares must not fall below the threshold.
constexpr double kFloorGuard = 1e-8;
constexpr double kLogThetaCap = 80.0;
/// Slope of the hfQoE searches' surrogate on the hfQoE deficit: a deficit
/// of 0.001 outweighs one unit of QoE.
constexpr double kHfqoeSlope = 1000.0;
/// The compass search gives up after this many evaluations (or four sweeps)
/// that leave the hfQoE penalty in place; four sweeps are 192 at K = 4.
constexpr int kPenalisedEvaluations = 200;

/// Brent's root finder (zeroin) on [a, b] with f(a)·f(b) ≤ 0.
template <class F>
double brent_root(F&& f, double a, double fa, double b, double fb, double xtol, int max_iter) {
  if (fa == 0) return a;
  if (fb == 0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < max_iter; ++it) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qq = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q; else p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

/// For an increasing f: walks from y0 (doubling steps) until f changes sign.
template <class F>
bool find_bracket(F&& f, double y0, double step, double& a, double& fa, double& b, double& fb) {
  a = y0;
  fa = f(a);
  b = a;
  fb = fa;
  if (fa == 0) return true;
  const double dir = fa < 0 ? 1.0 : -1.0;
  for (int i = 0; i < 64; ++i) {
    b = a + dir * step;
    fb = f(b);
    if (fb == 0 || (fb > 0) != (fa > 0)) return true;
    if (std::abs(b) > kLogThetaCap) return false;
    a = b;
    fa = fb;
    step *= 2;
  }
  return false;
}

enum class Inner { kInterior, kSlack, kInfeasible };

/// What the oracle does with one user in a combination.
enum Mode : char {
  kOut = 0,    ///< no resources: QoE 0, the QoE penalty
  kFree = 1,   ///< served, resolutions in their ranges
  kFloor = 2,  ///< served, resolutions in their ranges with QoE ≥ QoE_th
  kTwoK = 3,   ///< served with the 2K stream (OracleOptions::twok_stream)
};

/// A candidate the hfQoE searches start from.
struct Seed {
  model::Allocation alloc;
  std::vector<char> mode;
  std::vector<double> qoe;  ///< per user, under the truth
  double reward = 0;        ///< eq. 13
  double hfqoe = 1;
  bool saturated = false;
  explicit Seed(int users)
      : alloc(users), mode(static_cast<std::size_t>(users)), qoe(static_cast<std::size_t>(users)) {}
};

}  // namespace

struct SlotOracle::Impl {
  model::SystemParams p;
  OracleOptions opt;
  int users;
  double bmax, fmax, deadline, qoe_th, floor_qoe, pen_qoe, hf_th;
  bool psd;
  SlotEvaluator evaluator;
  OracleStats stats;

  const SlotTruth* truth = nullptr;
  const model::HorizonFairness* fairness = nullptr;

  // Per user, rebuilt every slot.
  std::vector<UserProblem> up;    ///< resolutions in their ranges
  std::vector<UserProblem> up2k;  ///< the 2K stream (no free level)
  std::vector<std::array<double, 3>> link_bits;  ///< bits over the link per unit r (÷ ω)
  std::vector<double> efficiency;                ///< (1 − ρ_R)·R_k/B_k (bit/s/Hz)
  std::vector<char> servable, liftable, servable2k;

  // The combination being solved (a Mode per user) and its solution.
  std::vector<char> mode;
  std::vector<UserPoint> pt, tmp, tmp2;
  std::vector<double> share_b, share_f;
  double lambda = 0, theta = 1;
  bool saturated = false;

  // Candidates.
  model::Allocation cand, best;
  Seed start;  ///< the candidate a local search runs from
  bool have_best = false;
  double best_reward = 0, best_free = 0, best_lambda = 0, best_theta = 1;
  bool best_saturated = false;
  int best_hf_penalty = 0;
  std::vector<char> best_mode;
  std::vector<double> best_qoe, qbuf, xs, ls;

  // Branch and bound.
  std::vector<std::array<double, 4>> option_value;  ///< per Mode
  std::vector<double> rest_max;
  std::vector<char> seen;  ///< remembered combinations, `users` chars each
  int seen_count = 0, seen_cap = 0;
  int solves_left = 0, infeasible_left = 0;
  bool exhausted = false;
  bool hfqoe_pass = false;
  std::vector<int> order, dfs_order;
  std::vector<double> ratio;

  Impl(const model::SystemParams& params, const OracleOptions& options)
      : p(params),
        opt(options),
        users(params.users()),
        bmax(params.config.bandwidth_max_hz),
        fmax(params.config.cpu_max_hz),
        deadline(params.config.deadline_s * (1.0 - kDeadlineGuard)),
        qoe_th(params.config.qoe_th),
        floor_qoe(params.config.qoe_th * (1.0 + kFloorGuard) + kFloorGuard),
        pen_qoe(params.config.penalty_qoe),
        hf_th(params.config.hfqoe_th),
        psd(params.config.noise_mode == NoiseMode::kPsd),
        evaluator(params),
        cand(params.users()),
        best(params.users()),
        start(params.users()) {
    const auto k = static_cast<std::size_t>(users);
    up.resize(k);
    up2k.resize(k);
    link_bits.resize(k);
    efficiency.assign(k, 0.0);
    servable.assign(k, 0);
    liftable.assign(k, 0);
    servable2k.assign(k, 0);
    mode.assign(k, kOut);
    pt.resize(k);
    tmp.resize(k);
    tmp2.resize(k);
    share_b.assign(k, 0.0);
    share_f.assign(k, 0.0);
    best_mode.assign(k, kOut);
    best_qoe.assign(k, 0.0);
    qbuf.assign(k, 0.0);
    xs.assign(2 * k, 0.0);
    ls.assign(k, 0.0);
    option_value.resize(k);
    rest_max.assign(k + 1, 0.0);
    seen_cap = std::max(0, options.max_search_solves) * 5 + 4;
    seen.assign(static_cast<std::size_t>(seen_cap) * k, 0);
    order.assign(k, 0);
    dfs_order.assign(k, 0);
    ratio.assign(k, 0.0);
  }

  bool served(int k) const { return mode[k] != kOut; }
  const UserProblem& prob(int k) const { return mode[k] == kTwoK ? up2k[k] : up[k]; }
  double floor_of(int k) const { return mode[k] == kFloor ? floor_qoe : kNoFloor; }

  // ---- the slot's data -------------------------------------------------

  /// Download coefficients from the spectral efficiency (both problems).
  void set_alpha(int k) {
    const double eff = efficiency[k];
    for (UserProblem* u : {&up[k], &up2k[k]}) {
      for (int a = 0; a < 3; ++a) {
        const double bits = link_bits[k][a];
        u->alpha[a] = bits == 0 ? 0.0 : (eff > 0 ? bits / (eff * bmax) : kInf);
      }
    }
    UserProblem& u = up[k];
    u.a_fixed = u.c_fixed = 0;
    for (int a = 0; a < 3; ++a) {
      const bool is_free = (u.nfree > 0 && u.level[0] == a) || (u.nfree > 1 && u.level[1] == a);
      if (is_free || truth->tiles[k][a] == 0) continue;
      const double r = std::exp(u.uhi[a]);
      u.a_fixed += u.alpha[a] * r;
      u.c_fixed += u.beta[a] * r;
    }
    UserProblem& v = up2k[k];
    v.a_fixed = v.c_fixed = 0;
    for (int a = 0; a < 3; ++a) {
      v.a_fixed += v.alpha[a] * opt.twok_resolution;
      v.c_fixed += v.beta[a] * opt.twok_resolution;
    }
  }

  static double bottom_latency(const UserProblem& u) {
    double a = u.a_fixed, c = u.c_fixed;
    for (int i = 0; i < u.nfree; ++i) {
      const double r = std::exp(u.ulo[u.level[i]]);
      a += u.alpha[u.level[i]] * r;
      c += u.beta[u.level[i]] * r;
    }
    return a + c;  // with all of B_max and f_max the latency is A/1 + C/1
  }

  void prepare() {
    const SystemConfig& c = p.config;
    const double psnr = model::psnr_db(true, c.psnr_epsilon);
    const double log_bits = std::log(c.tile_bits_max / c.tile_bits_th);
    for (int k = 0; k < users; ++k) {
      const gaze::TileCounts& tiles = truth->tiles[k];
      UserProblem& u = up[k];
      UserProblem& v = up2k[k];
      const double n = static_cast<double>(tiles[0] + tiles[1] + tiles[2]);
      const double cpu_unit = (1.0 - truth->cpu_bias_fraction[k]) * fmax;
      u.nfree = 0;
      u.q_fixed = 0;
      v.nfree = 0;
      v.q_fixed = 0;
      for (int a = 0; a < 3; ++a) {
        const double bits = model::level_gop_bits(tiles[a], c.tile_bits_max, c.frames_per_gop);
        link_bits[k][a] = bits / c.compression_ratio;
        const double cycles = bits * c.cycles_per_bit[a] * c.render_workload_scale;
        u.beta[a] = cycles == 0 ? 0.0 : (cpu_unit > 0 ? cycles / cpu_unit : kInf);
        u.slope[a] = n > 0 ? psnr * (a + 1) * tiles[a] / n : 0.0;
        u.ulo[a] = std::log(p.resolution_lo(a));
        u.uhi[a] = std::log(p.resolution_hi(a));
        u.q_fixed += u.slope[a] * log_bits;
        // The model has two adjustable levels (r_{k,3} is fixed); a third
        // would be held at its top.
        if (tiles[a] > 0 && u.uhi[a] > u.ulo[a] && u.nfree < 2) {
          u.level[u.nfree++] = a;
        } else {
          u.q_fixed += u.slope[a] * u.uhi[a];
        }
        v.beta[a] = u.beta[a];
        v.slope[a] = u.slope[a];
        v.ulo[a] = v.uhi[a] = std::log(opt.twok_resolution);
        v.q_fixed += u.slope[a] * (log_bits + v.uhi[a]);
      }
      u.deadline_s = v.deadline_s = deadline;
      u.qoe_lo = u.q_fixed;
      u.qoe_hi = u.q_fixed;
      for (int i = 0; i < u.nfree; ++i) {
        u.qoe_lo += u.slope[u.level[i]] * u.ulo[u.level[i]];
        u.qoe_hi += u.slope[u.level[i]] * u.uhi[u.level[i]];
      }
      v.qoe_lo = v.qoe_hi = v.q_fixed;
      // Spectral efficiency with the true gain and rate bias; in psd mode it
      // depends on B_k and is refined by solve_combo (start: uniform share).
      const double b0 = psd ? bmax / users : 1.0;
      efficiency[k] = (1.0 - truth->rate_bias_fraction[k]) *
                      model::user_rate_bps(p, k, b0, truth->channel_gain[k]) / b0;
      set_alpha(k);
      const double t_lo = bottom_latency(u);
      servable[k] = std::isfinite(t_lo) && t_lo <= deadline * (1.0 - kFeasibleGuard);
      liftable[k] = servable[k] && u.qoe_hi >= floor_qoe;
      const double t_2k = bottom_latency(v);
      servable2k[k] = opt.twok_stream && std::isfinite(t_2k) &&
                      t_2k <= deadline * (1.0 - kFeasibleGuard);
    }
  }

  // ---- one combination -------------------------------------------------

  /// Least-cost (or top) points of the served users at θ into `out`; sums.
  bool extreme_points(double th, bool top, std::vector<UserPoint>& out, double& sb, double& sf,
                      double& se) {
    bool ok = true;
    sb = sf = se = 0;
    for (int k = 0; k < users; ++k) {
      if (!served(k)) continue;
      if (top) {
        top_point(prob(k), th, out[k]);
      } else if (mode[k] == kFloor) {
        ok = solve_user(prob(k), th, kInfinitePrice, floor_qoe, out[k]) && ok;
      } else {
        bottom_point(prob(k), th, out[k]);
      }
      sb += out[k].b;
      sf += out[k].f;
      se += out[k].e;
    }
    return ok;
  }

  /// The θ at which the served users' least-cost (or top) points use equal
  /// shares of both budgets, and that share: the combination fits iff it
  /// is ≤ 1 (a supporting-hyperplane argument, docs/oracle.md).
  bool crossing(bool top, double& th_out, double& v_out) {
    bool any = false;
    for (int k = 0; k < users; ++k) any = any || served(k);
    if (!any) {
      th_out = 1.0;
      v_out = 0.0;
      return true;
    }
    bool ok = true;
    double sb = 0, sf = 0, se = 0;
    auto h = [&](double y) {
      ok = extreme_points(std::exp(y), top, tmp, sb, sf, se) && ok;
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

  bool fits() {
    double th = 1, v = 0;
    return crossing(false, th, v) && v <= 1.0 - kFeasibleGuard;
  }

  /// Inner root: λ with Σ E_k = 1 + θ at θ.
  Inner solve_lambda(double th, double& lam) {
    const double target = 1.0 + th;
    double sb, sf, gtop, gmin;
    extreme_points(th, true, tmp, sb, sf, gtop);
    if (gtop <= target) {
      for (int k = 0; k < users; ++k) if (served(k)) pt[k] = tmp[k];
      lam = 0;
      return Inner::kSlack;
    }
    extreme_points(th, false, tmp, sb, sf, gmin);
    if (gmin > target) {
      for (int k = 0; k < users; ++k) if (served(k)) pt[k] = tmp[k];
      lam = kInf;
      return Inner::kInfeasible;
    }
    double lam_lo = kInf, lam_hi = 0;
    for (int k = 0; k < users; ++k) {
      if (!served(k) || prob(k).nfree == 0) continue;
      lam_lo = std::min(lam_lo, price_keeping_top(prob(k), th));
      lam_hi = std::max(lam_hi, price_forcing_bottom(prob(k), th));
    }
    // Below lam_lo every user sits at its top (G = gtop > target), above
    // lam_hi at its least-cost point (G = gmin ≤ target); widen for rounding.
    double xa = std::log(lam_lo) - 1e-6, xb = std::log(std::max(lam_hi, lam_lo)) + 1e-6;
    double g = 0, dg = 0;
    auto eval = [&](double x) {
      const double l = std::exp(x);
      g = dg = 0;
      for (int k = 0; k < users; ++k) {
        if (!served(k)) continue;
        solve_user(prob(k), th, l, floor_of(k), pt[k]);
        g += pt[k].e;
        dg += pt[k].de_dlog_price;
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
  bool solve_nested(double theta_guess) {
    double lam = lambda;
    Inner status = Inner::kInterior;
    auto h = [&](double y) {
      status = solve_lambda(std::exp(y), lam);
      double sb = 0, sf = 0;
      for (int k = 0; k < users; ++k) {
        if (!served(k)) continue;
        sb += pt[k].b;
        sf += pt[k].f;
      }
      return std::log(sb) - std::log(sf);
    };
    double a, fa, b, fb;
    if (!find_bracket(h, std::log(theta_guess), 0.25, a, fa, b, fb)) return false;
    const double y = brent_root(h, a, fa, b, fb, 1e-13, 200);
    h(y);  // leaves pt at the root
    theta = std::exp(y);
    lambda = lam;
    if (status == Inner::kInfeasible) return false;
    saturated = status == Inner::kSlack;
    return true;
  }

  void final_shares() {
    double sum_b = 0, sum_f = 0;
    for (int k = 0; k < users; ++k) {
      if (!served(k)) continue;
      sum_b += pt[k].b;
      sum_f += pt[k].f;
    }
    for (int k = 0; k < users; ++k) {
      share_b[k] = served(k) ? pt[k].b * (1.0 - kBudgetGuard) / sum_b : 0.0;
      share_f[k] = served(k) ? pt[k].f * (1.0 - kBudgetGuard) / sum_f : 0.0;
    }
  }

  /// Solves the convex problem of the current combination (mode).
  /// False if it does not fit the budgets.
  bool solve_combo() {
    int n = 0;
    for (int k = 0; k < users; ++k) n += served(k);
    saturated = false;
    if (n == 0) {
      lambda = 0;
      saturated = true;
      final_shares();
      return true;
    }
    const int iterations = psd ? 40 : 1;
    for (int iter = 0; iter < iterations; ++iter) {
      if (psd) for (int k = 0; k < users; ++k) if (served(k)) set_alpha(k);
      double th_min = 1, v_min = 0, th_top = 1, v_top = 0;
      if (!crossing(false, th_min, v_min) || v_min > 1.0 - kFeasibleGuard) return false;
      if (iter == 0) ++stats.convex_solves;
      if (!crossing(true, th_top, v_top)) v_top = kInf;
      if (v_top <= 1.0) {
        // Every served user fits at the top of its ranges: nothing to trade.
        double sb, sf, se;
        extreme_points(th_top, true, pt, sb, sf, se);
        theta = th_top;
        lambda = 0;
        saturated = true;
      } else {
        if (!solve_nested(std::sqrt(th_min * th_top))) return false;
      }
      final_shares();
      if (!psd) break;
      // psd: a user's spectral efficiency depends on its own bandwidth;
      // iterate to the fixed point at which the model's rate is exact.
      double change = 0;
      for (int k = 0; k < users; ++k) {
        if (!served(k)) continue;
        const double bw = share_b[k] * bmax;
        const double e = (1.0 - truth->rate_bias_fraction[k]) *
                         model::user_rate_bps(p, k, bw, truth->channel_gain[k]) / bw;
        change = std::max(change, std::abs(e / efficiency[k] - 1.0));
        efficiency[k] = e;
      }
      if (change < 1e-12) break;
    }
    return true;
  }

  // ---- candidates --------------------------------------------------------

  /// The allocation of the current solution: its shares, and per user the
  /// QoE-maximising resolutions for exactly those shares under the truth
  /// (model::max_qoe_resolutions), which makes delivery exact.
  void make_candidate(model::Allocation& a) {
    for (int k = 0; k < users; ++k) {
      if (!served(k)) {
        a.bandwidth_hz[k] = 0;
        a.cpu_hz[k] = 0;
        for (int l = 0; l < 3; ++l) a.resolution[k][l] = p.resolution_lo(l);
        continue;
      }
      const double bw = share_b[k] * bmax, cpu = share_f[k] * fmax;
      a.bandwidth_hz[k] = bw;
      a.cpu_hz[k] = cpu;
      if (mode[k] == kTwoK) {
        a.resolution[k] = {opt.twok_resolution, opt.twok_resolution, opt.twok_resolution};
        continue;
      }
      const double rate = (1.0 - truth->rate_bias_fraction[k]) *
                          model::user_rate_bps(p, k, bw, truth->channel_gain[k]);
      a.resolution[k] = model::max_qoe_resolutions(
          p, truth->tiles[k], rate, (1.0 - truth->cpu_bias_fraction[k]) * cpu, deadline);
    }
  }

  /// Evaluates `cand` under the truth and keeps it if it is the best so far.
  /// Returns the search's surrogate of its reward (see hfqoe_surrogate).
  double judge() {
    ++stats.candidates;
    const double r = evaluator.reward(*truth, cand, fairness);
    best_free = std::max(best_free, evaluator.reward_without_hfqoe());
    const double surrogate = hfqoe_surrogate(r, evaluator.hfqoe());
    if (!have_best || r > best_reward) {
      std::swap(cand, best);
      have_best = true;
      best_reward = r;
      best_saturated = saturated;
      best_lambda = lambda;
      best_theta = theta;
      best_hf_penalty = evaluator.hfqoe_penalty();
      best_mode = mode;
      for (int k = 0; k < users; ++k) best_qoe[k] = evaluator.outcome().users[k].qoe;
      stats.hfqoe = evaluator.hfqoe();
    }
    return surrogate;
  }

  /// The current solution as a candidate.
  double consider() {
    make_candidate(cand);
    return judge();
  }

  /// What the hfQoE searches climb: the reward, plus a steep slope on the
  /// hfQoE deficit so that a step towards the threshold counts even while
  /// the penalty is still paid (the reward alone is flat there).
  double hfqoe_surrogate(double reward, double hf) const {
    return reward + kHfqoeSlope * std::min(0.0, hf - hf_th);
  }

  // ---- the search over combinations --------------------------------------

  bool remember() {
    const auto n = static_cast<std::size_t>(users);
    for (int i = 0; i < seen_count; ++i) {
      if (std::memcmp(&seen[static_cast<std::size_t>(i) * n], mode.data(), n) == 0) return false;
    }
    if (seen_count < seen_cap) {
      std::memcpy(&seen[static_cast<std::size_t>(seen_count++) * n], mode.data(), n);
    }
    return true;
  }

  /// When not all servable users fit: add them greedily by QoE gained per
  /// unit of least cost at the price ratio of their bottoms.
  void greedy_start() {
    double th = 1, v = 0;
    crossing(false, th, v);
    int n = 0;
    for (int k = 0; k < users; ++k) {
      if (!servable[k]) continue;
      bottom_point(up[k], th, tmp[k]);
      const double gain = up[k].qoe_lo - (up[k].qoe_lo < qoe_th ? pen_qoe : 0.0) + pen_qoe;
      ratio[k] = gain / tmp[k].e;
      // Insertion into the order by descending ratio (no allocation).
      int i = n++;
      while (i > 0 && ratio[order[i - 1]] < ratio[k]) {
        order[i] = order[i - 1];
        --i;
      }
      order[i] = k;
    }
    std::fill(mode.begin(), mode.end(), kOut);
    for (int i = 0; i < n; ++i) {
      mode[order[i]] = kFree;
      if (!fits()) mode[order[i]] = kOut;
    }
  }

  /// When not every servable user fits (many users): local search over
  /// the served set, adding a user or swapping one in for one out, in the
  /// order the best solution's prices rate the moves, first improvement
  /// taken. Each move is checked for fit, then solved exactly.
  void swap_search() {
    int budget = opt.max_search_solves;
    while (budget > 0) {
      mode = best_mode;
      const double lam = best_lambda, th = best_theta;
      // Value of each user at the best prices: served users from the best
      // solution's modes, the others as if served freely.
      for (int k = 0; k < users; ++k) {
        ratio[k] = -kInf;
        if (mode[k] == kOut && !servable[k]) continue;
        UserPoint& q = tmp[k];
        const UserProblem& u = mode[k] == kTwoK ? up2k[k] : up[k];
        solve_user(u, th, best_saturated ? 0.0 : lam, floor_of(k), q);
        ratio[k] = q.qoe - (q.qoe < qoe_th ? pen_qoe : 0.0) - (best_saturated ? 0.0 : lam * q.e);
      }
      bool improved = false;
      // Moves (in, out) with out = -1 for "add", best estimated gain first;
      // selected one at a time (no sorting buffer).
      double last = kInf;
      int last_in = -1, last_out = -2;
      for (int tries = 0; tries < users * users && budget > 0 && !improved; ++tries) {
        double best_gain = -kInf;
        int bi = -1, bo = -2;
        for (int in = 0; in < users; ++in) {
          if (mode[in] != kOut || ratio[in] == -kInf) continue;
          for (int out = -1; out < users; ++out) {
            if (out >= 0 && mode[out] == kOut) continue;
            const double gain = ratio[in] + pen_qoe - (out >= 0 ? ratio[out] + pen_qoe : 0.0);
            // Strictly after the previous move in (gain, in, out) order.
            const bool after = gain < last || (gain == last && (in > last_in ||
                                                                (in == last_in && out > last_out)));
            if (after && gain > best_gain) {
              best_gain = gain;
              bi = in;
              bo = out;
            }
          }
        }
        if (bi < 0) break;
        last = best_gain;
        last_in = bi;
        last_out = bo;
        mode[bi] = kFree;
        if (bo >= 0) mode[bo] = kOut;
        if (fits() && remember()) {
          --budget;
          const double before = best_reward;
          if (solve_combo()) consider();
          improved = best_reward > before + 1e-12;
        }
        mode = best_mode;
      }
      if (!improved) break;
    }
  }

  void leaf() {
    if (!remember()) return;
    if (solves_left <= 0) {
      exhausted = true;
      return;
    }
    const int before = stats.convex_solves;
    if (solve_combo()) consider();
    if (stats.convex_solves > before) {
      --solves_left;
    } else if (--infeasible_left <= 0) {
      exhausted = true;
    }
  }

  /// Combinations whose bound is not above this are skipped: the best
  /// reward without the hfQoE term (the exact search), or, in the second
  /// pass, the best reward with it (combinations that might avoid the
  /// hfQoE penalty the best one pays).
  double prune_level() const {
    const double v = hfqoe_pass ? best_reward : best_free;
    return v + 1e-9 * std::max(1.0, std::abs(v));
  }

  /// Depth-first over the users in dfs_order; level i decides user
  /// dfs_order[i].
  void dfs(int i, double partial) {
    if (exhausted || partial + rest_max[i] <= prune_level()) return;
    if (i == users) {
      leaf();
      return;
    }
    const int k = dfs_order[i];
    int opts[4] = {kOut, kFree, kFloor, kTwoK};
    const auto& v = option_value[k];
    std::sort(opts, opts + 4, [&](int x, int y) { return v[x] > v[y]; });
    for (int o : opts) {
      if (!(v[o] > -kInf)) continue;
      mode[k] = static_cast<char>(o);
      if (o != kOut) {
        // Serving more users only costs more: if the users decided so far do
        // not fit, no completion does.
        for (int j = i + 1; j < users; ++j) mode[dfs_order[j]] = kOut;
        if (!fits()) {
          if (--infeasible_left <= 0) exhausted = true;
          if (exhausted) return;
          continue;
        }
      }
      dfs(i + 1, partial + v[o]);
      if (exhausted) return;
    }
  }

  /// Branch and bound over the users' modes with the Lagrangian bound at
  /// prices (λ, θλ): for any combination, its reward without the hfQoE term
  /// is at most λ(1 + θ) + Σ_k v_k(mode), v_k the user's best value of
  /// QoE − penalty − λ(B + θf) in that mode (weak duality).
  void branch_and_bound(double lam, double th, bool sat) {
    for (int k = 0; k < users; ++k) {
      auto& v = option_value[k];
      v = {-pen_qoe, -kInf, -kInf, -kInf};
      if (servable2k[k]) {
        const UserProblem& w = up2k[k];
        UserPoint& q = tmp2[k];
        evaluate_point(w, th, q);
        v[kTwoK] = w.q_fixed - (w.q_fixed < qoe_th ? pen_qoe : 0.0) - (sat ? 0.0 : lam * q.e);
      }
      if (!servable[k]) continue;
      double pi_free, q_free, pi_floor = -kInf;
      if (sat) {
        pi_free = q_free = up[k].qoe_hi;
        if (liftable[k]) pi_floor = up[k].qoe_hi;
      } else {
        tmp[k].u[0] = pt[k].u[0];
        tmp[k].u[1] = pt[k].u[1];
        solve_user(up[k], th, lam, kNoFloor, tmp[k]);
        pi_free = tmp[k].qoe - lam * tmp[k].e;
        q_free = tmp[k].qoe;
        if (liftable[k]) {
          tmp2[k] = tmp[k];
          if (solve_user(up[k], th, lam, floor_qoe, tmp2[k])) {
            pi_floor = tmp2[k].qoe - lam * tmp2[k].e;
          }
        }
      }
      v[kFloor] = pi_floor;
      v[kFree] = q_free >= qoe_th ? pi_free : std::max(pi_floor, pi_free - pen_qoe);
    }
    const double base_value = sat ? 0.0 : lam * (1.0 + th);
    // Decisive users first, the closest calls last: a budgeted depth-first
    // search then spends its budget on the alternatives that matter.
    for (int k = 0; k < users; ++k) {
      const auto& v = option_value[k];
      double first = -kInf, second = -kInf;
      for (double x : v) {
        if (x > first) {
          second = first;
          first = x;
        } else if (x > second) {
          second = x;
        }
      }
      ratio[k] = first - second;
      int i = k;
      while (i > 0 && ratio[dfs_order[i - 1]] < ratio[k]) {
        dfs_order[i] = dfs_order[i - 1];
        --i;
      }
      dfs_order[i] = k;
    }
    rest_max[users] = 0;
    for (int i = users - 1; i >= 0; --i) {
      const auto& v = option_value[dfs_order[i]];
      rest_max[i] = rest_max[i + 1] + std::max({v[0], v[1], v[2], v[3]});
    }
    stats.upper_bound = base_value + rest_max[0];
    exhausted = false;
    hfqoe_pass = false;
    solves_left = opt.max_search_solves;
    infeasible_left = 2 * std::max(1, opt.max_search_solves);
    dfs(0, base_value);
    stats.proven = !exhausted && !psd;
    if (!(opt.hfqoe_search && fairness && best_hf_penalty)) return;
    // The best pays the hfQoE penalty: other combinations within ϖ2 of it
    // (e.g. serving a different set of users) may not.
    exhausted = false;
    hfqoe_pass = true;
    solves_left = opt.max_search_solves;
    infeasible_left = 2 * std::max(1, opt.max_search_solves);
    dfs(0, base_value);
    hfqoe_pass = false;
  }

  // ---- the hfQoE term ----------------------------------------------------

  /// Sets user k of `a` (delivered at QoE `from`) to QoE `to` ≤ `from` by
  /// moving its ln r towards the bottom of the box: QoE is linear and the
  /// latency monotone along that segment, so the deadline still holds.
  void lower_user(model::Allocation& a, int k, double from, double to) {
    const double span = from - up[k].qoe_lo;
    const double t = span > 0 ? std::clamp((to - up[k].qoe_lo) / span, 0.0, 1.0) : 1.0;
    for (int l = 0; l < 3; ++l) {
      if (truth->tiles[k][l] == 0) continue;
      const double ulo = std::log(p.resolution_lo(l)), ucur = std::log(a.resolution[k][l]);
      a.resolution[k][l] = std::exp(ulo + t * (ucur - ulo));
    }
  }

  /// Giving up QoE: one user at a time, the least QoE reduction (same
  /// resources, lower resolutions) that lifts hfQoE to its threshold.
  void lowering_search() {
    const std::vector<double>& q0 = start.qoe;
    auto hf_with = [&](int k, double d) {
      for (int j = 0; j < users; ++j) qbuf[j] = q0[j];
      qbuf[k] -= d;
      return evaluator.hfqoe_after(*fairness, qbuf);
    };
    for (int k = 0; k < users; ++k) {
      mode = start.mode;
      saturated = start.saturated;
      if (start.mode[k] != kFree && start.mode[k] != kFloor) continue;
      const double d_max = q0[k] - up[k].qoe_lo;
      if (q0[k] <= 0 || !(d_max > 0)) continue;
      // hfQoE need not be monotone in d: scan small steps geometrically and
      // the rest on a grid, then bisect between the last failure and the
      // first success.
      double fail = 0, hit = -1;
      for (int j = 0; j < 24 + 64 && hit < 0; ++j) {
        const double d = j < 24 ? std::ldexp(d_max, j - 30) : d_max * (j - 23) / 64.0;
        if (hf_with(k, d) >= hf_th) hit = d; else fail = d;
      }
      if (hit < 0) continue;
      for (int i = 0; i < 60 && hit - fail > 1e-12 * d_max; ++i) {
        const double mid = 0.5 * (fail + hit);
        if (hf_with(k, mid) >= hf_th) hit = mid; else fail = mid;
      }
      cand = start.alloc;
      lower_user(cand, k, q0[k], q0[k] - std::min(d_max, hit * (1 + 1e-9) + 1e-12));
      judge();
    }
  }

  /// Builds `cand` from shares x (2K values: bandwidth then CPU weights)
  /// and lowering fractions l (K values in [0, 1]): per user the
  /// QoE-maximising resolutions for exactly its resources, then its QoE
  /// moved a fraction l_k of the way down to the bottom of its ranges.
  void candidate_from_shares(const std::vector<double>& x, const std::vector<double>& l) {
    double sb = 0, sf = 0;
    for (int k = 0; k < users; ++k) {
      sb += x[k];
      sf += x[users + k];
    }
    for (int k = 0; k < users; ++k) {
      const double bw = sb > 0 ? (1.0 - kBudgetGuard) * bmax * x[k] / sb : 0.0;
      const double cpu = sf > 0 ? (1.0 - kBudgetGuard) * fmax * x[users + k] / sf : 0.0;
      cand.bandwidth_hz[k] = bw;
      cand.cpu_hz[k] = cpu;
      if (mode[k] == kTwoK) {
        cand.resolution[k] = {opt.twok_resolution, opt.twok_resolution, opt.twok_resolution};
        continue;
      }
      const double rate = (1.0 - truth->rate_bias_fraction[k]) *
                          model::user_rate_bps(p, k, bw, truth->channel_gain[k]);
      cand.resolution[k] = model::max_qoe_resolutions(
          p, truth->tiles[k], rate, (1.0 - truth->cpu_bias_fraction[k]) * cpu, deadline);
      if (l[k] > 0) {
        double q = up[k].q_fixed;  // QoE of these resolutions (eq. 3, delivered)
        for (int i = 0; i < up[k].nfree; ++i) {
          q += up[k].slope[up[k].level[i]] * std::log(cand.resolution[k][up[k].level[i]]);
        }
        lower_user(cand, k, q, q - l[k] * (q - up[k].qoe_lo));
      }
    }
  }

  /// Compass search around the best candidate over its shares and
  /// lowering fractions (3K coordinates), on the surrogate: first towards
  /// hfQoE_th, then for reward while keeping it; also pairwise transfers of
  /// a resource. Budgeted; gives up if four sweeps leave the penalty in place.
  void compass_search(int budget) {
    const int dim = 3 * users;
    for (int k = 0; k < users; ++k) {
      xs[k] = start.alloc.bandwidth_hz[k] / bmax;
      xs[users + k] = start.alloc.cpu_hz[k] / fmax;
      ls[k] = 0.0;
    }
    mode = start.mode;
    saturated = start.saturated;
    double current = hfqoe_surrogate(start.reward, start.hfqoe), hf_current = start.hfqoe;
    int sweeps = 0;
    const int initial_budget = budget;
    auto value = [&]() {
      candidate_from_shares(xs, ls);
      --budget;
      // Many users make a sweep long: the same verdict after a fixed count.
      if (hf_current < hf_th && initial_budget - budget >= kPenalisedEvaluations) budget = 0;
      return judge();
    };
    auto keep_if_better = [&]() {
      const double s = value();
      if (s > current + 1e-12) {
        current = s;
        hf_current = evaluator.hfqoe();
        return true;
      }
      return false;
    };
    for (double step = 0.25; step > 1e-4 && budget > 0;) {
      bool improved = false;
      // One coordinate: a user's weight of one resource (the others' shares
      // shrink in proportion), or its lowering fraction.
      for (int i = 0; i < dim && budget > 0; ++i) {
        double& v = i < 2 * users ? xs[i] : ls[i - 2 * users];
        for (double sgn : {1.0, -1.0}) {
          const double old = v;
          v = i < 2 * users ? std::max(0.0, old + sgn * step * std::max(old, 0.05))
                            : std::clamp(old + sgn * step, 0.0, 1.0);
          if (v == old) continue;
          if (keep_if_better()) {
            improved = true;
          } else {
            v = old;
          }
        }
      }
      // Transfers of one resource between two users: along the hfQoE
      // boundary single coordinates stall, pairs still move.
      for (int r = 0; r < 2 && budget > 0; ++r) {
        for (int i = 0; i < users && budget > 0; ++i) {
          for (int j = 0; j < users && budget > 0; ++j) {
            double& to = xs[r * users + i];
            double& from = xs[r * users + j];
            if (i == j || from <= 0) continue;
            const double old_to = to, old_from = from;
            const double d = std::min(from, step * std::max(from, 0.05));
            to += d;
            from -= d;
            if (keep_if_better()) {
              improved = true;
            } else {
              to = old_to;
              from = old_from;
            }
          }
        }
      }
      // Still paying the penalty after a few sweeps: out of reach from here
      // (e.g. a fresh horizon, where only exactly equal QoE avoids it).
      if (hf_current < hf_th && ++sweeps >= 4) break;
      if (!improved) step *= 0.5;
    }
  }

  /// The best candidate pays the hfQoE penalty: look for one that does not.
  void hfqoe_search() {
    save_seed_from_best();
    lowering_search();
    compass_search(opt.max_hfqoe_evaluations);
  }

  void save_seed_from_best() {
    start.alloc = best;
    start.mode = best_mode;
    for (int k = 0; k < users; ++k) start.qoe[k] = best_qoe[k];
    start.reward = best_reward;
    start.hfqoe = stats.hfqoe;
    start.saturated = best_saturated;
  }

  void solve(const SlotTruth& t, const model::HorizonFairness* f, model::Allocation& out) {
    truth = &t;
    fairness = f;
    stats = OracleStats{};
    have_best = false;
    best_free = -kInf;
    seen_count = 0;
    lambda = 0;
    prepare();

    for (int k = 0; k < users; ++k) mode[k] = servable[k] ? kFree : kOut;
    const bool greedy = !fits();
    if (greedy) greedy_start();
    remember();
    if (!solve_combo()) {
      // Cannot happen for a combination that fits; keep a valid answer anyway.
      std::fill(mode.begin(), mode.end(), kOut);
      solve_combo();
    }
    consider();
    if (greedy) swap_search();
    branch_and_bound(best_lambda, best_theta, best_saturated);
    if (opt.hfqoe_search && fairness && best_hf_penalty) {
      hfqoe_search();
    } else if (psd && !best_saturated) {
      // psd: the decomposition froze each user's spectral efficiency at its
      // own bandwidth (a fixed point, not the exact KKT point, which prices
      // bandwidth at dR/dB < R/B); a local search on the true reward
      // finishes the job.
      save_seed_from_best();
      compass_search(opt.max_hfqoe_evaluations);
    }

    out.resolution = best.resolution;  // same sizes: copy-assignment reuses storage
    out.bandwidth_hz = best.bandwidth_hz;
    out.cpu_hz = best.cpu_hz;
    stats.reward = best_reward;
    stats.served = stats.lifted = stats.twok = 0;
    for (int k = 0; k < users; ++k) {
      stats.served += best_mode[k] != kOut;
      stats.lifted += best_mode[k] == kFloor;
      stats.twok += best_mode[k] == kTwoK;
    }
  }
};

SlotOracle::SlotOracle(const model::SystemParams& params, const OracleOptions& options)
    : impl_(std::make_unique<Impl>(params, options)) {}

SlotOracle::~SlotOracle() = default;

void SlotOracle::solve(const SlotTruth& truth, const model::HorizonFairness* fairness,
                       model::Allocation& out) {
  if (truth.users() != impl_->users || out.users() != impl_->users) {
    throw std::invalid_argument("SlotOracle::solve: wrong number of users");
  }
  impl_->solve(truth, fairness, out);
}

const OracleStats& SlotOracle::stats() const { return impl_->stats; }

namespace {
OracleOptions with_twok_resolution(OracleOptions o, const Config& config) {
  o.twok_resolution = config.baseline.twok_resolution;
  return o;
}
}  // namespace

OraclePolicy::OraclePolicy(const Config& config, const OracleOptions& options)
    : params_(config.system),
      oracle_(params_, with_twok_resolution(options, config)),
      truth_(config.system.users) {}

void OraclePolicy::decide(const env::DtecEnv& env, model::Allocation& out) {
  truth_.read(env);
  oracle_.solve(truth_, &env.physical_fairness(), out);
}

}  // namespace dtec::oracle
