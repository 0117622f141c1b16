#include "dtec/model/slot_checks.hpp"

#include <fmt/format.h>

#include <cmath>

namespace dtec::model {

std::string tile_counts_expected(int tiles) {
  return fmt::format("3 non-negative integers [n1, n2, n3] summing to N = {}", tiles);
}

std::optional<std::string> tile_counts_problem(long long n1, long long n2, long long n3,
                                               int tiles) {
  for (const long long n : {n1, n2, n3}) {
    if (n < 0 || n > tiles) {
      return fmt::format("expected {}, got {}", tile_counts_expected(tiles), n);
    }
  }
  const long long sum = n1 + n2 + n3;
  if (sum != tiles) return fmt::format("expected {}, got sum {}", tile_counts_expected(tiles), sum);
  return std::nullopt;
}

std::optional<std::string> number_problem(double x, double lo, bool open, const char* expected) {
  if (!std::isfinite(x) || (open ? !(x > lo) : !(x >= lo))) {
    return fmt::format("expected {}, got {}", expected, x);
  }
  return std::nullopt;
}

std::optional<std::string> range_problem(double x, double lo, double hi) {
  if (!(x >= lo && x <= hi)) return fmt::format("expected a number in [{}, {}], got {}", lo, hi, x);
  return std::nullopt;
}

std::optional<std::string> bandwidth_sum_problem(double sum_hz, const SystemConfig& s) {
  if (!(sum_hz <= s.bandwidth_budget_hz() * (1 + 1e-9))) {
    return fmt::format(
        "sum {} exceeds B_max = {} (system.bandwidth_max_hz, scaled by system.resource_scaling)",
        sum_hz, s.bandwidth_budget_hz());
  }
  return std::nullopt;
}

std::optional<std::string> cpu_sum_problem(double sum_hz, const SystemConfig& s) {
  if (!(sum_hz <= s.cpu_budget_hz() * (1 + 1e-9))) {
    return fmt::format(
        "sum {} exceeds f_max = {} (system.cpu_max_hz, scaled by system.resource_scaling)",
        sum_hz, s.cpu_budget_hz());
  }
  return std::nullopt;
}

}  // namespace dtec::model
