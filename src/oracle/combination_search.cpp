// The oracle's search over combinations (combination_search.hpp).
#include "combination_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace dtec::oracle::detail {
namespace {

void leaf(const OracleSetup& setup, SlotProblem& s, Combination& c, Incumbent& inc,
          SearchState& ss) {
  if (!remember(setup, c, ss)) return;
  if (ss.solves_left <= 0) {
    ss.exhausted = true;
    return;
  }
  const int before = c.convex_solves;
  if (solve_combo(setup, s, c)) consider(setup, s, c, inc);
  if (c.convex_solves > before) {
    --ss.solves_left;
  } else if (--ss.infeasible_left <= 0) {
    ss.exhausted = true;
  }
}

/// Combinations whose bound is not above this are skipped: the best
/// reward without the hfQoE term (the exact search), or, in the second
/// pass, the best reward with it (combinations that might avoid the
/// hfQoE penalty the best one pays).
double prune_level(const Incumbent& inc, const SearchState& ss) {
  const double v = ss.hfqoe_pass ? inc.best_reward : inc.best_free;
  return v + 1e-9 * std::max(1.0, std::abs(v));
}

/// Depth-first over the users in dfs_order; level i decides user
/// dfs_order[i].
void dfs(const OracleSetup& setup, SlotProblem& s, Combination& c, Incumbent& inc,
         SearchState& ss, int i, double partial) {
  const int users = setup.users;
  if (ss.exhausted || partial + ss.rest_max[i] <= prune_level(inc, ss)) return;
  if (i == users) {
    leaf(setup, s, c, inc, ss);
    return;
  }
  const int k = ss.dfs_order[i];
  int opts[4] = {kOut, kFree, kFloor, kTwoK};
  const auto& v = ss.option_value[k];
  std::sort(opts, opts + 4, [&](int x, int y) { return v[x] > v[y]; });
  for (int o : opts) {
    if (!(v[o] > -kInf)) continue;
    c.mode[k] = static_cast<char>(o);
    if (o != kOut) {
      // Serving more users only costs more: if the users decided so far do
      // not fit, no completion does.
      for (int j = i + 1; j < users; ++j) c.mode[ss.dfs_order[j]] = kOut;
      if (!fits(setup, s, c)) {
        if (--ss.infeasible_left <= 0) ss.exhausted = true;
        if (ss.exhausted) return;
        continue;
      }
    }
    dfs(setup, s, c, inc, ss, i + 1, partial + v[o]);
    if (ss.exhausted) return;
  }
}

}  // namespace

SearchState::SearchState(int users, const OracleOptions& options) {
  const auto k = static_cast<std::size_t>(users);
  option_value.resize(k);
  rest_max.assign(k + 1, 0.0);
  seen_cap = std::max(0, options.max_search_solves) * 5 + 4;
  seen.assign(static_cast<std::size_t>(seen_cap) * k, 0);
  order.assign(k, 0);
  dfs_order.assign(k, 0);
  ratio.assign(k, 0.0);
}

void SearchState::reset() {
  seen_count = 0;
  upper_bound = 0;
  proven = false;
}

bool remember(const OracleSetup& setup, const Combination& c, SearchState& ss) {
  const auto n = static_cast<std::size_t>(setup.users);
  for (int i = 0; i < ss.seen_count; ++i) {
    if (std::memcmp(&ss.seen[static_cast<std::size_t>(i) * n], c.mode.data(), n) == 0) {
      return false;
    }
  }
  if (ss.seen_count < ss.seen_cap) {
    std::memcpy(&ss.seen[static_cast<std::size_t>(ss.seen_count++) * n], c.mode.data(), n);
  }
  return true;
}

void greedy_start(const OracleSetup& setup, const SlotProblem& s, Combination& c,
                  SearchState& ss) {
  double th = 1, v = 0;
  crossing(setup, s, c, false, th, v);
  int n = 0;
  for (int k = 0; k < setup.users; ++k) {
    if (!s.servable[k]) continue;
    bottom_point(s.up[k], th, c.tmp[k]);
    const double gain =
        s.up[k].qoe_lo - (s.up[k].qoe_lo < setup.qoe_th ? setup.pen_qoe : 0.0) + setup.pen_qoe;
    ss.ratio[k] = gain / c.tmp[k].e;
    // Insertion into the order by descending ratio (no allocation).
    int i = n++;
    while (i > 0 && ss.ratio[ss.order[i - 1]] < ss.ratio[k]) {
      ss.order[i] = ss.order[i - 1];
      --i;
    }
    ss.order[i] = k;
  }
  // The admitted users first (they fit together: Admission), then the
  // others by ratio while they fit.
  for (int k = 0; k < setup.users; ++k) c.mode[k] = s.required[k] ? kFree : kOut;
  for (int i = 0; i < n; ++i) {
    if (s.required[ss.order[i]]) continue;
    c.mode[ss.order[i]] = kFree;
    if (!fits(setup, s, c)) c.mode[ss.order[i]] = kOut;
  }
}

