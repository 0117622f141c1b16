#include <stdexcept>

#include "dtec/model/equations.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/oracle.hpp"

namespace dtec::oracle {

SlotEvaluator::SlotEvaluator(const model::SystemParams& params)
    : params_(params),
      outcome_(params.users()),
      scratch_(params.users(), params.config.hfqoe_horizon, params.config.hfqoe_window_slots),
      qoe_(static_cast<std::size_t>(params.users()), 0.0) {}

double SlotEvaluator::reward(const model::SlotConditions& truth, const model::Allocation& a,
                             const model::HorizonFairness* fairness) {
  const int users = params_.users();
  if (truth.users() != users || a.users() != users) {
    throw std::invalid_argument("SlotEvaluator::reward: wrong number of users");
  }
  model::evaluate_slot(params_, truth, a, outcome_);
  for (int k = 0; k < users; ++k) qoe_[k] = outcome_.users[k].qoe;
  hfqoe_ = 1.0;
  hfqoe_penalty_ = 0;
  if (fairness) {
    hfqoe_ = hfqoe_after(*fairness, qoe_);
    hfqoe_penalty_ = model::hfqoe_penalty(hfqoe_, params_.config.hfqoe_th);
  }
  return model::reward(outcome_.qoe_sum, outcome_.qoe_penalties, hfqoe_penalty_,
                       params_.config.penalty_qoe, params_.config.penalty_hfqoe);
}

double SlotEvaluator::hfqoe_after(const model::HorizonFairness& fairness,
                                  const std::vector<double>& qoe) {
  // Copy-assignment into a tracker of the same shape reuses its storage.
  scratch_ = fairness;
  return scratch_.update(qoe);
}

double SlotEvaluator::reward_without_hfqoe() const {
  return outcome_.qoe_sum - params_.config.penalty_qoe * outcome_.qoe_penalties;
}

}  // namespace dtec::oracle
