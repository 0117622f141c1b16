#include "dtec/experiment/update_timing.hpp"

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "dtec/util/error.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::experiment {

void UpdateTimingOptions::validate() const {
  if (repetitions < 1) {
    throw InputError("update timing: repetitions must be >= 1, got " + std::to_string(repetitions));
  }
  if (warmup < 0) throw InputError("update timing: warmup must be >= 0, got " + std::to_string(warmup));
}

// Must agree with env::DtecEnv (kFeaturesPerUser · K + 1 state features, four
// action components per user); tests/experiment checks it against an env.
int dtec_state_dim(int users) { return 14 * users + 1; }
int dtec_action_dim(int users) { return 4 * users; }

std::unique_ptr<agent::DdpgAgent> make_update_ready_agent(const AgentConfig& config,
                                                          replay::ReplayKind kind, int users,
                                                          std::uint64_t seed) {
  const int s_dim = dtec_state_dim(users), a_dim = dtec_action_dim(users);
  auto agent = std::make_unique<agent::DdpgAgent>(config, kind, s_dim, a_dim, seed);
  // The data stream is separate from the agent's own streams (kPolicy for
  // the networks, kAgent for exploration and sampling).
  Rng rng = make_rng(seed, RngStream::kGazeSynthesis);
  std::vector<float> s(static_cast<std::size_t>(s_dim)), a(static_cast<std::size_t>(a_dim)),
      s2(static_cast<std::size_t>(s_dim));
  auto fill = [&rng](std::vector<float>& v) {
    for (float& x : v) x = static_cast<float>(rng.uniform(-1.0, 1.0));
  };
  fill(s);
  for (int i = 0; i < config.buffer_size; ++i) {
    fill(a);
    fill(s2);
    agent->store(s, a, rng.uniform(40.0, 56.0), s2, false);
    std::swap(s, s2);
  }
  return agent;
}

double median_update_ms(const AgentConfig& config, replay::ReplayKind kind, int users,
                        const UpdateTimingOptions& options) {
  options.validate();
  const auto agent = make_update_ready_agent(config, kind, users, options.seed);
  for (int i = 0; i < options.warmup; ++i) agent->update();
  std::vector<double> ms(static_cast<std::size_t>(options.repetitions));
  for (double& t : ms) {
    const auto start = std::chrono::steady_clock::now();
    const agent::UpdateStats u = agent->update();
    const auto stop = std::chrono::steady_clock::now();
    if (!u.updated) throw std::logic_error("median_update_ms: the agent did not train");
    t = std::chrono::duration<double, std::milli>(stop - start).count();
  }
  const auto mid = ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2);
  std::nth_element(ms.begin(), mid, ms.end());
  if (ms.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(ms.begin(), mid));
}

nlohmann::json table_iv_timings(const Config& config, const UpdateTimingOptions& options) {
  options.validate();
  const AgentConfig& agent = config.agent.profile(options.profile);
  using replay::ReplayKind;
  const double fper4 = median_update_ms(agent, ReplayKind::kFreshness, 4, options);
  nlohmann::json out;
  out["update_ms"] = {
      {"cddpg", median_update_ms(agent, ReplayKind::kUniform, 4, options)},
      {"per-cddpg", median_update_ms(agent, ReplayKind::kPrioritized, 4, options)},
      {"fper-cddpg", fper4},
  };
  nlohmann::json by_users = nlohmann::json::object();
  for (const int k : {2, 4, 8, 16}) {
    by_users[std::to_string(k)] =
        k == 4 ? fper4 : median_update_ms(agent, ReplayKind::kFreshness, k, options);
  }
  out["fper_cddpg_update_ms_by_users"] = by_users;
  out["settings"] = {
      {"profile", options.profile},
      {"users", 4},
      {"batch_size", agent.batch_size},
      {"hidden_layers", agent.hidden_layers},
      {"hidden_units", agent.hidden_units},
      {"buffer_size", agent.buffer_size},
      {"repetitions", options.repetitions},
      {"warmup", options.warmup},
      {"threads", 1},
      {"statistic", "median"},
  };
  return out;
}

}  // namespace dtec::experiment
