#include "dtec/world/render_contention.hpp"

#include <algorithm>
#include <stdexcept>

#include "dtec/model/equations.hpp"

namespace dtec::world {

double render_utilisation(const model::SystemParams& p, const model::SlotConditions& conditions,
                          const model::Allocation& allocation) {
  const SystemConfig& c = p.config;
  double cycles = 0;
  for (int k = 0; k < p.users(); ++k) {
    std::array<double, model::kLevels> level_bits{};
    for (int a = 0; a < model::kLevels; ++a) {
      level_bits[a] = model::level_gop_bits(
          conditions.tiles[k][a], model::tile_bits(allocation.resolution[k][a], c.tile_bits_max),
          c.frames_per_gop);
    }
    cycles += model::render_workload_cycles(level_bits, c.cycles_per_bit, c.render_workload_scale);
  }
  return cycles / (c.cpu_budget_hz() * c.deadline_s);
}

double render_slowdown(double utilisation, double knee, double slope) {
  return 1.0 + slope * std::max(0.0, utilisation - knee) / (1.0 - knee);
}

void apply_render_contention(const model::SystemParams& params, const WorldConfig& config,
                             const model::Allocation& allocation,
                             model::SlotConditions& conditions) {
  if (config.render_contention == RenderContention::kNone) return;
  if (conditions.bias_unit != model::BiasUnit::kFraction) {
    throw std::invalid_argument("apply_render_contention: the CPU biases are not fractions");
  }
  const double s = render_slowdown(render_utilisation(params, conditions, allocation),
                                   config.render_contention_knee, config.render_contention_slope);
  for (double& rho : conditions.cpu_bias) rho = 1.0 - (1.0 - rho) / s;
}

}  // namespace dtec::world
