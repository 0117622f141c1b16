#include "dtec/experiment/round_accumulator.hpp"

#include <cmath>
#include <span>
#include <stdexcept>

namespace dtec::experiment {

RoundAccumulator::RoundAccumulator(const SystemConfig& system, int starvation_slots)
    : deadline_s_(system.deadline_s),
      latencies_s_(static_cast<std::size_t>(system.users) *
                   static_cast<std::size_t>(system.slots_per_round)),
      users_(system.users, starvation_slots) {}

void RoundAccumulator::add(const env::DtecEnv& env, const env::StepInfo& info,
                           std::optional<double> greedy_reward) {
  const int users = env.params().users();
  if (static_cast<std::size_t>(sums_.user_slots + users) > latencies_s_.size()) {
    throw std::logic_error("RoundAccumulator::add: more (user, slot) pairs than it was sized for");
  }
  Sums& s = sums_;
  const double th = env.params().config.hfqoe_th;
  ++s.slots;
  s.reward += info.physical_reward;
  s.greedy_reward += greedy_reward.value_or(info.physical_reward);
  s.twin_reward += info.twin_reward;
  s.desync += info.desync_s;
  s.hfqoe = info.physical_hfqoe;
  s.hf_penalties += info.physical_hfqoe < th ? 1 : 0;
  s.infinite += info.infinite_latencies;
  users_.add(*info.physical, env.deliveries());
  for (int k = 0; k < users; ++k) {
    const model::UserOutcome& p = info.physical->users[k];
    const model::UserOutcome& t = info.twin->users[k];
    latencies_s_[static_cast<std::size_t>(s.user_slots)] = p.t_total_s;
    ++s.user_slots;
    if (std::isfinite(p.t_total_s)) {
      s.latency += p.t_total_s;
      ++s.finite;
    }
    if (std::isfinite(t.t_total_s)) {
      s.twin_latency += t.t_total_s;
      ++s.twin_finite;
    }
    if (p.delivered) {
      ++s.delivered;
      s.delivered_latency += p.t_total_s;
    }
    s.qoe += p.qoe;
    s.qoe_penalties += p.qoe < env.params().config.qoe_th ? 1 : 0;
    // The feedback of the slot just executed is the bias that acted on it.
    s.rate_true += env.world().feedback().rate_bias_fraction[k];
    s.cpu_true += env.world().feedback().cpu_bias_fraction[k];
    s.rate_est += env.twin().rate_bias_estimate(k);
    s.cpu_est += env.twin().cpu_bias_estimate(k);
  }
}

RoundMetrics RoundAccumulator::finish(int round) {
  const Sums& s = sums_;
  RoundMetrics m;
  auto mean = [](double sum, int n) { return n > 0 ? sum / n : 0.0; };
  m.round = round;
  m.reward = mean(s.reward, s.slots);
  m.greedy_reward = mean(s.greedy_reward, s.slots);
  m.latency_ms = 1e3 * mean(s.latency, s.finite);
  m.delivery_rate = mean(s.delivered, s.user_slots);
  m.delivered_latency_ms = delivered_latency_ms(s.delivered_latency, s.delivered, deadline_s_);
  m.p95_latency_ms = p95_latency_ms(
      std::span<double>(latencies_s_.data(), static_cast<std::size_t>(s.user_slots)));
  m.qoe = mean(s.qoe, s.user_slots);
  m.hfqoe = s.hfqoe;
  m.twin_reward = mean(s.twin_reward, s.slots);
  m.desync_ms = 1e3 * mean(s.desync, s.slots);
  m.twin_latency_ms = 1e3 * mean(s.twin_latency, s.twin_finite);
  m.qoe_penalty_rate = mean(s.qoe_penalties, s.user_slots);
  m.hfqoe_penalty_rate = mean(s.hf_penalties, s.slots);
  m.rate_bias_true = mean(s.rate_true, s.user_slots);
  m.rate_bias_est = mean(s.rate_est, s.user_slots);
  m.cpu_bias_true = mean(s.cpu_true, s.user_slots);
  m.cpu_bias_est = mean(s.cpu_est, s.user_slots);
  m.infinite_latencies = s.infinite;
  users_.finish(m);
  sums_ = Sums{};  // the buffer stays: no allocation in the next round
  return m;
}

}  // namespace dtec::experiment
