// The oracle's hfQoE searches (hfqoe_search.hpp).
#include "hfqoe_search.hpp"

#include <algorithm>
#include <cmath>

#include "dtec/model/equations.hpp"

namespace dtec::oracle::detail {
namespace {

/// Sets user k of `a` (delivered at QoE `from`) to QoE `to` ≤ `from` by
/// moving its ln r towards the bottom of the box: QoE is linear and the
/// latency monotone along that segment, so the deadline still holds.
void lower_user(const OracleSetup& setup, const SlotProblem& s, model::Allocation& a, int k,
                double from, double to) {
  const UserProblem& u = s.up[k];
  const double span = from - u.qoe_lo;
  const double t = span > 0 ? std::clamp((to - u.qoe_lo) / span, 0.0, 1.0) : 1.0;
  for (int l = 0; l < 3; ++l) {
    if (s.truth->tiles[k][l] == 0) continue;
    const double ulo = std::log(setup.p.resolution_lo(l)), ucur = std::log(a.resolution[k][l]);
    a.resolution[k][l] = std::exp(ulo + t * (ucur - ulo));
  }
}

/// Builds inc.cand from shares x (2K values: bandwidth then CPU weights)
/// and lowering fractions l (K values in [0, 1]): per user the
/// QoE-maximising resolutions for exactly its resources, then its QoE
/// moved a fraction l_k of the way down to the bottom of its ranges.
void candidate_from_shares(const OracleSetup& setup, const SlotProblem& s, const Combination& c,
                           const std::vector<double>& x, const std::vector<double>& l,
                           model::Allocation& cand) {
  const int users = setup.users;
  const model::SlotConditions& truth = *s.truth;
  double sb = 0, sf = 0;
  for (int k = 0; k < users; ++k) {
    sb += x[k];
    sf += x[users + k];
  }
  for (int k = 0; k < users; ++k) {
    const double bw = sb > 0 ? (1.0 - kBudgetGuard) * setup.bmax * x[k] / sb : 0.0;
    const double cpu = sf > 0 ? (1.0 - kBudgetGuard) * setup.fmax * x[users + k] / sf : 0.0;
    cand.bandwidth_hz[k] = bw;
    cand.cpu_hz[k] = cpu;
    if (c.mode[k] == kTwoK) {
      const double r = setup.opt.twok_resolution;
      cand.resolution[k] = {r, r, r};
      continue;
    }
    const double rate = model::effective_amount(
        model::user_rate_bps(setup.p, k, bw, truth.channel_gain[k]), truth.rate_bias[k]);
    cand.resolution[k] = model::max_qoe_resolutions(
        setup.p, truth.tiles[k], rate, model::effective_amount(cpu, truth.cpu_bias[k]),
        setup.deadline);
    if (l[k] > 0) {
      const UserProblem& u = s.up[k];
      double q = u.q_fixed;  // QoE of these resolutions (eq. 3, delivered)
      for (int i = 0; i < u.nfree; ++i) {
        q += u.slope[u.level[i]] * std::log(cand.resolution[k][u.level[i]]);
      }
      lower_user(setup, s, cand, k, q, q - l[k] * (q - u.qoe_lo));
    }
  }
}

}  // namespace

HfqoeSearch::HfqoeSearch(int users)
    : start(users),
      qbuf(static_cast<std::size_t>(users), 0.0),
      xs(2 * static_cast<std::size_t>(users), 0.0),
      ls(static_cast<std::size_t>(users), 0.0) {}

void save_seed_from_best(const Incumbent& inc, HfqoeSearch& h) {
  Seed& start = h.start;
  start.alloc = inc.best;
  start.mode = inc.best_mode;
  for (std::size_t k = 0; k < start.qoe.size(); ++k) start.qoe[k] = inc.best_qoe[k];
  start.reward = inc.best_reward;
  start.hfqoe = inc.best_hfqoe;
  start.saturated = inc.best_saturated;
}

void lowering_search(const OracleSetup& setup, const SlotProblem& s, Combination& c,
                     Incumbent& inc, HfqoeSearch& h) {
  const int users = setup.users;
  const double hf_th = setup.hf_th;
  const Seed& start = h.start;
  const std::vector<double>& q0 = start.qoe;
  auto hf_with = [&](int k, double d) {
    for (int j = 0; j < users; ++j) h.qbuf[j] = q0[j];
    h.qbuf[k] -= d;
    return inc.evaluator.hfqoe_after(*s.fairness, h.qbuf);
  };
  for (int k = 0; k < users; ++k) {
    c.mode = start.mode;
    c.saturated = start.saturated;
    if (start.mode[k] != kFree && start.mode[k] != kFloor) continue;
    const double d_max = q0[k] - s.up[k].qoe_lo;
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
    inc.cand = start.alloc;
    lower_user(setup, s, inc.cand, k, q0[k], q0[k] - std::min(d_max, hit * (1 + 1e-9) + 1e-12));
    judge(setup, s, c, inc);
  }
}

void compass_search(const OracleSetup& setup, const SlotProblem& s, Combination& c,
                    Incumbent& inc, HfqoeSearch& h, int budget) {
  const int users = setup.users;
  const double hf_th = setup.hf_th;
  const Seed& start = h.start;
  std::vector<double>& xs = h.xs;
  std::vector<double>& ls = h.ls;
  const int dim = 3 * users;
  for (int k = 0; k < users; ++k) {
    xs[k] = start.alloc.bandwidth_hz[k] / setup.bmax;
    xs[users + k] = start.alloc.cpu_hz[k] / setup.fmax;
    ls[k] = 0.0;
  }
  c.mode = start.mode;
  c.saturated = start.saturated;
  double current = hfqoe_surrogate(setup, start.reward, start.hfqoe), hf_current = start.hfqoe;
  int sweeps = 0;
  const int initial_budget = budget;
  auto value = [&]() {
    candidate_from_shares(setup, s, c, xs, ls, inc.cand);
    --budget;
    // Many users make a sweep long: the same verdict after a fixed count.
    if (hf_current < hf_th && initial_budget - budget >= kPenalisedEvaluations) budget = 0;
    return judge(setup, s, c, inc);
  };
  auto keep_if_better = [&]() {
    const double v = value();
    if (v > current + 1e-12) {
      current = v;
      hf_current = inc.evaluator.hfqoe();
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

}  // namespace dtec::oracle::detail
