#pragma once
/// The baseline "2K Resolution with Average Allocation" of Section IV-C.
#include <string_view>

#include "dtec/config/config.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/policy/policy.hpp"

namespace dtec::baseline {

/// "2K Resolution with Average Allocation": r = 4/9 (2560×1440 of 4K) at
/// every attention level, B_k = B_max/K, f_k = f_max/K.
class TwoKAverage final : public policy::Policy {
public:
  explicit TwoKAverage(const BaselineConfig& config) : resolution_(config.twok_resolution) {}
  /// From the run's configuration (its [baseline] section).
  explicit TwoKAverage(const Config& config) : TwoKAverage(config.baseline) {}
  std::string_view name() const override { return policy::kAvg2k; }
  void decide(const policy::DecisionContext& context, model::Allocation& out) override;

private:
  double resolution_;
};

}  // namespace dtec::baseline
