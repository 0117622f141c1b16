#pragma once
// Numbers as REPORT.md and its claims write them (private to src/reproduce).
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "dtec/reproduce/stats.hpp"

namespace dtec::reproduce {

/// "mean ± ci95" (the mean alone with a single seed).
inline std::string pm(const MeanCi& m, int digits = 2) {
  if (std::isnan(m.ci95)) return fmt::format("{:.{}f}", m.mean, digits);
  return fmt::format("{:.{}f} ± {:.{}f}", m.mean, digits, m.ci95, digits);
}

/// `part` as a signed percentage of `whole` ("+12.3%").
inline std::string percent(double part, double whole) {
  return fmt::format("{:+.1f}%", 100.0 * part / whole);
}

}  // namespace dtec::reproduce
