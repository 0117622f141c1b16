#include "dtec/twin/digital_twin.hpp"

#include <algorithm>
#include <stdexcept>

namespace dtec::twin {

DigitalTwin::DigitalTwin(const model::SystemParams& params, const TwinConfig& config)
    : params_(params), config_(config) {
  const auto k = static_cast<std::size_t>(params_.users());
  round_tiles_.assign(k * static_cast<std::size_t>(params_.config.slots_per_round), {0, 0, 0});
  rate_bias_.assign(k, 0.0);
  cpu_bias_.assign(k, 0.0);
  rate_sum_.assign(k, 0.0);
  cpu_sum_.assign(k, 0.0);
  conditions_.resize(params_.users());
  reset();
}

void DigitalTwin::reset() {
  std::fill(rate_bias_.begin(), rate_bias_.end(), 0.0);
  std::fill(cpu_bias_.begin(), cpu_bias_.end(), 0.0);
  std::fill(rate_sum_.begin(), rate_sum_.end(), 0.0);
  std::fill(cpu_sum_.begin(), cpu_sum_.end(), 0.0);
  feedback_count_ = 0;
  round_first_slot_ = 0;
}

void DigitalTwin::begin_round(int round, const world::PhysicalWorld& world) {
  const int users = params_.users();
  const int per_round = params_.config.slots_per_round;
  round_first_slot_ = round * per_round;
  // Users' DT update: the round's attention data.
  const int lag = config_.attention_prediction == AttentionPrediction::kLag ? config_.attention_lag_slots : 0;
  for (int i = 0; i < per_round; ++i) {
    const int slot = std::min(round_first_slot_ + i, world.slots_available() - 1);
    const int source = std::max(0, slot - lag);
    for (int k = 0; k < users; ++k) {
      round_tiles_[static_cast<std::size_t>(i) * users + k] = world.attention_data(source, k);
    }
  }
  // DTEC update: bias estimates are the previous round's mean feedback.
  if (config_.bias_estimator == BiasEstimator::kPreviousRound && feedback_count_ > 0) {
    for (int k = 0; k < users; ++k) {
      rate_bias_[k] = rate_sum_[k] / feedback_count_;
      cpu_bias_[k] = cpu_sum_[k] / feedback_count_;
    }
  }
  std::fill(rate_sum_.begin(), rate_sum_.end(), 0.0);
  std::fill(cpu_sum_.begin(), cpu_sum_.end(), 0.0);
  feedback_count_ = 0;
}

const gaze::TileCounts& DigitalTwin::tiles(int slot, int user) const {
  const int i = slot - round_first_slot_;
  if (i < 0 || i >= params_.config.slots_per_round) {
    throw std::out_of_range("DigitalTwin::tiles: slot outside the current round");
  }
  return round_tiles_[static_cast<std::size_t>(i) * params_.users() + user];
}

double DigitalTwin::expected_rate_bps(int user, double bandwidth_hz) const {
  return model::effective_amount(
      model::user_rate_bps(params_, user, bandwidth_hz, config_.channel_gain_estimate),
      rate_bias_estimate(user));
}

double DigitalTwin::expected_cpu_hz(int user, double cpu_hz) const {
  return model::effective_amount(cpu_hz, cpu_bias_estimate(user));
}

void DigitalTwin::conditions(int slot, model::SlotConditions& out) const {
  const int users = params_.users();
  if (out.users() != users) out.resize(users);
  out.bias_unit = model::BiasUnit::kFraction;
  for (int k = 0; k < users; ++k) {
    out.tiles[k] = tiles(slot, k);
    out.channel_gain[k] = config_.channel_gain_estimate;
    out.rate_bias[k] = rate_bias_[k];
    out.cpu_bias[k] = cpu_bias_[k];
  }
}

void DigitalTwin::predict(int slot, const model::Allocation& a, model::SlotOutcome& out) {
  conditions(slot, conditions_);
  model::evaluate_slot(params_, conditions_, a, out);
}

void DigitalTwin::record_feedback(const world::Feedback& f) {
  const int users = params_.users();
  for (int k = 0; k < users; ++k) {
    rate_sum_[k] += f.rate_bias_fraction[k];
    cpu_sum_[k] += f.cpu_bias_fraction[k];
  }
  if (config_.bias_estimator == BiasEstimator::kEwma) {
    // Every slot's feedback as soon as it arrives, from the reset's 0.
    const double w = config_.bias_ewma_weight;
    for (int k = 0; k < users; ++k) {
      rate_bias_[k] += w * (f.rate_bias_fraction[k] - rate_bias_[k]);
      cpu_bias_[k] += w * (f.cpu_bias_fraction[k] - cpu_bias_[k]);
    }
  }
  ++feedback_count_;
}

DigitalTwin::State DigitalTwin::state() const {
  return State{round_first_slot_, round_tiles_, rate_bias_, cpu_bias_,
               rate_sum_,         cpu_sum_,     feedback_count_};
}

void DigitalTwin::set_state(const State& s) {
  if (s.round_tiles.size() != round_tiles_.size() || s.rate_bias.size() != rate_bias_.size()) {
    throw std::invalid_argument("DigitalTwin::set_state: shape mismatch");
  }
  round_first_slot_ = s.round_first_slot;
  round_tiles_ = s.round_tiles;
  rate_bias_ = s.rate_bias;
  cpu_bias_ = s.cpu_bias;
  rate_sum_ = s.rate_sum;
  cpu_sum_ = s.cpu_sum;
  feedback_count_ = s.feedback_count;
}

}  // namespace dtec::twin
