#include "dtec/learner/deployment_gate.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "dtec/util/binary_io.hpp"

namespace dtec::learner {
namespace {

/// The gate's draws: a stream of the learner's seed that no other draw uses.
constexpr std::uint64_t kGateStream = 0x6761746555ULL;  // "gateU"

}  // namespace

DeploymentGate::DeploymentGate(const LearnerConfig& learner, const model::SystemParams& params,
                               std::uint64_t seed)
    : probe_share_(learner.gate_probe_share),
      evaluator_(params),
      scratch_(params.users()),
      rng_(seed, kGateStream),
      rounds_(static_cast<std::size_t>(std::max(learner.gate_window_rounds, 0))) {
  if (!(probe_share_ > 0 && probe_share_ < 0.5)) {
    throw std::logic_error("DeploymentGate: a probe share outside (0, 0.5)");
  }
}

bool DeploymentGate::learner_executes() {
  const bool probe = rng_.uniform01() < probe_share_;
  return open_ != probe;
}

void DeploymentGate::record(const DecidedSlot& slot) {
  if (slot.guarded || slot.plan_probe) return;  // not the gate's draw
  const double y =
      slot.physical_reward - measured_reward(evaluator_, scratch_, slot, slot.baseline);
  rounds_.add(slot.proposal_executed ? 0 : 1, y);
}

void DeploymentGate::end_round() { open_ = rounds_.end_round(open_); }

void DeploymentGate::save(std::ostream& out) const {
  bin::write<std::uint8_t>(out, open_ ? 1 : 0);
  const Rng::State& s = rng_.state();
  bin::write_vector(out, std::vector<std::uint64_t>(s.begin(), s.end()));
  rounds_.save(out);
}

void DeploymentGate::load(std::istream& in) {
  const auto open = bin::read<std::uint8_t>(in, "deployment gate");
  if (open > 1) throw std::runtime_error("deployment gate: a flag that is neither 0 nor 1");
  const auto state = bin::read_vector<std::uint64_t>(in, "deployment gate", 4);
  rounds_.load(in, "deployment gate");
  open_ = open == 1;
  rng_.set_state({state[0], state[1], state[2], state[3]});
}

}  // namespace dtec::learner
