#include "dtec/experiment/round_accumulator.hpp"

#include <cmath>

namespace dtec::experiment {

void RoundAccumulator::add(const env::DtecEnv& env, const env::StepInfo& info,
                           std::optional<double> greedy_reward) {
  const int users = env.params().users();
  const double th = env.params().config.hfqoe_th;
  ++slots_;
  reward_ += info.physical_reward;
  greedy_reward_ += greedy_reward.value_or(info.physical_reward);
  twin_reward_ += info.twin_reward;
  desync_ += info.desync_s;
  hfqoe_ = info.physical_hfqoe;
  hf_penalties_ += info.physical_hfqoe < th ? 1 : 0;
  infinite_ += info.infinite_latencies;
  for (int k = 0; k < users; ++k) {
    const model::UserOutcome& p = info.physical->users[k];
    const model::UserOutcome& t = info.twin->users[k];
    ++user_slots_;
    if (std::isfinite(p.t_total_s)) {
      latency_ += p.t_total_s;
      ++finite_;
    }
    if (std::isfinite(t.t_total_s)) {
      twin_latency_ += t.t_total_s;
      ++twin_finite_;
    }
    delivered_ += p.delivered ? 1 : 0;
    qoe_ += p.qoe;
    qoe_penalties_ += p.qoe < env.params().config.qoe_th ? 1 : 0;
    // The feedback of the slot just executed is the bias that acted on it.
    rate_true_ += env.world().feedback().rate_bias_fraction[k];
    cpu_true_ += env.world().feedback().cpu_bias_fraction[k];
    rate_est_ += env.twin().rate_bias_estimate(k);
    cpu_est_ += env.twin().cpu_bias_estimate(k);
  }
}

RoundMetrics RoundAccumulator::finish(int round) {
  RoundMetrics m;
  auto mean = [](double sum, int n) { return n > 0 ? sum / n : 0.0; };
  m.round = round;
  m.reward = mean(reward_, slots_);
  m.greedy_reward = mean(greedy_reward_, slots_);
  m.latency_ms = 1e3 * mean(latency_, finite_);
  m.delivery_rate = mean(delivered_, user_slots_);
  m.qoe = mean(qoe_, user_slots_);
  m.hfqoe = hfqoe_;
  m.twin_reward = mean(twin_reward_, slots_);
  m.desync_ms = 1e3 * mean(desync_, slots_);
  m.twin_latency_ms = 1e3 * mean(twin_latency_, twin_finite_);
  m.qoe_penalty_rate = mean(qoe_penalties_, user_slots_);
  m.hfqoe_penalty_rate = mean(hf_penalties_, slots_);
  m.rate_bias_true = mean(rate_true_, user_slots_);
  m.rate_bias_est = mean(rate_est_, user_slots_);
  m.cpu_bias_true = mean(cpu_true_, user_slots_);
  m.cpu_bias_est = mean(cpu_est_, user_slots_);
  m.infinite_latencies = infinite_;
  *this = RoundAccumulator{};
  return m;
}

}  // namespace dtec::experiment
