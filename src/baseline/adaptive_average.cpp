#include "dtec/baseline/adaptive_average.hpp"

#include "dtec/baseline/average_shares.hpp"

namespace dtec::baseline {

void AdaptiveAverage::decide(const policy::DecisionContext& context, model::Allocation& out) {
  const model::SystemParams& p = context.params();
  average_shares(p, out);
  const twin::DigitalTwin& twin = context.twin();
  const double budget = (1.0 - margin_) * p.config.deadline_s;
  for (int k = 0; k < p.users(); ++k) {
    out.resolution[k] = model::max_qoe_resolutions(
        p, twin.tiles(context.slot(), k), twin.expected_rate_bps(k, out.bandwidth_hz[k]),
        twin.expected_cpu_hz(k, out.cpu_hz[k]), budget);
  }
}

}  // namespace dtec::baseline
