#include "dtec/learner/deployment_gate.hpp"

#include <algorithm>

namespace dtec::learner {
namespace {

/// The gate's draws: a stream of the learner's seed that no other draw uses.
constexpr std::uint64_t kGateStream = 0x6761746555ULL;  // "gateU"

}  // namespace

DeploymentGate::DeploymentGate(const LearnerConfig& learner, const model::SystemParams& params,
                               std::uint64_t seed)
    : evaluator_(params),
      scratch_(params.users()),
      test_(static_cast<std::size_t>(std::max(learner.gate_window_rounds, 0)),
            learner.gate_probe_share, seed, kGateStream) {}

bool DeploymentGate::learner_executes() {
  const bool probe = test_.probe();
  return test_.taken() != probe;
}

void DeploymentGate::record(const DecidedSlot& slot) {
  if (slot.guarded || slot.plan_probe) return;  // not the gate's draw
  const double y =
      slot.physical_reward - measured_reward(evaluator_, scratch_, slot, slot.baseline);
  test_.add(slot.proposal_executed ? 0 : 1, y);
}

void DeploymentGate::end_round() { test_.end_round(); }

void DeploymentGate::save(std::ostream& out) const { test_.save(out); }

void DeploymentGate::load(std::istream& in) { test_.load(in, "deployment gate"); }

}  // namespace dtec::learner
