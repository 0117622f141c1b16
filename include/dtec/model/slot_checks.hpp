#pragma once
/// The checks on one slot's inputs that every front end applies to what a
/// user or a client sends (`dtec eval`'s slot JSON, `dtec serve`'s reports
/// and decisions): each returns what is wrong, in words, or nothing. The
/// caller names the field (a JSON path, a protobuf field).
#include <optional>
#include <string>

#include "dtec/config/config.hpp"

namespace dtec::model {

/// N_{k,1..3}: non-negative integers summing to N = system.tiles().
std::optional<std::string> tile_counts_problem(long long n1, long long n2, long long n3, int tiles);
/// What tile_counts_problem expects, for messages about the shape itself.
std::string tile_counts_expected(int tiles);

/// A finite number ≥ lo (> lo when `open`); `expected` says what in words.
std::optional<std::string> number_problem(double x, double lo, bool open, const char* expected);
/// A finite number in [lo, hi].
std::optional<std::string> range_problem(double x, double lo, double hi);

/// Σ B_k ≤ B_max and Σ f_k ≤ f_max with a relative slack of 1e-9 (decimal
/// round-off in hand-written inputs): which budget is exceeded, or nothing.
std::optional<std::string> bandwidth_sum_problem(double sum_hz, const SystemConfig& system);
std::optional<std::string> cpu_sum_problem(double sum_hz, const SystemConfig& system);

}  // namespace dtec::model
