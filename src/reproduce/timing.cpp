#include "dtec/experiment/update_timing.hpp"
#include "dtec/reproduce/reproduce.hpp"

namespace dtec::reproduce {

nlohmann::json measure_table_iv(const Plan& plan) {
  experiment::UpdateTimingOptions options;
  // The paper's update (γ > 0: target passes included), whatever profile
  // the runs use, so that the rows compare with its Table IV.
  options.profile = "paper";
  options.repetitions = plan.profile.timing_repetitions;
  options.warmup = std::max(5, plan.profile.timing_repetitions / 5);
  options.validate();
  return experiment::table_iv_timings(plan.profile.config, options);
}

}  // namespace dtec::reproduce
