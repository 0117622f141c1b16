#pragma once
/// The baseline "Average Allocation" (with attention-based adaptive
/// resolution) of Section IV-C.
#include <string_view>

#include "dtec/config/config.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/policy/policy.hpp"

namespace dtec::baseline {

/// "Average Allocation" with adaptive attention resolution: B_k = B_max/K,
/// f_k = f_max/K, and per user the QoE-maximising resolutions whose
/// twin-predicted latency is at most (1 − margin)·T_th.
class AdaptiveAverage final : public policy::Policy {
public:
  explicit AdaptiveAverage(const BaselineConfig& config) : margin_(config.adaptive_margin) {}
  /// From the run's configuration (its [baseline] section).
  explicit AdaptiveAverage(const Config& config) : AdaptiveAverage(config.baseline) {}
  std::string_view name() const override { return policy::kAvg; }
  void decide(const policy::DecisionContext& context, model::Allocation& out) override;

private:
  double margin_;
};

}  // namespace dtec::baseline
