#include "dtec/experiment/update_timing.hpp"
#include "dtec/reproduce/reproduce.hpp"

namespace dtec::reproduce {

nlohmann::json measure_table_iv(const Plan& plan) {
  experiment::UpdateTimingOptions options;
  options.profile = plan.profile.agent_profile;
  options.repetitions = plan.profile.timing_repetitions;
  options.warmup = std::max(5, plan.profile.timing_repetitions / 5);
  options.validate();
  return experiment::table_iv_timings(plan.profile.config, options);
}

}  // namespace dtec::reproduce
