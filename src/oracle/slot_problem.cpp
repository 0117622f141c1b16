// One slot's per-user problems for the oracle (docs/oracle.md, "The problem").
#include "slot_problem.hpp"

#include <cmath>

#include "dtec/model/equations.hpp"
#include "dtec/model/latency_coefficients.hpp"

namespace dtec::oracle::detail {
namespace {

/// x + a·b rounded as the compiled single-file solver did (fused where the
/// target has FMA): GCC contracts such sums depending on the code around
/// them, and the split must change no bit of the oracle's decisions.
double fused_add(double x, double a, double b) {
#ifdef __FMA__
  return std::fma(a, b, x);
#else
  return x + a * b;
#endif
}

/// Latency at the bottom of the box with all of B_max and f_max.
double bottom_latency(const UserProblem& u) {
  double a = u.a_fixed, c = u.c_fixed;
  for (int i = 0; i < u.nfree; ++i) {
    const double r = std::exp(u.ulo[u.level[i]]);
    a += u.alpha[u.level[i]] * r;
    c += u.beta[u.level[i]] * r;
  }
  return a + c;  // with all of B_max and f_max the latency is A/1 + C/1
}

}  // namespace

SlotProblem::SlotProblem(int users) {
  const auto k = static_cast<std::size_t>(users);
  up.resize(k);
  up2k.resize(k);
  link_bits.resize(k);
  efficiency.assign(k, 0.0);
  servable.assign(k, 0);
  liftable.assign(k, 0);
  servable2k.assign(k, 0);
  required.assign(k, 0);
  deferred.assign(k, 0);
}

void set_alpha(const OracleSetup& setup, SlotProblem& s, int k) {
  const double eff = s.efficiency[k];
  for (UserProblem* u : {&s.up[k], &s.up2k[k]}) {
    for (int a = 0; a < 3; ++a) {
      const double bits = s.link_bits[k][a];
      u->alpha[a] = bits == 0 ? 0.0 : (eff > 0 ? bits / (eff * setup.bmax) : kInf);
    }
  }
  UserProblem& u = s.up[k];
  u.a_fixed = u.c_fixed = 0;
  for (int a = 0; a < 3; ++a) {
    const bool is_free = (u.nfree > 0 && u.level[0] == a) || (u.nfree > 1 && u.level[1] == a);
    if (is_free || s.truth->tiles[k][a] == 0) continue;
    const double r = std::exp(u.uhi[a]);
    u.a_fixed += u.alpha[a] * r;
    u.c_fixed += u.beta[a] * r;
  }
  UserProblem& v = s.up2k[k];
  v.a_fixed = v.c_fixed = 0;
  for (int a = 0; a < 3; ++a) {
    v.a_fixed = fused_add(v.a_fixed, v.alpha[a], setup.opt.twok_resolution);
    v.c_fixed = fused_add(v.c_fixed, v.beta[a], setup.opt.twok_resolution);
  }
}

void prepare_slot(const OracleSetup& setup, const model::SlotConditions& truth,
                  const model::HorizonFairness* fairness, SlotProblem& s) {
  s.truth = &truth;
  s.fairness = fairness;
  const model::SystemParams& p = setup.p;
  const SystemConfig& c = p.config;
  const int users = setup.users;
  const double deadline = setup.deadline;
  const double psnr = model::psnr_db(true, c.psnr_epsilon);
  const double log_bits = std::log(c.tile_bits_max / c.tile_bits_th);
  for (int k = 0; k < users; ++k) {
    const gaze::TileCounts& tiles = truth.tiles[k];
    UserProblem& u = s.up[k];
    UserProblem& v = s.up2k[k];
    const double n = static_cast<double>(tiles[0] + tiles[1] + tiles[2]);
    const double cpu_unit = model::effective_amount(setup.fmax, truth.cpu_bias[k]);
    const model::LatencyCoefficients lc = model::latency_coefficients(p, tiles);
    u.nfree = 0;
    u.q_fixed = 0;
    v.nfree = 0;
    v.q_fixed = 0;
    for (int a = 0; a < 3; ++a) {
      s.link_bits[k][a] = lc.bits_per_r[a] / c.compression_ratio;
      const double cycles = lc.cycles_per_r[a];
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
      v.ulo[a] = v.uhi[a] = std::log(setup.opt.twok_resolution);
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
    const double b0 = setup.psd ? setup.bmax / users : 1.0;
    s.efficiency[k] =
        model::effective_amount(model::user_rate_bps(p, k, b0, truth.channel_gain[k]),
                                truth.rate_bias[k]) /
        b0;
    set_alpha(setup, s, k);
    const double t_lo = bottom_latency(u);
    s.servable[k] = std::isfinite(t_lo) && t_lo <= deadline * (1.0 - kFeasibleGuard);
    s.liftable[k] = s.servable[k] && u.qoe_hi >= setup.floor_qoe;
    const double t_2k = bottom_latency(v);
    s.servable2k[k] = setup.opt.twok_stream && std::isfinite(t_2k) &&
                      t_2k <= deadline * (1.0 - kFeasibleGuard);
  }
}

}  // namespace dtec::oracle::detail
