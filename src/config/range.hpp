#pragma once
// What a key of the configuration accepts: a numeric interval (Range) or a
// list of words (Choices). Private to the config module.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace dtec::config_detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Allowed interval of a numeric key.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  /// Whether `v` is finite and inside.
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? v <= lo : v < lo) return false;
    if (hi_open ? v >= hi : v > hi) return false;
    return true;
  }
  /// The interval as messages show it, e.g. "(0, inf]".
  std::string text() const {
    auto num = [](double x) {
      if (x == kInf) return std::string("inf");
      if (x == -kInf) return std::string("-inf");
      return fmt::format("{}", x);
    };
    return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", num(lo), num(hi), hi_open ? ")" : "]");
  }
};
inline const Range kPositive{0, kInf, true, false};
inline const Range kNonNegative{0, kInf, false, false};
inline const Range kUnit{0, 1, false, false};
inline const Range kAny{};

/// The words a string or enum key accepts, in the enum's order; empty for
/// a free string.
using Choices = std::vector<std::string_view>;

}  // namespace dtec::config_detail
