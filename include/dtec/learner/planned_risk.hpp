#pragma once
/// dt-opt's solver at dt-opt's planned miss risk (baseline.dt_opt_miss_risk
/// for every user) on the twin's view of a slot, without dt-opt's 2K
/// fallback: what the residual action space corrects and what the dt_opt
/// reward baseline prices. It is not dt-opt's decision
/// (oracle::ExpectedRewardPolicy), which also weighs the 2K allocation on
/// the experienced hfQoE history. One object per learner serves both, so a
/// slot is solved once.
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/risk_planner.hpp"

namespace dtec::learner {

class PlannedRiskSolve {
public:
  explicit PlannedRiskSolve(const Config& config);

  /// A new slot: the next at() solves again, serving the users `admission`
  /// requires (oracle::FairAdmission; nullptr: none). It must outlive the slot.
  void new_slot(const oracle::Admission* admission = nullptr) {
    solved_ = false;
    admission_ = admission;
  }
  /// The allocation at the planned risk on `view`, the twin's view of the
  /// current slot: solved at the slot's first call, then the same.
  /// Allocates nothing.
  const model::Allocation& at(const model::SlotConditions& view);

private:
  oracle::RiskPlanner planner_;
  std::vector<double> risks_;  ///< the planned risk, per user
  model::Allocation allocation_;
  const oracle::Admission* admission_ = nullptr;
  bool solved_ = false;
};

}  // namespace dtec::learner
