#include "dtec/learner/feedback_features.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "dtec/util/binary_io.hpp"

namespace dtec::learner {
namespace {

constexpr double kFastWeight = 0.3;   ///< a few slots of memory
constexpr double kSlowWeight = 0.05;  ///< about 20 slots of memory
constexpr double kAgeScale = 20.0;    ///< slots without a delivery, as a fraction of this

/// log10 of a measured gain, clipped and halved: O(1) for gains of 10^-4 to 10^2.
double log_gain(double h) {
  return std::clamp(std::log10(std::max(h, 1e-300)), -4.0, 2.0) / 2.0;
}

}  // namespace

FeedbackFeatures::FeedbackFeatures(StateFeatures kind, int users)
    : users_(users), dim_(dim_for(kind, users)) {
  const auto k = static_cast<std::size_t>(dim_ > 0 ? users : 0);
  last_.assign(k, 0.0);
  fast_.assign(k, 0.0);
  slow_.assign(k, 0.0);
  rate_bias_.assign(k, 0.0);
}

int FeedbackFeatures::dim_for(StateFeatures kind, int users) {
  return kind == StateFeatures::kFeedback ? kPerUser * users : 0;
}

void FeedbackFeatures::absorb(const policy::DecisionContext& context) {
  const world::Feedback& f = context.last_feedback();
  for (int k = 0; k < users_; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double g = log_gain(f.channel_gain[i]);
    last_[i] = g;
    fast_[i] = seen() ? fast_[i] + kFastWeight * (g - fast_[i]) : g;
    slow_[i] = seen() ? slow_[i] + kSlowWeight * (g - slow_[i]) : g;
    rate_bias_[i] = f.rate_bias_fraction[i];
  }
}

void FeedbackFeatures::write(const policy::DecisionContext& context, std::span<float> out) {
  if (dim_ == 0) return;
  if (static_cast<int>(out.size()) != dim_ || context.params().users() != users_) {
    throw std::logic_error("FeedbackFeatures::write: sizes do not fit");
  }
  const int slot = context.slot();
  if (slot == 0 || slot < next_slot_) {
    // A new run (or an environment of its own, as offline training's):
    // nothing measured before it, as for a learner built at this slot.
    std::fill(last_.begin(), last_.end(), 0.0);
    std::fill(fast_.begin(), fast_.end(), 0.0);
    std::fill(slow_.begin(), slow_.end(), 0.0);
    std::fill(rate_bias_.begin(), rate_bias_.end(), 0.0);
    next_slot_ = 0;
  }
  if (slot > next_slot_) absorb(context);
  next_slot_ = slot;
  float* x = out.data();
  for (int k = 0; k < users_; ++k) {
    const auto i = static_cast<std::size_t>(k);
    *x++ = static_cast<float>(last_[i]);
    *x++ = static_cast<float>(fast_[i]);
    *x++ = static_cast<float>(slow_[i]);
    *x++ = static_cast<float>(seen() ? rate_bias_[i] - context.twin().rate_bias_estimate(k) : 0.0);
    *x++ = static_cast<float>(
        std::min(static_cast<double>(context.deliveries().age_slots(k)) / kAgeScale, 1.0));
  }
}

void FeedbackFeatures::save(std::ostream& out) const {
  if (dim_ == 0) return;
  bin::write<std::int32_t>(out, next_slot_);
  for (const auto* v : {&last_, &fast_, &slow_, &rate_bias_}) bin::write_vector(out, *v);
}

void FeedbackFeatures::load(std::istream& in) {
  if (dim_ == 0) return;
  const auto slot = bin::read<std::int32_t>(in, "feedback features");
  if (slot < 0) throw std::runtime_error("feedback features: a negative slot");
  std::vector<double>* vs[] = {&last_, &fast_, &slow_, &rate_bias_};
  for (auto* v : vs) {
    std::vector<double> r = bin::read_vector<double>(in, "feedback features", users_);
    for (const double x : r) {
      if (!std::isfinite(x)) throw std::runtime_error("feedback features: a non-finite value");
    }
    *v = std::move(r);
  }
  next_slot_ = slot;
}

}  // namespace dtec::learner
