#pragma once
// The oracle's one-dimensional root finders (docs/oracle.md, "Method" 3):
// a bracket walk and Brent's method, generic over the function.
#include <algorithm>
#include <cmath>
#include <limits>

namespace dtec::oracle::detail {

/// find_bracket gives up once |y| exceeds this (y is a log price: e^80).
inline constexpr double kBracketCap = 80.0;

/// Brent's root finder (zeroin) on [a, b] with f(a)·f(b) ≤ 0.
template <class F>
double brent_root(F&& f, double a, double fa, double b, double fb, double xtol, int max_iter) {
  if (fa == 0) return a;
  if (fb == 0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < max_iter; ++it) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qq = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q; else p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

/// For an increasing f: walks from y0 (doubling steps) until f changes
/// sign; false if none within kBracketCap or 64 steps.
template <class F>
bool find_bracket(F&& f, double y0, double step, double& a, double& fa, double& b, double& fb) {
  a = y0;
  fa = f(a);
  b = a;
  fb = fa;
  if (fa == 0) return true;
  const double dir = fa < 0 ? 1.0 : -1.0;
  for (int i = 0; i < 64; ++i) {
    b = a + dir * step;
    fb = f(b);
    if (fb == 0 || (fb > 0) != (fa > 0)) return true;
    if (std::abs(b) > kBracketCap) return false;
    a = b;
    fa = fb;
    step *= 2;
  }
  return false;
}

}  // namespace dtec::oracle::detail
