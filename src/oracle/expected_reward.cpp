#include "dtec/oracle/expected_reward.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dtec/model/equations.hpp"
#include "dtec/model/fading.hpp"

namespace dtec::oracle {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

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

bool ExpectedReward::subtree_decided(int k, double probability, double qoe_max,
                                     double qoe_min) {
  const int users = params_.users();
  // σ² = S2/K − (M/K)² about a centre c, with S2 = Σ (avgQoE_j − c)² and
  // M = Σ (avgQoE_j − c): users before k are fixed on this branch, each
  // later one takes its delivered or missed value. A centre near the means
  // keeps the bounds tight (the two values differ by QoE / slots).
  double centre = 0;
  for (int j = 0; j < users; ++j) centre += j < k ? mean_[j] : mean_if_delivered_[j];
  centre /= users;
  double s2_lo = 0, s2_hi = 0, m_lo = 0, m_hi = 0;
  double slot_max_lo = -kInfinity, slot_max_hi = -kInfinity;
  double slot_min_lo = kInfinity, slot_min_hi = kInfinity;
  if (k > 0) {
    slot_max_lo = slot_max_hi = qoe_max;
    slot_min_lo = slot_min_hi = qoe_min;
  }
  for (int j = 0; j < users; ++j) {
    const double d = (j < k ? mean_[j] : mean_if_delivered_[j]) - centre;
    if (j < k) {
      s2_lo += d * d;
      s2_hi += d * d;
      m_lo += d;
      m_hi += d;
      continue;
    }
    // The outcomes the walk would take: delivered if p > 0, missed if p < 1.
    const bool can_deliver = p_[j] > 0, can_miss = 1.0 - p_[j] > 0;
    const double d0 = mean_if_missed_[j] - centre;
    const double a = can_deliver ? d : d0, b = can_miss ? d0 : d;
    s2_lo += std::min(a * a, b * b);
    s2_hi += std::max(a * a, b * b);
    m_lo += std::min(a, b);
    m_hi += std::max(a, b);
    const double qa = can_deliver ? delivered_qoe_[j] : 0.0, qb = can_miss ? 0.0 : qa;
    slot_max_lo = std::max(slot_max_lo, std::min(qa, qb));
    slot_max_hi = std::max(slot_max_hi, std::max(qa, qb));
    slot_min_lo = std::min(slot_min_lo, std::min(qa, qb));
    slot_min_hi = std::min(slot_min_hi, std::max(qa, qb));
  }
  const double n = users;
  const double mean_lo = m_lo / n, mean_hi = m_hi / n;
  const double sq_lo = mean_lo <= 0 && mean_hi >= 0 ? 0.0
                                                     : std::min(mean_lo * mean_lo, mean_hi * mean_hi);
  const double sq_hi = std::max(mean_lo * mean_lo, mean_hi * mean_hi);
  const double sigma_hi = std::sqrt(std::max(0.0, s2_hi / n - sq_lo));
  const double sigma_lo = std::sqrt(std::max(0.0, s2_lo / n - sq_hi));
  const bool first = fairness_->count() == 0;
  const double h_lo = first ? slot_max_lo : std::max(fairness_->highest(), slot_max_lo);
  const double h_hi = first ? slot_max_hi : std::max(fairness_->highest(), slot_max_hi);
  const double l_lo = first ? slot_min_lo : std::min(fairness_->lowest(), slot_min_lo);
  const double l_hi = first ? slot_min_hi : std::min(fairness_->lowest(), slot_min_hi);
  const double range_lo = h_lo - l_hi, range_hi = h_hi - l_lo;
  // hfQoE = 1 − 2σ/(H − L) (1 without a range); the penalty is hfQoE < th.
  // A relative margin keeps rounding in the leaves' own arithmetic from
  // disagreeing with a bound that sits on the threshold.
  constexpr double kMargin = 1e-9;
  const double slack = 1.0 - params_.config.hfqoe_th;
  const bool never = range_lo > 0 && 2.0 * sigma_hi <= slack * range_lo * (1.0 - kMargin);
  const bool always = range_lo > 0 && 2.0 * sigma_lo > slack * range_hi * (1.0 + kMargin);
  if (never) return true;
  if (always) {
    hfqoe_penalty_probability_ += probability;
    return true;
  }
  return false;
}

void ExpectedReward::enumerate(int k, double probability, double qoe_max, double qoe_min) {
  if (incremental_ && params_.users() - k > kBoundedSubtreeUsers &&
      subtree_decided(k, probability, qoe_max, qoe_min)) {
    return;
  }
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
