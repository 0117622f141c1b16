#include "dtec/baseline/policy.hpp"

namespace dtec::baseline {

env::StepResult Policy::step(env::DtecEnv& env) {
  if (allocation_.users() != env.params().users()) allocation_.resize(env.params().users());
  decide(env, allocation_);
  return env.step_allocation(allocation_);
}

void Policy::prepare(const Config&, std::shared_ptr<const gaze::AttentionTrace>, std::uint64_t) {}
void Policy::save(std::ostream&) const {}
void Policy::load(std::istream&) {}

void average_shares(const model::SystemParams& p, model::Allocation& out) {
  const int users = p.users();
  for (int k = 0; k < users; ++k) {
    out.bandwidth_hz[k] = p.config.bandwidth_max_hz / users;
    out.cpu_hz[k] = p.config.cpu_max_hz / users;
  }
}

void TwoKAverage::decide(const env::DtecEnv& env, model::Allocation& out) {
  average_shares(env.params(), out);
  for (auto& r : out.resolution) r = {resolution_, resolution_, resolution_};
}

void AdaptiveAverage::decide(const env::DtecEnv& env, model::Allocation& out) {
  const model::SystemParams& p = env.params();
  average_shares(p, out);
  const twin::DigitalTwin& twin = env.twin();
  const double budget = (1.0 - margin_) * p.config.deadline_s;
  for (int k = 0; k < p.users(); ++k) {
    out.resolution[k] = model::max_qoe_resolutions(
        p, twin.tiles(env.slot(), k), twin.expected_rate_bps(k, out.bandwidth_hz[k]),
        twin.expected_cpu_hz(k, out.cpu_hz[k]), budget);
  }
}

std::unique_ptr<Policy> make_baseline(std::string_view name, const Config& config) {
  if (name == "avg2k") return std::make_unique<TwoKAverage>(config.baseline);
  if (name == "avg") return std::make_unique<AdaptiveAverage>(config.baseline);
  return nullptr;
}

}  // namespace dtec::baseline
