#pragma once
/// One user's share of the oracle's slot problem, in the variables of its
/// decomposition (docs/oracle.md): u_a = ln r_{k,a} for the free attention
/// levels, bandwidth in units of B_max and CPU in units of f_max.
///
/// For resolutions r the user's latency is A(r)/B + C(r)/f with A, C linear
/// in r (eqs. 6–8 with the true rate and CPU biases). The least cost
/// B + θ·f of meeting the deadline T at r is E(r; θ) = (√A + √(θC))²/T,
/// reached at B = √A·S/T, f = √(θC)·S/(θT), S = √A + √(θC). In u, E is
/// convex and the delivered QoE (eq. 3) is linear, so the per-user problem
///   max_u QoE(u) − λ'·E(u; θ)   s.t. u in its box, QoE(u) ≥ floor
/// is concave; solve_user solves it by projected Newton (a floor that binds
/// turns it into a 1-D convex line search).
#include <limits>

namespace dtec::oracle {

/// One user's coefficients for one slot (built by the oracle from the truth).
struct UserProblem {
  double alpha[3] = {0, 0, 0};  ///< A(r) = Σ_a alpha_a·r_a: download s × (B/B_max)
  double beta[3] = {0, 0, 0};   ///< C(r) = Σ_a beta_a·r_a: render s × (f/f_max)
  double slope[3] = {0, 0, 0};  ///< ∂QoE/∂ln r_a when delivered: PSNR·a·N_a/N
  double ulo[3] = {0, 0, 0};    ///< ln of the lowest resolution of each level
  double uhi[3] = {0, 0, 0};    ///< ln of the highest resolution of each level
  int nfree = 0;                ///< levels with tiles and a non-trivial range (≤ 2)
  int level[2] = {0, 0};        ///< which levels are free
  double a_fixed = 0;           ///< A of the fixed levels
  double c_fixed = 0;           ///< C of the fixed levels
  double q_fixed = 0;           ///< QoE when every free u is 0
  double deadline_s = 0;        ///< T (already shrunk by the oracle's rounding guard)
  double qoe_lo = 0;            ///< QoE at the lowest resolutions
  double qoe_hi = 0;            ///< QoE at the highest resolutions

  /// QoE (eq. 3, delivered) at free coordinates u.
  double qoe(const double* u) const;
};

/// A solution point of a user's problem and what the decomposition needs.
struct UserPoint {
  double u[2] = {0, 0};      ///< free coordinates (also the warm start)
  double e = 0;              ///< E(u; θ) = B + θ·f
  double b = 0;              ///< least bandwidth (units of B_max) meeting T at u
  double f = 0;              ///< least CPU (units of f_max) meeting T at u
  double qoe = 0;            ///< QoE(u)
  double de_dlog_price = 0;  ///< λ'·dE/dλ' (≤ 0): slope of the demand in ln λ'
  bool floor_active = false;
};

/// Price meaning "least E" (the limit λ' → ∞).
inline constexpr double kInfinitePrice = std::numeric_limits<double>::infinity();
/// Floor meaning "none".
inline constexpr double kNoFloor = -std::numeric_limits<double>::infinity();

/// Solves max QoE − price·E over the box with QoE ≥ floor at price ratio
/// θ > 0. price = 0 gives the top of the ranges, kInfinitePrice the least-E
/// point. `p.u` is the warm start. Returns false if no point of the box
/// meets the floor.
bool solve_user(const UserProblem& up, double theta, double price, double floor, UserPoint& p);

/// Fills e, b, f, qoe of `p` at its u (de_dlog_price = 0).
void evaluate_point(const UserProblem& up, double theta, UserPoint& p);

/// Sets p.u to the top (or bottom) of the box and evaluates it.
void top_point(const UserProblem& up, double theta, UserPoint& p);
void bottom_point(const UserProblem& up, double theta, UserPoint& p);

/// Gradient of E in u at the top or bottom of the box, for price brackets:
/// the price below which the user stays at the top is min_i slope_i/E_i(top),
/// the price above which it sits at the bottom max_i slope_i/E_i(bottom).
/// Returns +∞ / 0 for a user with no free level.
double price_keeping_top(const UserProblem& up, double theta);
double price_forcing_bottom(const UserProblem& up, double theta);

}  // namespace dtec::oracle
