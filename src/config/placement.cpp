// Where the K users stand: the listed positions, then (extend_uniform) users
// drawn over the listed users' distances and sector. docs/model.md, "Scenario".
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/util/rng.hpp"

namespace dtec {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

/// The smallest arc [start, start + width] (rad) around the BS that holds
/// every listed user's angle: the circle less its largest gap between
/// neighbouring angles (one user: width 0).
struct Arc {
  double start_rad = 0, width_rad = 0;
};
Arc listed_arc(std::vector<double> angles_rad) {
  std::sort(angles_rad.begin(), angles_rad.end());
  const std::size_t n = angles_rad.size();
  std::size_t after = n - 1;  // the largest gap follows angles_rad[after]
  double largest = angles_rad[0] + kTwoPi - angles_rad[n - 1];
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double gap = angles_rad[i + 1] - angles_rad[i];
    if (gap > largest) {
      largest = gap;
      after = i;
    }
  }
  return {angles_rad[(after + 1) % n], kTwoPi - largest};
}

}  // namespace

std::vector<std::array<double, 2>> placed_user_positions_m(const SystemConfig& c) {
  const std::size_t users = static_cast<std::size_t>(c.users);
  const std::vector<std::array<double, 2>>& listed = c.user_positions_m;
  if (users <= listed.size()) return {listed.begin(), listed.begin() + c.users};
  if (c.user_placement == UserPlacement::kListed || listed.empty()) {
    throw std::logic_error("placed_user_positions_m: " + std::to_string(listed.size()) +
                           " listed positions for " + std::to_string(users) +
                           " users (validate() rejects this)");
  }
  const auto [bx, by] = c.bs_position_m;
  std::vector<double> angles_rad;
  double d_min_m = INFINITY, d_max_m = 0;
  for (const auto& [x, y] : listed) {
    const double d_m = std::hypot(x - bx, y - by);
    d_min_m = std::min(d_min_m, d_m);
    d_max_m = std::max(d_max_m, d_m);
    const double a = std::atan2(y - by, x - bx);
    angles_rad.push_back(a < 0 ? a + kTwoPi : a);
  }
  const Arc arc = listed_arc(std::move(angles_rad));
  std::vector<std::array<double, 2>> out(listed);
  out.reserve(users);
  Rng rng = make_rng(c.placement_seed, RngStream::kUserPlacement);
  while (out.size() < users) {
    // Uniform in distance, not in area: the drawn users keep the listed
    // users' spread of path loss rather than crowding the far edge.
    const double d_m = rng.uniform(d_min_m, d_max_m);
    const double theta_rad = arc.start_rad + arc.width_rad * rng.uniform01();
    out.push_back({bx + d_m * std::cos(theta_rad), by + d_m * std::sin(theta_rad)});
  }
  return out;
}

}  // namespace dtec
