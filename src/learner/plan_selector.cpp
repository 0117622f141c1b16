#include "dtec/learner/plan_selector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dtec/util/binary_io.hpp"
#include "dtec/util/student_t.hpp"

namespace dtec::learner {
namespace {

/// The selector's draws: a stream of the learner's seed that no other draw uses.
constexpr std::uint64_t kSelectorStream = 0x706c616e55ULL;  // "planU"

}  // namespace

PlanSelector::PlanSelector(const Config& config, const LearnerConfig& learner, std::uint64_t seed)
    : twin_(config),
      own_(config),
      view_(config.system.users),
      evaluator_(model::SystemParams(config.system)),
      scratch_(config.system.users),
      window_(static_cast<std::size_t>(learner.gate_window_rounds)),
      probe_share_(learner.gate_probe_share),
      rng_(seed, kSelectorStream),
      window_d_(window_, 0.0) {
  if (!(probe_share_ > 0 && probe_share_ < 0.5) || window_ < 2) {
    throw std::logic_error("PlanSelector: a probe share outside (0, 0.5) or a window under 2");
  }
}

void PlanSelector::reset() {
  trusted_ = false;
  sum_[0] = sum_[1] = 0;
  count_[0] = count_[1] = 0;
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

bool PlanSelector::probes() { return rng_.uniform01() < probe_share_; }

void PlanSelector::record(const DecidedSlot& slot) {
  if (slot.proposal_executed || slot.guarded) return;  // neither plan executed
  const double y =
      slot.physical_reward - measured_reward(evaluator_, scratch_, slot, slot.twin_plan);
  const int arm = slot.own_trusted != slot.plan_probe ? 0 : 1;
  sum_[arm] += y;
  ++count_[arm];
}

void PlanSelector::end_round() {
  // A round with either plan unexecuted adds no value.
  if (count_[0] > 0 && count_[1] > 0) {
    window_d_[next_] = sum_[0] / static_cast<double>(count_[0]) -
                       sum_[1] / static_cast<double>(count_[1]);
    next_ = (next_ + 1) % window_;
    if (filled_ < window_) ++filled_;
  }
  sum_[0] = sum_[1] = 0;
  count_[0] = count_[1] = 0;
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
  const Rng::State& s = rng_.state();
  bin::write_vector(out, std::vector<std::uint64_t>(s.begin(), s.end()));
  bin::write_vector(out, std::vector<double>{sum_[0], sum_[1], mean_, ci95_});
  bin::write_vector(out, std::vector<long long>{count_[0], count_[1],
                                                static_cast<long long>(next_),
                                                static_cast<long long>(filled_)});
  bin::write_vector(out, window_d_);
}

void PlanSelector::load(std::istream& in) {
  const auto trusted = bin::read<std::uint8_t>(in, "plan selector");
  if (trusted > 1) throw std::runtime_error("plan selector: a flag that is neither 0 nor 1");
  const auto state = bin::read_vector<std::uint64_t>(in, "plan selector", 4);
  const auto sums = bin::read_vector<double>(in, "plan selector", 4);
  const auto counts = bin::read_vector<long long>(in, "plan selector", 4);
  std::vector<double> d =
      bin::read_vector<double>(in, "plan selector", static_cast<long long>(window_));
  for (const double x : d) {
    if (!std::isfinite(x)) throw std::runtime_error("plan selector: a non-finite value");
  }
  if (!std::isfinite(sums[0]) || !std::isfinite(sums[1]) || counts[0] < 0 || counts[1] < 0 ||
      counts[2] < 0 || counts[2] >= static_cast<long long>(window_) || counts[3] < 0 ||
      counts[3] > static_cast<long long>(window_)) {
    throw std::runtime_error("plan selector: counts or sums out of range");
  }
  trusted_ = trusted == 1;
  rng_.set_state({state[0], state[1], state[2], state[3]});
  sum_[0] = sums[0];
  sum_[1] = sums[1];
  mean_ = sums[2];
  ci95_ = sums[3];
  count_[0] = counts[0];
  count_[1] = counts[1];
  next_ = static_cast<std::size_t>(counts[2]);
  filled_ = static_cast<std::size_t>(counts[3]);
  window_d_ = std::move(d);
}

}  // namespace dtec::learner
