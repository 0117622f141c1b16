#pragma once
// The oracle's fixed set-up (docs/oracle.md, "Code"): what it derives once
// from the parameters and options, the guards it applies, and the modes a
// user can have in a combination.
#include <limits>

#include "dtec/config/config.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/oracle.hpp"

namespace dtec::oracle::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// The oracle aims at T_th·(1 − 1e-9) so that rounding in the physical
/// evaluation (delivered = T_k ≤ T_th) cannot miss the deadline.
inline constexpr double kDeadlineGuard = 1e-9;
/// Shares are scaled by 1 − 1e-12 so that rounding never exceeds a budget.
inline constexpr double kBudgetGuard = 1e-12;
/// A combination counts as feasible only with this slack at its least-cost
/// point, so that its dual solution has finite prices.
inline constexpr double kFeasibleGuard = 1e-9;
/// Floors aim a little above QoE_th: the final re-derivation of the
/// resolutions from rounded shares must not fall below the threshold.
inline constexpr double kFloorGuard = 1e-8;

/// What the oracle does with one user in a combination.
enum Mode : char {
  kOut = 0,    ///< no resources: QoE 0, the QoE penalty
  kFree = 1,   ///< served, resolutions in their ranges
  kFloor = 2,  ///< served, resolutions in their ranges with QoE ≥ QoE_th
  kTwoK = 3,   ///< served with the 2K stream (OracleOptions::twok_stream)
};

/// The parameters and options, with what the solver reads of them.
struct OracleSetup {
  model::SystemParams p;  ///< a copy: the oracle outlives no caller's parameters
  OracleOptions opt;      ///< the search's budgets and the 2K stream
  int users;              ///< K
  double bmax, fmax;      ///< B_max, f_max: the units of the shares
  double deadline;        ///< T_th shrunk by kDeadlineGuard
  double qoe_th;          ///< QoE_th
  double floor_qoe;       ///< what a floor aims at: QoE_th raised by kFloorGuard
  double pen_qoe;         ///< ϖ1
  double hf_th;           ///< hfQoE_th
  bool psd;               ///< noise_mode = psd: spectral efficiency depends on B_k

  /// From the system's parameters and the search options.
  OracleSetup(const model::SystemParams& params, const OracleOptions& options)
      : p(params),
        opt(options),
        users(params.users()),
        bmax(params.config.bandwidth_budget_hz()),
        fmax(params.config.cpu_budget_hz()),
        deadline(params.config.deadline_s * (1.0 - kDeadlineGuard)),
        qoe_th(params.config.qoe_th),
        floor_qoe(params.config.qoe_th * (1.0 + kFloorGuard) + kFloorGuard),
        pen_qoe(params.config.penalty_qoe),
        hf_th(params.config.hfqoe_th),
        psd(params.config.noise_mode == NoiseMode::kPsd) {}
};

}  // namespace dtec::oracle::detail
