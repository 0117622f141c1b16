#include "dtec/oracle/user_problem.hpp"

#include <algorithm>
#include <cmath>

namespace dtec::oracle {
namespace {

/// E and its first two derivatives in the free u at one point.
struct Local {
  double r[2] = {0, 0};
  double a = 0, c = 0, p = 0, q = 0, s = 0, e = 0;
  double eu[2] = {0, 0};
  double euu[2][2] = {{0, 0}, {0, 0}};
};

void local_eval(const UserProblem& up, double theta, const double* u, Local& l, bool second) {
  l.a = up.a_fixed;
  l.c = up.c_fixed;
  for (int i = 0; i < up.nfree; ++i) {
    const int a = up.level[i];
    l.r[i] = std::exp(u[i]);
    l.a += up.alpha[a] * l.r[i];
    l.c += up.beta[a] * l.r[i];
  }
  const double t = up.deadline_s;
  l.p = std::sqrt(l.a);
  l.q = std::sqrt(theta * l.c);
  l.s = l.p + l.q;
  l.e = l.s * l.s / t;
  double g[2] = {0, 0};
  for (int i = 0; i < up.nfree; ++i) {
    const int a = up.level[i];
    // ∂E/∂r_a = S·(alpha_a/√A + θ·beta_a/√(θC))/T; chain rule to u = ln r.
    g[i] = up.alpha[a] / l.p + theta * up.beta[a] / l.q;
    l.eu[i] = l.r[i] * l.s * g[i] / t;
  }
  if (!second) return;
  const double p3 = 2 * l.p * l.p * l.p, q3 = 2 * l.q * l.q * l.q;
  for (int i = 0; i < up.nfree; ++i) {
    for (int j = 0; j < up.nfree; ++j) {
      const int a = up.level[i], b = up.level[j];
      const double err = (0.5 * g[i] * g[j] -
                          l.s * (up.alpha[a] * up.alpha[b] / p3 +
                                 theta * theta * up.beta[a] * up.beta[b] / q3)) /
                         t;
      l.euu[i][j] = l.r[i] * l.r[j] * err + (i == j ? l.eu[i] : 0.0);
    }
  }
}

void fill(const UserProblem& up, double theta, const Local& l, UserPoint& p) {
  p.e = l.e;
  p.b = l.p * l.s / up.deadline_s;
  p.f = l.q * l.s / (theta * up.deadline_s);
  p.qoe = up.qoe(p.u);
}

// Tolerances: u = ln r is O(1); 1e-13 is far below anything eq. 3 can see.
constexpr double kStepTol = 1e-13;
constexpr double kBoundTol = 1e-12;

/// max Σ slope·u − price·E over the box by projected Newton (Bertsekas):
/// variables at a bound whose gradient pushes outwards are held, Newton on
/// the rest, Armijo backtracking on the projected arc while far from the
/// optimum (near it the objective's rounding noise exceeds its increase, so
/// a tiny Newton decrement takes the full step: quadratic convergence).
void solve_box(const UserProblem& up, double theta, double price, double* u) {
  for (int i = 0; i < up.nfree; ++i) {
    u[i] = std::clamp(u[i], up.ulo[up.level[i]], up.uhi[up.level[i]]);
  }
  Local l, ln;
  for (int it = 0; it < 100; ++it) {
    local_eval(up, theta, u, l, true);
    double grad[2] = {0, 0};
    int idx[2], nf = 0;
    for (int i = 0; i < up.nfree; ++i) {
      const int a = up.level[i];
      grad[i] = up.slope[a] - price * l.eu[i];
      const bool at_lo = u[i] <= up.ulo[a] + kBoundTol, at_hi = u[i] >= up.uhi[a] - kBoundTol;
      if ((at_lo && grad[i] <= 0) || (at_hi && grad[i] >= 0)) continue;
      idx[nf++] = i;
    }
    if (nf == 0) return;
    double d[2] = {0, 0};
    if (nf == 1) {
      d[idx[0]] = grad[idx[0]] / (price * l.euu[idx[0]][idx[0]]);
    } else {
      const double m00 = price * l.euu[0][0], m01 = price * l.euu[0][1], m11 = price * l.euu[1][1];
      const double det = m00 * m11 - m01 * m01;
      d[0] = (m11 * grad[0] - m01 * grad[1]) / det;
      d[1] = (m00 * grad[1] - m01 * grad[0]) / det;
    }
    const double decrement = grad[0] * d[0] + grad[1] * d[1];
    const double phi0 = up.slope[up.level[0]] * u[0] +
                        (up.nfree > 1 ? up.slope[up.level[1]] * u[1] : 0.0) - price * l.e;
    double un[2] = {u[0], u[1]};
    double t = 1.0;
    for (int ls = 0; ls < 60; ++ls) {
      for (int i = 0; i < up.nfree; ++i) {
        const int a = up.level[i];
        un[i] = std::clamp(u[i] + t * d[i], up.ulo[a], up.uhi[a]);
      }
      if (decrement < 1e-9) break;  // quadratic region: take the Newton step
      local_eval(up, theta, un, ln, false);
      const double phin = up.slope[up.level[0]] * un[0] +
                          (up.nfree > 1 ? up.slope[up.level[1]] * un[1] : 0.0) - price * ln.e;
      const double predicted = grad[0] * (un[0] - u[0]) + grad[1] * (un[1] - u[1]);
      if (phin >= phi0 + 1e-4 * predicted) break;
      t *= 0.5;
    }
    double step = 0;
    for (int i = 0; i < up.nfree; ++i) {
      step = std::max(step, std::abs(un[i] - u[i]));
      u[i] = un[i];
    }
    if (step < kStepTol) return;
  }
}

/// Least E on the floor line Σ slope·u = floor − q_fixed inside the box.
bool solve_floor(const UserProblem& up, double theta, double floor, double* u) {
  const double ell = floor - up.q_fixed;
  if (up.nfree == 0) return up.q_fixed >= floor;
  const int a0 = up.level[0];
  if (up.nfree == 1) {
    const double x = ell / up.slope[a0];
    if (x > up.uhi[a0] + kBoundTol) return false;
    u[0] = std::clamp(x, up.ulo[a0], up.uhi[a0]);
    return true;
  }
  const int a1 = up.level[1];
  const double warm = u[0];
  const double s0 = up.slope[a0], s1 = up.slope[a1], k = s0 / s1;
  // u1 = (ell − s0·x)/s1 must stay in its range: bounds on x = u0.
  double xl = std::max(up.ulo[a0], (ell - s1 * up.uhi[a1]) / s0);
  double xh = std::min(up.uhi[a0], (ell - s1 * up.ulo[a1]) / s0);
  if (xl > xh + kBoundTol) return false;
  if (xl > xh) xl = xh;
  auto set = [&](double x) {
    u[0] = x;
    u[1] = std::clamp((ell - s0 * x) / s1, up.ulo[a1], up.uhi[a1]);
  };
  Local l;
  // dE/dx along the line; E is convex in x, so its derivative is monotone.
  auto deriv = [&](double x, double* second) {
    set(x);
    local_eval(up, theta, u, l, second != nullptr);
    if (second) *second = l.euu[0][0] - 2 * k * l.euu[0][1] + k * k * l.euu[1][1];
    return l.eu[0] - k * l.eu[1];
  };
  if (deriv(xl, nullptr) >= 0) {
    set(xl);
    return true;
  }
  if (deriv(xh, nullptr) <= 0) {
    set(xh);
    return true;
  }
  double lo = xl, hi = xh;
  double x = std::clamp(warm, xl, xh);
  for (int it = 0; it < 100; ++it) {
    double h2 = 0;
    const double h = deriv(x, &h2);
    if (h > 0) hi = x; else lo = x;
    double xn = (h2 > 0) ? x - h / h2 : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    const bool done = std::abs(xn - x) < kStepTol || hi - lo < kStepTol;
    x = xn;
    if (done) break;
  }
  set(x);
  return true;
}

}  // namespace

double UserProblem::qoe(const double* u) const {
  double q = q_fixed;
  for (int i = 0; i < nfree; ++i) q += slope[level[i]] * u[i];
  return q;
}

void evaluate_point(const UserProblem& up, double theta, UserPoint& p) {
  Local l;
  local_eval(up, theta, p.u, l, false);
  fill(up, theta, l, p);
  p.de_dlog_price = 0;
}

void top_point(const UserProblem& up, double theta, UserPoint& p) {
  for (int i = 0; i < up.nfree; ++i) p.u[i] = up.uhi[up.level[i]];
  p.floor_active = false;
  evaluate_point(up, theta, p);
}

void bottom_point(const UserProblem& up, double theta, UserPoint& p) {
  for (int i = 0; i < up.nfree; ++i) p.u[i] = up.ulo[up.level[i]];
  p.floor_active = false;
  evaluate_point(up, theta, p);
}

double price_keeping_top(const UserProblem& up, double theta) {
  if (up.nfree == 0) return std::numeric_limits<double>::infinity();
  double u[2] = {0, 0};
  for (int i = 0; i < up.nfree; ++i) u[i] = up.uhi[up.level[i]];
  Local l;
  local_eval(up, theta, u, l, false);
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < up.nfree; ++i) m = std::min(m, up.slope[up.level[i]] / l.eu[i]);
  return m;
}

