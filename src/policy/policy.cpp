#include "dtec/policy/policy.hpp"

namespace dtec::policy {

env::StepResult Policy::step(env::DtecEnv& env) {
  if (allocation_.users() != env.params().users()) allocation_.resize(env.params().users());
  decide(env, allocation_);
  return env.step_allocation(allocation_);
}

void Policy::prepare(const Config&, std::shared_ptr<const gaze::AttentionTrace>, std::uint64_t) {}
RoundStats Policy::on_round_end() { return {}; }
std::optional<double> Policy::greedy_reward() const { return std::nullopt; }
void Policy::save(std::ostream&) const {}
void Policy::load(std::istream&) {}

}  // namespace dtec::policy
