#include "dtec/oracle/expected_reward.hpp"

#include <algorithm>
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
      qoe_(p_.size(), 0.0),
      mean_if_delivered_(p_.size(), 0.0),
      mean_if_missed_(p_.size(), 0.0),
      mean_(p_.size(), 0.0) {}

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
    // The run and round horizons add a slot as sums over the horizon: each
    // user's avgQoE_k after this slot takes one of two values, computed once
    // here with update()'s operations instead of at each of the leaves
    // (their number grows like K^m, m the misses a leaf has; at K = 64 the
    // copy and update per leaf were most of dt-opt's decision). The window
    // horizon's ring is copied and updated per leaf as before.
    incremental_ = fairness->horizon() != FairnessHorizon::kWindow;
    if (incremental_) {
      const std::span<const double> sums = fairness->sum_per_user();
      const double slots = static_cast<double>(fairness->count() + 1);
      for (int k = 0; k < users; ++k) {
        mean_if_delivered_[k] = (sums[k] + delivered_qoe_[k]) / slots;
        mean_if_missed_[k] = (sums[k] + 0.0) / slots;
      }
    }
    enumerate(0, 1.0, 0.0, 0.0);
  }
  return qoe - s.penalty_qoe * penalties - s.penalty_hfqoe * hfqoe_penalty_probability_;
}

double ExpectedReward::hfqoe_at_leaf(double qoe_max, double qoe_min) const {
  // HorizonFairness::update's result for this leaf, the same operations on
  // the same values: H and L, then eq. 10 over the avgQoE_k, then eq. 9.
  const bool first = fairness_->count() == 0;
  const double highest = first ? qoe_max : std::max(fairness_->highest(), qoe_max);
  const double lowest = first ? qoe_min : std::min(fairness_->lowest(), qoe_min);
  return model::hf_qoe(model::qoe_spread(mean_), highest, lowest);
}

void ExpectedReward::enumerate(int k, double probability, double qoe_max, double qoe_min) {
  if (k == params_.users()) {
    const double hf = incremental_ ? hfqoe_at_leaf(qoe_max, qoe_min)
                                   : evaluator_.hfqoe_after(*fairness_, qoe_);
    if (model::hfqoe_penalty(hf, params_.config.hfqoe_th) != 0) {
      hfqoe_penalty_probability_ += probability;
    }
    return;
  }
  const double p = p_[k];
  const auto branch = [&](double q, double value, double mean) {
    if (q <= 0) return;
    if (probability * q < prune_) {  // too unlikely to walk: counted as paying
      pruned_ += probability * q;
      hfqoe_penalty_probability_ += probability * q;
      return;
    }
    qoe_[k] = value;
    mean_[k] = mean;
    enumerate(k + 1, probability * q, k == 0 ? value : std::max(qoe_max, value),
              k == 0 ? value : std::min(qoe_min, value));
  };
  branch(p, delivered_qoe_[k], mean_if_delivered_[k]);
  branch(1.0 - p, 0.0, mean_if_missed_[k]);
}

}  // namespace dtec::oracle