double price_forcing_bottom(const UserProblem& up, double theta) {
  if (up.nfree == 0) return 0.0;
  double u[2] = {0, 0};
  for (int i = 0; i < up.nfree; ++i) u[i] = up.ulo[up.level[i]];
  Local l;
  local_eval(up, theta, u, l, false);
  double m = 0;
  for (int i = 0; i < up.nfree; ++i) m = std::max(m, up.slope[up.level[i]] / l.eu[i]);
  return m;
}

bool solve_user(const UserProblem& up, double theta, double price, double floor, UserPoint& p) {
  p.floor_active = false;
  if (up.nfree > 0) {
    if (!(price > 0)) {
      for (int i = 0; i < up.nfree; ++i) p.u[i] = up.uhi[up.level[i]];
    } else if (std::isinf(price)) {
      for (int i = 0; i < up.nfree; ++i) p.u[i] = up.ulo[up.level[i]];
    } else {
      solve_box(up, theta, price, p.u);
    }
  }
  if (floor > kNoFloor && up.qoe(p.u) < floor) {
    if (!solve_floor(up, theta, floor, p.u)) return false;
    p.floor_active = true;
  }
  Local l;
  local_eval(up, theta, p.u, l, true);
  fill(up, theta, l, p);
  p.de_dlog_price = 0;
  if (p.floor_active || !(price > 0) || std::isinf(price)) return true;
  // Implicit differentiation of slope = price·E_u on the interior variables:
  // price·dE/dprice = −E_Fᵀ·E_FF⁻¹·E_F.
  int idx[2], nf = 0;
  for (int i = 0; i < up.nfree; ++i) {
    const int a = up.level[i];
    if (p.u[i] > up.ulo[a] + kBoundTol && p.u[i] < up.uhi[a] - kBoundTol) idx[nf++] = i;
  }
  if (nf == 1) {
    p.de_dlog_price = -l.eu[idx[0]] * l.eu[idx[0]] / l.euu[idx[0]][idx[0]];
  } else if (nf == 2) {
    const double m00 = l.euu[0][0], m01 = l.euu[0][1], m11 = l.euu[1][1];
    const double det = m00 * m11 - m01 * m01;
    const double x0 = (m11 * l.eu[0] - m01 * l.eu[1]) / det;
    const double x1 = (m00 * l.eu[1] - m01 * l.eu[0]) / det;
    p.de_dlog_price = -(l.eu[0] * x0 + l.eu[1] * x1);
  }
  return true;
}

}  // namespace dtec::oracle
