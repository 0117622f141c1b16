#include <stdexcept>

#include "dtec/model/equations.hpp"
#include "dtec/oracle/oracle.hpp"

namespace dtec::oracle {

void SlotTruth::resize(int users) {
  const auto k = static_cast<std::size_t>(users);
  tiles.assign(k, {0, 0, 0});
  channel_gain.assign(k, 1.0);
  rate_bias_fraction.assign(k, 0.0);
  cpu_bias_fraction.assign(k, 0.0);
}

void SlotTruth::read(const env::DtecEnv& env) {
  const world::PhysicalWorld& w = env.world();
  const int users = env.params().users();
  if (this->users() != users) resize(users);
  for (int k = 0; k < users; ++k) {
    tiles[k] = w.tiles(k);
    channel_gain[k] = w.channel_gain(k);
    rate_bias_fraction[k] = w.rate_bias_fraction(k);
    cpu_bias_fraction[k] = w.cpu_bias_fraction(k);
  }
}

SlotEvaluator::SlotEvaluator(const model::SystemParams& params)
    : params_(params),
      outcome_(params.users()),
      scratch_(params.users(), params.config.hfqoe_horizon, params.config.hfqoe_window_slots),
      qoe_(static_cast<std::size_t>(params.users()), 0.0) {}

double SlotEvaluator::reward(const SlotTruth& truth, const model::Allocation& a,
                             const model::HorizonFairness* fairness) {
  const int users = params_.users();
  if (truth.users() != users || a.users() != users) {
    throw std::invalid_argument("SlotEvaluator::reward: wrong number of users");
  }
  // Exactly world::PhysicalWorld::execute: the biases are fractions of the
  // allocated rate and CPU.
  for (int k = 0; k < users; ++k) {
    const double h = truth.channel_gain[k];
    const double rate = model::user_rate_bps(params_, k, a.bandwidth_hz[k], h);
    outcome_.users[k] = model::evaluate_user(
        params_, k, truth.tiles[k], a.resolution[k], a.bandwidth_hz[k], a.cpu_hz[k], h,
        truth.rate_bias_fraction[k] * rate, truth.cpu_bias_fraction[k] * a.cpu_hz[k]);
    qoe_[k] = outcome_.users[k].qoe;
  }
  model::summarise(params_, outcome_);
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
