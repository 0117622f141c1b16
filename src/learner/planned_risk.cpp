#include "dtec/learner/planned_risk.hpp"

namespace dtec::learner {

PlannedRiskSolve::PlannedRiskSolve(const Config& config)
    : planner_(oracle::make_twin_planner(config)),
      risks_(static_cast<std::size_t>(config.system.users), config.baseline.dt_opt_miss_risk),
      allocation_(config.system.users) {}

const model::Allocation& PlannedRiskSolve::at(const model::SlotConditions& view) {
  if (!solved_) {
    planner_.solve_at(view, risks_, allocation_, admission_);
    solved_ = true;
  }
  return allocation_;
}

}  // namespace dtec::learner
