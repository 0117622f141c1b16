#include "dtec/model/fairness.hpp"

#include <algorithm>
#include <stdexcept>

#include "dtec/model/equations.hpp"

namespace dtec::model {

HorizonFairness::HorizonFairness(int users, FairnessHorizon horizon, int window_slots)
    : users_(users), horizon_(horizon), window_(window_slots) {
  sum_per_user_.assign(static_cast<std::size_t>(users), 0.0);
  mean_scratch_.assign(static_cast<std::size_t>(users), 0.0);
  if (horizon_ == FairnessHorizon::kWindow) {
    window_qoe_.assign(static_cast<std::size_t>(users) * window_slots, 0.0);
    window_max_.assign(static_cast<std::size_t>(window_slots), 0.0);
    window_min_.assign(static_cast<std::size_t>(window_slots), 0.0);
  }
  reset();
}

void HorizonFairness::reset() {
  std::fill(sum_per_user_.begin(), sum_per_user_.end(), 0.0);
  count_ = 0;
  head_ = 0;
  highest_ = lowest_ = 0;
  value_ = 1.0;
}

void HorizonFairness::begin_round() {
  if (horizon_ == FairnessHorizon::kRound) reset();
}

double HorizonFairness::update(std::span<const double> qoe) {
  if (static_cast<int>(qoe.size()) != users_) {
    throw std::invalid_argument("HorizonFairness::update: wrong number of users");
  }
  const auto [mn, mx] = std::minmax_element(qoe.begin(), qoe.end());
  if (horizon_ == FairnessHorizon::kWindow) {
    const std::size_t slot = static_cast<std::size_t>(head_);
    double* row = &window_qoe_[slot * users_];
    if (count_ == window_) {  // the oldest slot leaves the window
      for (int k = 0; k < users_; ++k) sum_per_user_[k] -= row[k];
    } else {
      ++count_;
    }
    for (int k = 0; k < users_; ++k) {
      row[k] = qoe[k];
      sum_per_user_[k] += qoe[k];
    }
    window_max_[slot] = *mx;
    window_min_[slot] = *mn;
    head_ = (head_ + 1) % window_;
    highest_ = *std::max_element(window_max_.begin(), window_max_.begin() + count_);
    lowest_ = *std::min_element(window_min_.begin(), window_min_.begin() + count_);
  } else {
    if (count_ == 0) {
      highest_ = *mx;
      lowest_ = *mn;
    } else {
      highest_ = std::max(highest_, *mx);
      lowest_ = std::min(lowest_, *mn);
    }
    ++count_;
    for (int k = 0; k < users_; ++k) sum_per_user_[k] += qoe[k];
  }
  // Eq. (11): avgQoE_k over the horizon; eq. (10): σ over users; eq. (9).
  for (int k = 0; k < users_; ++k) mean_scratch_[k] = sum_per_user_[k] / static_cast<double>(count_);
  value_ = hf_qoe(qoe_spread(mean_scratch_), highest_, lowest_);
  return value_;
}

HorizonFairness::State HorizonFairness::state() const {
  return State{sum_per_user_, window_qoe_, window_max_, window_min_, count_, head_,
               highest_,      lowest_,     value_};
}

void HorizonFairness::set_state(const State& s) {
  if (s.sum_per_user.size() != sum_per_user_.size() || s.window_qoe.size() != window_qoe_.size() ||
      s.window_max.size() != window_max_.size() || s.window_min.size() != window_min_.size()) {
    throw std::invalid_argument("HorizonFairness::set_state: shape mismatch");
  }
  sum_per_user_ = s.sum_per_user;
  window_qoe_ = s.window_qoe;
  window_max_ = s.window_max;
  window_min_ = s.window_min;
  count_ = s.count;
  head_ = s.head;
  highest_ = s.highest;
  lowest_ = s.lowest;
  value_ = s.value;
}

}  // namespace dtec::model
