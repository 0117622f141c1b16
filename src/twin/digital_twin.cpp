#include "dtec/twin/digital_twin.hpp"

#include "dtec/twin/attention_reports.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dtec::twin {

int attention_report_slot(const TwinConfig& config, int slots_per_round, int round, int i,
                          int slots) {
  const int lag =
      config.attention_prediction == AttentionPrediction::kLag ? config.attention_lag_slots : 0;
  const int slot = std::min(round * slots_per_round + i, slots - 1);
  return std::max(0, slot - lag);
}

DigitalTwin::DigitalTwin(const model::SystemParams& params, const TwinConfig& config)
    : params_(params), config_(config) {
  const auto k = static_cast<std::size_t>(params_.users());
  round_tiles_.assign(k * static_cast<std::size_t>(params_.config.slots_per_round), {0, 0, 0});
  rate_bias_.assign(k, 0.0);
  cpu_bias_.assign(k, 0.0);
  rate_sum_.assign(k, 0.0);
  cpu_sum_.assign(k, 0.0);
  conditions_.resize(params_.users());
  if (config_.channel_estimator != ChannelEstimator::kMean) {
    estimate_ = std::make_unique<ChannelEstimate>(params_.users(), config_);
  }
  reset();
}

void DigitalTwin::reset() {
  std::fill(rate_bias_.begin(), rate_bias_.end(), 0.0);
  std::fill(cpu_bias_.begin(), cpu_bias_.end(), 0.0);
  std::fill(rate_sum_.begin(), rate_sum_.end(), 0.0);
  std::fill(cpu_sum_.begin(), cpu_sum_.end(), 0.0);
  feedback_count_ = 0;
  round_first_slot_ = 0;
  if (estimate_) estimate_->reset();
}

void DigitalTwin::round_reports(int round, const gaze::AttentionTrace& attention,
                                std::span<gaze::TileCounts> out) const {
  const int users = params_.users();
  const int per_round = params_.config.slots_per_round;
  if (static_cast<int>(out.size()) != per_round * users) {
    throw std::invalid_argument("DigitalTwin::round_reports: room for " +
                                std::to_string(out.size()) + " counts, a round has " +
                                std::to_string(per_round * users));
  }
  for (int i = 0; i < per_round; ++i) {
    const int source =
        attention_report_slot(config_, per_round, round, i, attention.slots);
    for (int k = 0; k < users; ++k) {
      out[static_cast<std::size_t>(i) * users + k] = attention.at(source, k);
    }
  }
}

void DigitalTwin::begin_round(int round, const gaze::AttentionTrace& attention) {
  round_reports(round, attention, round_tiles_);
  begin_round_reported(round);
}

void DigitalTwin::begin_round(int round, std::span<const gaze::TileCounts> reports) {
  if (reports.size() != round_tiles_.size()) {
    throw std::invalid_argument("DigitalTwin::begin_round: " + std::to_string(reports.size()) +
                                " attention reports, a round has " +
                                std::to_string(round_tiles_.size()));
  }
  std::copy(reports.begin(), reports.end(), round_tiles_.begin());
  begin_round_reported(round);
}

void DigitalTwin::begin_round_reported(int round) {
  const int users = params_.users();
  round_first_slot_ = round * params_.config.slots_per_round;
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
      model::user_rate_bps(params_, user, bandwidth_hz, channel_gain_estimate(user)),
      rate_bias_estimate(user));
}

double DigitalTwin::expected_cpu_hz(int user, double cpu_hz) const {
  return model::effective_amount(cpu_hz, cpu_bias_estimate(user));
}

void DigitalTwin::conditions(int slot, model::SlotConditions& out) const {
  const int users = params_.users();
  if (out.users() != users) out.resize(users);
  out.bias_unit = model::BiasUnit::kFraction;
  out.fading = &fading();
  for (int k = 0; k < users; ++k) {
    out.tiles[k] = tiles(slot, k);
    out.channel_gain[k] = channel_gain_estimate(k);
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
  // The CSI measured after the slot (a real DTEC receives it every slot).
  if (estimate_) estimate_->record(f.channel_gain);
}

template <class A, class Self>
void DigitalTwin::visit_state(A& a, Self& self) {
  const long long k = self.params_.users();
  const int per_round = self.params_.config.slots_per_round;
  std::int32_t first = self.round_first_slot_, count = self.feedback_count_;
  std::vector<gaze::TileCounts> tiles = self.round_tiles_;
  std::vector<double> rate = self.rate_bias_, cpu = self.cpu_bias_;
  std::vector<double> rate_sum = self.rate_sum_, cpu_sum = self.cpu_sum_;
  a.field("twin", first);
  a.field("twin tiles", tiles, bin::exactly(k * per_round));
  a.field("twin biases", rate, bin::exactly(k));
  a.field("twin biases", cpu, bin::exactly(k));
  a.field("twin feedback", rate_sum, bin::exactly(k));
  a.field("twin feedback", cpu_sum, bin::exactly(k));
  a.field("twin", count);
  if (self.estimate_) bin::component(a, *self.estimate_);
  if constexpr (A::kReading) {
    if (first < 0 || first % per_round != 0) a.fail("the twin's round does not start a round");
    if (count < 0 || count > per_round) a.fail("the twin's feedback count is out of range");
    for (const auto* v : {&rate, &cpu, &rate_sum, &cpu_sum}) {
      if (!bin::all_finite(*v)) a.fail("the twin holds a non-finite value");
    }
    const int n = self.params_.config.tiles();
    for (const gaze::TileCounts& c : tiles) {
      if (c[0] + c[1] + c[2] != n) a.fail("twin tiles: N_1 + N_2 + N_3 != N");
    }
    self.round_first_slot_ = first;
    self.feedback_count_ = count;
    self.round_tiles_ = tiles;  // same sizes: copies into the existing storage
    self.rate_bias_ = rate;
    self.cpu_bias_ = cpu;
    self.rate_sum_ = rate_sum;
    self.cpu_sum_ = cpu_sum;
  }
}

void DigitalTwin::save_state(bin::ArchiveWriter& archive) const { visit_state(archive, *this); }
void DigitalTwin::load_state(bin::ArchiveReader& archive) { visit_state(archive, *this); }

}  // namespace dtec::twin
