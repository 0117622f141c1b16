#include "dtec/policy/policy.hpp"

namespace dtec::policy {

StepResult Policy::step(Environment& env) {
  if (allocation_.users() != env.params().users()) allocation_.resize(env.params().users());
  decide(env, allocation_);
  return env.execute(allocation_);
}

void Policy::prepare(const Config&, std::shared_ptr<const gaze::AttentionTrace>, std::uint64_t) {}
RoundStats Policy::on_round_end() { return {}; }
bool Policy::explores() const { return false; }
const model::Allocation* Policy::greedy_allocation() const { return nullptr; }
bool Policy::learn_asynchronously() { return false; }
double Policy::learner_lag_slots() const { return 0.0; }
void Policy::decision_published() {}
void Policy::save(std::ostream&) const {}
void Policy::load(std::istream&) {}

}  // namespace dtec::policy