void swap_search(const OracleSetup& setup, SlotProblem& s, Combination& c, Incumbent& inc,
                 SearchState& ss) {
  const int users = setup.users;
  const double pen_qoe = setup.pen_qoe;
  int budget = setup.opt.max_search_solves;
  while (budget > 0) {
    c.mode = inc.best_mode;
    const double lam = inc.best_lambda, th = inc.best_theta;
    // Value of each user at the best prices: served users from the best
    // solution's modes, the others as if served freely.
    for (int k = 0; k < users; ++k) {
      ss.ratio[k] = -kInf;
      if (c.mode[k] == kOut && !s.servable[k]) continue;
      UserPoint& q = c.tmp[k];
      const UserProblem& u = c.mode[k] == kTwoK ? s.up2k[k] : s.up[k];
      solve_user(u, th, inc.best_saturated ? 0.0 : lam, floor_of(setup, c, k), q);
      ss.ratio[k] = q.qoe - (q.qoe < setup.qoe_th ? pen_qoe : 0.0) -
                    (inc.best_saturated ? 0.0 : lam * q.e);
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
        if (c.mode[in] != kOut || ss.ratio[in] == -kInf) continue;
        for (int out = -1; out < users; ++out) {
          if (out >= 0 && (c.mode[out] == kOut || s.required[out])) continue;
          const double gain =
              ss.ratio[in] + pen_qoe - (out >= 0 ? ss.ratio[out] + pen_qoe : 0.0);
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
      c.mode[bi] = kFree;
      if (bo >= 0) c.mode[bo] = kOut;
      if (fits(setup, s, c) && remember(setup, c, ss)) {
        --budget;
        const double before = inc.best_reward;
        if (solve_combo(setup, s, c)) consider(setup, s, c, inc);
        improved = inc.best_reward > before + 1e-12;
      }
      c.mode = inc.best_mode;
    }
    if (!improved) break;
  }
}

void branch_and_bound(const OracleSetup& setup, SlotProblem& s, Combination& c, Incumbent& inc,
                      SearchState& ss, double lam, double th, bool sat) {
  const int users = setup.users;
  const double pen_qoe = setup.pen_qoe, qoe_th = setup.qoe_th;
  for (int k = 0; k < users; ++k) {
    auto& v = ss.option_value[k];
    // An admitted user is never left out.
    v = {s.required[k] ? -kInf : -pen_qoe, -kInf, -kInf, -kInf};
    if (s.servable2k[k]) {
      const UserProblem& w = s.up2k[k];
      UserPoint& q = c.tmp2[k];
      evaluate_point(w, th, q);
      v[kTwoK] = w.q_fixed - (w.q_fixed < qoe_th ? pen_qoe : 0.0) - (sat ? 0.0 : lam * q.e);
    }
    if (!s.servable[k]) continue;
    double pi_free, q_free, pi_floor = -kInf;
    if (sat) {
      pi_free = q_free = s.up[k].qoe_hi;
      if (s.liftable[k]) pi_floor = s.up[k].qoe_hi;
    } else {
      c.tmp[k].u[0] = c.pt[k].u[0];
      c.tmp[k].u[1] = c.pt[k].u[1];
      solve_user(s.up[k], th, lam, kNoFloor, c.tmp[k]);
      pi_free = c.tmp[k].qoe - lam * c.tmp[k].e;
      q_free = c.tmp[k].qoe;
      if (s.liftable[k]) {
        c.tmp2[k] = c.tmp[k];
        if (solve_user(s.up[k], th, lam, setup.floor_qoe, c.tmp2[k])) {
          pi_floor = c.tmp2[k].qoe - lam * c.tmp2[k].e;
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
    const auto& v = ss.option_value[k];
    double first = -kInf, second = -kInf;
    for (double x : v) {
      if (x > first) {
        second = first;
        first = x;
      } else if (x > second) {
        second = x;
      }
    }
    ss.ratio[k] = first - second;
    int i = k;
    while (i > 0 && ss.ratio[ss.dfs_order[i - 1]] < ss.ratio[k]) {
      ss.dfs_order[i] = ss.dfs_order[i - 1];
      --i;
    }
    ss.dfs_order[i] = k;
  }
  ss.rest_max[users] = 0;
  for (int i = users - 1; i >= 0; --i) {
    const auto& v = ss.option_value[ss.dfs_order[i]];
    ss.rest_max[i] = ss.rest_max[i + 1] + std::max({v[0], v[1], v[2], v[3]});
  }
  ss.upper_bound = base_value + ss.rest_max[0];
  const int max_solves = setup.opt.max_search_solves;
  ss.exhausted = false;
  ss.hfqoe_pass = false;
  ss.solves_left = max_solves;
  ss.infeasible_left = 2 * std::max(1, max_solves);
  dfs(setup, s, c, inc, ss, 0, base_value);
  ss.proven = !ss.exhausted && !setup.psd;
  if (!(setup.opt.hfqoe_search && s.fairness && inc.best_hf_penalty)) return;
  // The best pays the hfQoE penalty: other combinations within ϖ2 of it
  // (e.g. serving a different set of users) may not.
  ss.exhausted = false;
  ss.hfqoe_pass = true;
  ss.solves_left = max_solves;
  ss.infeasible_left = 2 * std::max(1, max_solves);
  dfs(setup, s, c, inc, ss, 0, base_value);
  ss.hfqoe_pass = false;
}

}  // namespace dtec::oracle::detail
