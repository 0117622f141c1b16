#pragma once
// Shared by the oracle tests: configurations for K users, random slots, and
// an independent reference search over the 2K-dimensional share space.
#include <algorithm>
#include <cmath>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/model/equations.hpp"
#include "dtec/model/fairness.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::test {

/// The paper's configuration with K users: the first K of Section IV-A's
/// positions, more placed like bench/env_bench.cpp does.
inline Config oracle_config(int users) {
  Config c = default_config();
  c.system.users = users;
  c.system.user_positions_m.resize(std::min<std::size_t>(users, c.system.user_positions_m.size()));
  while (static_cast<int>(c.system.user_positions_m.size()) < users) {
    const double i = static_cast<double>(c.system.user_positions_m.size());
    c.system.user_positions_m.push_back({5.0 + i, 2.0 + 0.5 * i});
  }
  return c;
}

/// A random slot: tiles like the synthetic gaze data (and heavier ones),
/// Rayleigh gains, biases in [0, 0.15].
inline void random_truth(Rng& rng, model::SlotConditions& t) {
  for (int k = 0; k < t.users(); ++k) {
    const int n3 = static_cast<int>(rng.uniform_index(5));       // 0..4
    const int n2 = 2 + static_cast<int>(rng.uniform_index(12));  // 2..13
    const int n1 = std::max(0, 16 - n2 - n3);
    t.tiles[k] = {static_cast<std::uint16_t>(n1), static_cast<std::uint16_t>(16 - n1 - n3),
                  static_cast<std::uint16_t>(n3)};
    t.channel_gain[k] = std::max(1e-3, rng.exponential());
    t.rate_bias[k] = rng.uniform(0.0, 0.15);
    t.cpu_bias[k] = rng.uniform(0.0, 0.15);
  }
}

/// A horizon state "as it stands" after `slots` random slots.
inline void warm_fairness(Rng& rng, int users, int slots, model::HorizonFairness& f) {
  f.reset();
  std::vector<double> q(static_cast<std::size_t>(users));
  for (int s = 0; s < slots; ++s) {
    for (double& v : q) v = rng.bernoulli(0.03) ? 0.0 : rng.uniform(9.0, 16.0);
    f.update(q);
  }
}

/// Allocation from shares x (2K values ≥ 0: bandwidth weights, then CPU
/// weights), with per-user QoE-maximising resolutions for exactly those
/// resources under the truth (model::max_qoe_resolutions).
inline void allocation_from_shares(const model::SystemParams& p, const model::SlotConditions& t,
                                   const std::vector<double>& x, model::Allocation& a) {
  const int users = p.users();
  double sb = 0, sf = 0;
  for (int k = 0; k < users; ++k) {
    sb += x[k];
    sf += x[users + k];
  }
  const double guard = 1.0 - 1e-12;
  for (int k = 0; k < users; ++k) {
    a.bandwidth_hz[k] = sb > 0 ? guard * p.config.bandwidth_max_hz * x[k] / sb : 0.0;
    a.cpu_hz[k] = sf > 0 ? guard * p.config.cpu_max_hz * x[users + k] / sf : 0.0;
    const double rate = model::effective_amount(
        model::user_rate_bps(p, k, a.bandwidth_hz[k], t.channel_gain[k]), t.rate_bias[k]);
    a.resolution[k] = model::max_qoe_resolutions(
        p, t.tiles[k], rate, model::effective_amount(a.cpu_hz[k], t.cpu_bias[k]),
        p.config.deadline_s * (1 - 1e-9));
  }
}

/// Reference: the best reward found by a coarse grid over the share space
/// followed by multi-start compass search (random starts and the best grid
/// points). Independent of the oracle's decomposition.
class ReferenceSearch {
public:
  ReferenceSearch(const model::SystemParams& p, int random_starts, int grid_per_resource)
      : p_(p), eval_(p), a_(p.users()), random_starts_(random_starts), grid_(grid_per_resource) {}

  double best(const model::SlotConditions& t, const model::HorizonFairness* f, Rng& rng) {
    const int users = p_.users(), dim = 2 * users;
    std::vector<double> x(static_cast<std::size_t>(dim), 1.0);
    // Grid: compositions of `grid_` units among K users per resource.
    std::vector<std::vector<double>> simplex;
    std::vector<int> c(static_cast<std::size_t>(users), 0);
    compositions(0, grid_, c, simplex);
    struct Scored {
      double r;
      std::vector<double> x;
    };
    std::vector<Scored> top;
    for (const auto& b : simplex) {
      for (const auto& fr : simplex) {
        for (int k = 0; k < users; ++k) {
          x[k] = b[k];
          x[users + k] = fr[k];
        }
        const double r = value(t, f, x);
        top.push_back({r, x});
        std::sort(top.begin(), top.end(),
                  [](const Scored& u, const Scored& v) { return u.r > v.r; });
        if (top.size() > 3) top.pop_back();
      }
    }
    double best = top.empty() ? -1e300 : top.front().r;
    std::vector<std::vector<double>> starts;
    for (const auto& s : top) starts.push_back(s.x);
    starts.push_back(std::vector<double>(static_cast<std::size_t>(dim), 1.0));  // uniform
    for (int i = 0; i < random_starts_; ++i) {
      std::vector<double> s(static_cast<std::size_t>(dim));
      for (double& v : s) v = rng.uniform(0.01, 1.0);
      starts.push_back(s);
    }
    best_x = top.empty() ? starts.back() : top.front().x;
    for (auto& s : starts) {
      const double v = compass(t, f, s);
      if (v > best) {
        best = v;
        best_x = s;
      }
    }
    return best;
  }

  /// The reward of shares x.
  double value(const model::SlotConditions& t, const model::HorizonFairness* f,
               const std::vector<double>& x) {
    allocation_from_shares(p_, t, x, a_);
    ++evaluations;
    return eval_.reward(t, a_, f);
  }

  long evaluations = 0;
  std::vector<double> best_x;  ///< shares of the best point of the last best()

private:
  void compositions(int k, int left, std::vector<int>& c, std::vector<std::vector<double>>& out) {
    const int users = p_.users();
    if (k == users - 1) {
      c[k] = left;
      std::vector<double> v(static_cast<std::size_t>(users));
      for (int i = 0; i < users; ++i) v[i] = static_cast<double>(c[i]) / grid_;
      out.push_back(v);
      return;
    }
    for (int i = 0; i <= left; ++i) {
      c[k] = i;
      compositions(k + 1, left - i, c, out);
    }
  }

  /// Compass search: move one coordinate by ±step (kept ≥ 0) while it
  /// improves; halve the step when nothing does.
  double compass(const model::SlotConditions& t, const model::HorizonFairness* f,
                 std::vector<double>& x) {
    double fx = value(t, f, x);
    const int dim = static_cast<int>(x.size());
    for (double step = 0.25; step > 1e-7;) {
      bool improved = false;
      for (int i = 0; i < dim; ++i) {
        for (double sgn : {1.0, -1.0}) {
          const double old = x[i];
          x[i] = std::max(0.0, old + sgn * step * std::max(old, 0.05));
          const double fn = value(t, f, x);
          if (fn > fx + 1e-12) {
            fx = fn;
            improved = true;
          } else {
            x[i] = old;
          }
        }
      }
      if (!improved) step *= 0.5;
    }
    return fx;
  }

  const model::SystemParams& p_;
  oracle::SlotEvaluator eval_;
  model::Allocation a_;
  int random_starts_;
  int grid_;
};

}  // namespace dtec::test
