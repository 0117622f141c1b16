#include "dtec/learner/action_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dtec/env/dtec_env.hpp"
#include "dtec/util/error.hpp"

namespace dtec::learner {

ActionMapping::ActionMapping(const Config& config, const LearnerConfig& learner,
                             PlannedRiskSolve& planned, const BeliefView& belief)
    : space_(learner.action_space),
      dim_(dim_for(learner.action_space, config.system.users)),
      log_risk_lo_(std::log(learner.guided_miss_risk_range[0])),
      log_risk_hi_(std::log(learner.guided_miss_risk_range[1])),
      planner_(oracle::make_twin_planner(config)),
      fair_(config),
      planned_(planned),
      belief_(belief),
      view_(config.system.users),
      base_action_(static_cast<std::size_t>(env::DtecEnv::action_dim_for(config.system.users))),
      total_(base_action_.size()),
      risks_(static_cast<std::size_t>(config.system.users)) {
  if (fair_.active() && space_ == ActionSpace::kDirect) {
    throw InputError(
        "fairness.mode = \"guarantee\" needs a learner whose action_space is \"guided\" or "
        "\"residual\" (the direct space's shares have no admission; docs/fairness.md)");
  }
}

int ActionMapping::dim_for(ActionSpace space, int users) {
  return space == ActionSpace::kGuided ? users : env::DtecEnv::action_dim_for(users);
}

agent::ActorStart ActionMapping::actor_start(ActionSpace space) {
  agent::ActorStart start;
  if (space == ActionSpace::kResidual) {
    start.final_layer_bound = 0.0;
    start.uniform_warmup = false;
  }
  return start;
}

double ActionMapping::miss_risk(float a) const {
  const double unit = (std::clamp(static_cast<double>(a), -1.0, 1.0) + 1.0) / 2.0;
  return std::exp(log_risk_lo_ + unit * (log_risk_hi_ - log_risk_lo_));
}

void ActionMapping::begin_slot(const policy::DecisionContext& env) {
  slot_ = env.slot();
  admission_ = fair_.for_slot(env.deliveries(), env.slot());
  planned_.new_slot(admission_);
  switch (space_) {
    case ActionSpace::kDirect: break;
    case ActionSpace::kGuided: belief_.conditions(env, view_); break;
    case ActionSpace::kResidual:
      // dt-opt's solve at its planned risk: its 2K fallback has a UHD level
      // below r_{k,3}, outside what 4K values can express.
      belief_.conditions(env, view_);
      env.action_of(planned_.at(view_), base_action_);
      break;
  }
}

void ActionMapping::map(const policy::DecisionContext& env, std::span<const float> action,
                        model::Allocation& out) {
  if (static_cast<int>(action.size()) != dim_) {
    throw std::invalid_argument("ActionMapping::map: action has " + std::to_string(action.size()) +
                                " values, expected " + std::to_string(dim_));
  }
  if (space_ != ActionSpace::kDirect && slot_ != env.slot()) {
    throw std::logic_error("ActionMapping::map: begin_slot() was not called for slot " +
                           std::to_string(env.slot()));
  }
  switch (space_) {
    case ActionSpace::kDirect: env.map_action(action, out); return;
    case ActionSpace::kGuided:
      for (std::size_t k = 0; k < risks_.size(); ++k) {
        if (std::isnan(action[k])) {
          throw std::invalid_argument("ActionMapping::map: NaN in actor output at index " +
                                      std::to_string(k));
        }
        risks_[k] = miss_risk(action[k]);
      }
      planner_.solve_at(view_, risks_, out, admission_);
      return;
    case ActionSpace::kResidual:
      for (std::size_t i = 0; i < total_.size(); ++i) {
        total_[i] = std::clamp(base_action_[i] + action[i], -1.0f, 1.0f);  // NaN: map_action throws
      }
      env.map_action(total_, out);
      return;
  }
}

}  // namespace dtec::learner
