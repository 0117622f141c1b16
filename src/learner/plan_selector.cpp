#include "dtec/learner/plan_selector.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "dtec/util/binary_io.hpp"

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
      probe_share_(learner.gate_probe_share),
      rng_(seed, kSelectorStream),
      rounds_(static_cast<std::size_t>(std::max(learner.gate_window_rounds, 0))) {
  if (!(probe_share_ > 0 && probe_share_ < 0.5)) {
    throw std::logic_error("PlanSelector: a probe share outside (0, 0.5)");
  }
}

void PlanSelector::reset() {
  trusted_ = false;
  rounds_.reset();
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
  rounds_.add(slot.own_trusted != slot.plan_probe ? 0 : 1, y);
}

void PlanSelector::end_round() { trusted_ = rounds_.end_round(trusted_); }

void PlanSelector::save(std::ostream& out) const {
  bin::write<std::uint8_t>(out, trusted_ ? 1 : 0);
  const Rng::State& s = rng_.state();
  bin::write_vector(out, std::vector<std::uint64_t>(s.begin(), s.end()));
  rounds_.save(out);
}

void PlanSelector::load(std::istream& in) {
  const auto trusted = bin::read<std::uint8_t>(in, "plan selector");
  if (trusted > 1) throw std::runtime_error("plan selector: a flag that is neither 0 nor 1");
  const auto state = bin::read_vector<std::uint64_t>(in, "plan selector", 4);
  rounds_.load(in, "plan selector");
  trusted_ = trusted == 1;
  rng_.set_state({state[0], state[1], state[2], state[3]});
}

}  // namespace dtec::learner
