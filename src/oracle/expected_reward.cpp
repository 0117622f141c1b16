#include "dtec/oracle/expected_reward.hpp"

#include <stdexcept>

#include "dtec/model/equations.hpp"
#include "dtec/model/fading.hpp"

namespace dtec::oracle {

ExpectedReward::ExpectedReward(const model::SystemParams& params, double prune_probability)
    : params_(params),
      prune_(prune_probability),
      evaluator_(params_),
      p_(static_cast<std::size_t>(params.users()), 0.0),
      delivered_qoe_(p_.size(), 0.0),
      qoe_(p_.size(), 0.0) {}

double ExpectedReward::evaluate(const model::SlotConditions& known, const model::Allocation& a,
                                const model::HorizonFairness* fairness) {
  const int users = params_.users();
  if (known.users() != users || a.users() != users) {
    throw std::invalid_argument("ExpectedReward::evaluate: wrong number of users");
  }
  const SystemConfig& s = params_.config;
  double qoe = 0, penalties = 0;
  const double missed_penalty = model::qoe_penalty(0.0, s.qoe_th);  // a missed user's QoE is 0
  for (int k = 0; k < users; ++k) {
    p_[k] = model::delivery_probability(params_, known, k, a);
    delivered_qoe_[k] = model::delivered_qoe(params_, known.tiles[k], a.resolution[k]);
    qoe += p_[k] * delivered_qoe_[k];
    penalties += p_[k] * model::qoe_penalty(delivered_qoe_[k], s.qoe_th) +
                 (1.0 - p_[k]) * missed_penalty;
  }
  hfqoe_penalty_probability_ = 0;
  pruned_ = 0;
  if (fairness) {
    fairness_ = fairness;
    enumerate(0, 1.0);
  }
  return qoe - s.penalty_qoe * penalties - s.penalty_hfqoe * hfqoe_penalty_probability_;
}

void ExpectedReward::enumerate(int k, double probability) {
  if (k == params_.users()) {
    const double hf = evaluator_.hfqoe_after(*fairness_, qoe_);
    if (model::hfqoe_penalty(hf, params_.config.hfqoe_th) != 0) {
      hfqoe_penalty_probability_ += probability;
    }
    return;
  }
  const double p = p_[k];
  const auto branch = [&](double q, double value) {
    if (q <= 0) return;
    if (probability * q < prune_) {  // too unlikely to walk: counted as paying
      pruned_ += probability * q;
      hfqoe_penalty_probability_ += probability * q;
      return;
    }
    qoe_[k] = value;
    enumerate(k + 1, probability * q);
  };
  branch(p, delivered_qoe_[k]);
  branch(1.0 - p, 0.0);
}

}  // namespace dtec::oracle
