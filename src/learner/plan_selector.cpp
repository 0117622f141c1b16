#include "dtec/learner/plan_selector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dtec/util/binary_io.hpp"
#include "dtec/util/student_t.hpp"

namespace dtec::learner {

PlanSelector::PlanSelector(const Config& config, const LearnerConfig& learner)
    : twin_(config),
      own_(config),
      view_(config.system.users),
      evaluator_(model::SystemParams(config.system)),
      scratch_(config.system.users),
      window_(static_cast<std::size_t>(learner.gate_window_rounds)),
      window_d_(window_, 0.0) {
  if (window_ < 2) throw std::logic_error("PlanSelector: a window under 2 rounds");
}

void PlanSelector::reset() {
  trusted_ = false;
  sum_ = 0;
  count_ = 0;
  std::fill(window_d_.begin(), window_d_.end(), 0.0);
  next_ = filled_ = 0;
  mean_ = ci95_ = 0;
}

void PlanSelector::plan(const policy::DecisionContext& context, const BeliefView& belief,
                        const oracle::Admission* admission, DecidedSlot& slot) {
  context.twin().conditions(context.slot(), view_);
  twin_.new_slot(admission);
  slot.twin_plan = twin_.at(view_);  // same sizes: copies, allocates nothing
  belief.own_conditions(context, view_);
  own_.new_slot(admission);
  slot.own_plan = own_.at(view_);
  slot.own_belief = true;
  slot.own_trusted = trusted_;
}

void PlanSelector::record(const DecidedSlot& slot) {
  sum_ += measured_reward(evaluator_, scratch_, slot, slot.own_plan) -
          measured_reward(evaluator_, scratch_, slot, slot.twin_plan);
  ++count_;
}

void PlanSelector::end_round() {
  if (count_ > 0) {
    window_d_[next_] = sum_ / static_cast<double>(count_);
    next_ = (next_ + 1) % window_;
    if (filled_ < window_) ++filled_;
  }
  sum_ = 0;
  count_ = 0;
  if (filled_ < 2) {
    mean_ = 0;
    ci95_ = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const MeanHalfWidth m = mean_ci95_of(std::span<const double>(window_d_.data(), filled_));
  mean_ = m.mean;
  ci95_ = m.ci95;
  if (filled_ * 2 < window_) return;  // too few rounds yet to decide on
  trusted_ = trusted_ ? mean_ > 0 : mean_ - ci95_ > 0;
}

void PlanSelector::save(std::ostream& out) const {
  bin::write<std::uint8_t>(out, trusted_ ? 1 : 0);
  bin::write_vector(out, std::vector<double>{sum_, mean_, ci95_});
  bin::write_vector(out, std::vector<long long>{count_, static_cast<long long>(next_),
                                                static_cast<long long>(filled_)});
  bin::write_vector(out, window_d_);
}

void PlanSelector::load(std::istream& in) {
  const auto trusted = bin::read<std::uint8_t>(in, "plan selector");
  if (trusted > 1) throw std::runtime_error("plan selector: a flag that is neither 0 nor 1");
  const auto sums = bin::read_vector<double>(in, "plan selector", 3);
  const auto counts = bin::read_vector<long long>(in, "plan selector", 3);
  std::vector<double> d =
      bin::read_vector<double>(in, "plan selector", static_cast<long long>(window_));
  for (const double x : d) {
    if (!std::isfinite(x)) throw std::runtime_error("plan selector: a non-finite value");
  }
  if (!std::isfinite(sums[0]) || counts[0] < 0 || counts[1] < 0 ||
      counts[1] >= static_cast<long long>(window_) || counts[2] < 0 ||
      counts[2] > static_cast<long long>(window_)) {
    throw std::runtime_error("plan selector: counts or sums out of range");
  }
  trusted_ = trusted == 1;
  sum_ = sums[0];
  mean_ = sums[1];
  ci95_ = sums[2];
  count_ = counts[0];
  next_ = static_cast<std::size_t>(counts[1]);
  filled_ = static_cast<std::size_t>(counts[2]);
  window_d_ = std::move(d);
}

}  // namespace dtec::learner
