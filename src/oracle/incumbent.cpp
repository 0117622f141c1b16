// The oracle's candidates and the best one so far (incumbent.hpp).
#include "incumbent.hpp"

#include <algorithm>
#include <utility>

#include "dtec/model/equations.hpp"

namespace dtec::oracle::detail {

Incumbent::Incumbent(const model::SystemParams& params)
    : evaluator(params),
      cand(params.users()),
      best(params.users()),
      best_mode(static_cast<std::size_t>(params.users()), kOut),
      best_qoe(static_cast<std::size_t>(params.users()), 0.0) {}

void Incumbent::reset() {
  have_best = false;
  best_free = -kInf;
  best_hfqoe = 1;
  candidates = 0;
}

void make_candidate(const OracleSetup& setup, const SlotProblem& s, const Combination& c,
                    model::Allocation& a) {
  const model::SystemParams& p = setup.p;
  const model::SlotConditions& truth = *s.truth;
  for (int k = 0; k < setup.users; ++k) {
    if (!c.served(k)) {
      a.bandwidth_hz[k] = 0;
      a.cpu_hz[k] = 0;
      for (int l = 0; l < 3; ++l) a.resolution[k][l] = p.resolution_lo(l);
      continue;
    }
    const double bw = c.share_b[k] * setup.bmax, cpu = c.share_f[k] * setup.fmax;
    a.bandwidth_hz[k] = bw;
    a.cpu_hz[k] = cpu;
    if (c.mode[k] == kTwoK) {
      const double r = setup.opt.twok_resolution;
      a.resolution[k] = {r, r, r};
      continue;
    }
    const double rate = model::effective_amount(
        model::user_rate_bps(p, k, bw, truth.channel_gain[k]), truth.rate_bias[k]);
    a.resolution[k] = model::max_qoe_resolutions(
        p, truth.tiles[k], rate, model::effective_amount(cpu, truth.cpu_bias[k]), setup.deadline);
  }
}

double judge(const OracleSetup& setup, const SlotProblem& s, const Combination& c,
             Incumbent& inc) {
  ++inc.candidates;
  const double r = inc.evaluator.reward(*s.truth, inc.cand, s.fairness);
  inc.best_free = std::max(inc.best_free, inc.evaluator.reward_without_hfqoe());
  const double surrogate = hfqoe_surrogate(setup, r, inc.evaluator.hfqoe());
  if (!inc.have_best || r > inc.best_reward) {
    std::swap(inc.cand, inc.best);
    inc.have_best = true;
    inc.best_reward = r;
    inc.best_saturated = c.saturated;
    inc.best_lambda = c.lambda;
    inc.best_theta = c.theta;
    inc.best_hf_penalty = inc.evaluator.hfqoe_penalty();
    inc.best_mode = c.mode;
    for (int k = 0; k < setup.users; ++k) inc.best_qoe[k] = inc.evaluator.outcome().users[k].qoe;
    inc.best_hfqoe = inc.evaluator.hfqoe();
  }
  return surrogate;
}

double consider(const OracleSetup& setup, const SlotProblem& s, const Combination& c,
                Incumbent& inc) {
  make_candidate(setup, s, c, inc.cand);
  return judge(setup, s, c, inc);
}

}  // namespace dtec::oracle::detail
