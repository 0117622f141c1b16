#include "dtec/baseline/average_shares.hpp"

namespace dtec::baseline {

void average_shares(const model::SystemParams& p, model::Allocation& out) {
  const int users = p.users();
  for (int k = 0; k < users; ++k) {
    out.bandwidth_hz[k] = p.config.bandwidth_budget_hz() / users;
    out.cpu_hz[k] = p.config.cpu_budget_hz() / users;
  }
}

}  // namespace dtec::baseline
