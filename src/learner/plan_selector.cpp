#include "dtec/learner/plan_selector.hpp"

#include <algorithm>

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
      test_(static_cast<std::size_t>(std::max(learner.gate_window_rounds, 0)),
            learner.gate_probe_share, seed, kSelectorStream) {}

void PlanSelector::reset() { test_.reset(); }

void PlanSelector::plan(const policy::DecisionContext& context, const BeliefView& belief,
                        const oracle::Admission* admission, DecidedSlot& slot) {
  context.twin().conditions(context.slot(), view_);
  twin_.new_slot(admission);
  slot.twin_plan = twin_.at(view_);  // same sizes: copies, allocates nothing
  belief.own_conditions(context, view_);
  own_.new_slot(admission);
  slot.own_plan = own_.at(view_);
  slot.own_belief = true;
  slot.own_trusted = test_.taken();
}

void PlanSelector::record(const DecidedSlot& slot) {
  if (slot.proposal_executed || slot.guarded) return;  // neither plan executed
  const double y =
      slot.physical_reward - measured_reward(evaluator_, scratch_, slot, slot.twin_plan);
  test_.add(slot.own_trusted != slot.plan_probe ? 0 : 1, y);
}

void PlanSelector::end_round() { test_.end_round(); }

void PlanSelector::save(std::ostream& out) const { test_.save(out); }

void PlanSelector::load(std::istream& in) { test_.load(in, "plan selector"); }

}  // namespace dtec::learner
