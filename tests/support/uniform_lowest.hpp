#pragma once
// The toy policy of docs/extending.md ("uniform-lowest"): the even split of
// both budgets at the lowest resolutions of every level. The tests add it as
// one row of a registry table of their own.
#include <string_view>

#include "dtec/baseline/average_shares.hpp"
#include "dtec/config/config.hpp"
#include "dtec/policy/policy.hpp"

namespace dtec::test {

class UniformLowest final : public policy::Policy {
public:
  explicit UniformLowest(const Config&) {}
  std::string_view name() const override { return "uniform-lowest"; }
  void decide(const policy::DecisionContext& context, model::Allocation& out) override {
    const model::SystemParams& p = context.params();
    baseline::average_shares(p, out);
    for (auto& r : out.resolution) {
      for (int a = 0; a < model::kLevels; ++a) r[a] = p.resolution_lo(a);
    }
  }
};

}  // namespace dtec::test
