#include "dtec/experiment/update_timing.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/experiment/table_iv.hpp"
#include "dtec/registry/registry.hpp"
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
  // The data has a stream of its own, apart from the agent's (kPolicy for
  // the networks, kAgent for exploration, kReplay for sampling) and from
  // the gaze synthesis that a run with this seed would use.
  Rng rng = make_rng(seed, RngStream::kSyntheticTransitions);
  std::vector<float> s(static_cast<std::size_t>(s_dim)), a(static_cast<std::size_t>(a_dim)),
      s2(static_cast<std::size_t>(s_dim));
  auto fill = [&rng](std::vector<float>& v) {
    for (float& x : v) x = static_cast<float>(rng.uniform(-1.0, 1.0));
  };
  fill(s);
  for (int i = 0; i < config.replay.capacity; ++i) {
    fill(a);
    fill(s2);
    agent->store(s, a, rng.uniform(40.0, 56.0), s2, false);
    std::swap(s, s2);
  }
  return agent;
}

double update_flops(const AgentConfig& config, int users) {
  const double s = dtec_state_dim(users), a = dtec_action_dim(users);
  const double h = config.ddpg.hidden_units, b = config.ddpg.batch_size;
  const int hidden = config.ddpg.hidden_layers;
  // Multiply-adds of one sample through each layer, summed over the layers.
  const auto net = [&](double in, double out) {
    return hidden < 1 ? in * out : in * h + (hidden - 1) * h * h + h * out;
  };
  const double actor = net(s, a), critic = net(s + a, 1.0);
  const double actor_first = hidden < 1 ? s * a : s * h;
  const double critic_first = hidden < 1 ? (s + a) : (s + a) * h;
  const double action_cols = hidden < 1 ? a : a * h;  // ∂Q/∂a's first-layer product
  double macs = 0.0;
  if (config.ddpg.gamma != 0.0) macs += actor + critic;   // targets on s'
  macs += critic + critic + (critic - critic_first);      // critic forward, backward
  macs += actor + critic + (critic - critic_first) + action_cols;  // μ(s), Q(s, μ(s)), ∂Q/∂a
  macs += actor + (actor - actor_first);                  // actor backward
  return 2.0 * b * macs;
}

namespace {

/// Wall time of one update in milliseconds.
double timed_update_ms(agent::DdpgAgent& agent) {
  const auto start = std::chrono::steady_clock::now();
  const agent::UpdateStats u = agent.update();
  const auto stop = std::chrono::steady_clock::now();
  if (!u.updated) throw std::logic_error("update timing: the agent did not train");
  return std::chrono::duration<double, std::milli>(stop - start).count();
}

double median(std::vector<double> ms) {  // by value: nth_element reorders
  const auto mid = ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2);
  std::nth_element(ms.begin(), mid, ms.end());
  if (ms.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(ms.begin(), mid));
}

/// Updates timed in a row before the next entry's turn (table_iv_timings).
constexpr int kBlock = 10;

}  // namespace

nlohmann::json table_iv_timings(const Config& config, const UpdateTimingOptions& options) {
  options.validate();
  const AgentConfig& agent = config.agent.profile(options.profile);
  using replay::ReplayKind;
  // The six entries take turns, kBlock updates each, until each has
  // `repetitions`: a busy spell of the machine then falls on all of them
  // alike instead of on whichever entry was running, which keeps the ratios
  // between entries (PER vs uniform, K = 16 vs 2) meaningful on a shared
  // machine. Within a block the agent's data stays in cache as in a run.
  struct Entry {
    ReplayKind kind;
    int users;
    std::unique_ptr<agent::DdpgAgent> agent;
    std::vector<double> ms;
  };
  std::vector<Entry> entries;
  for (const TableIvRow& row : kTableIv) {
    // Table IV is the built-in learners' (its rows name them).
    const ReplayKind kind = registry::builtin().at(row.algorithm).replay.value();
    entries.push_back({kind, row.users,
                       make_update_ready_agent(agent, kind, row.users, options.seed), {}});
    entries.back().ms.reserve(static_cast<std::size_t>(options.repetitions));
  }
  for (Entry& e : entries) {
    for (int i = 0; i < options.warmup; ++i) e.agent->update();
  }
  for (int done = 0; done < options.repetitions; done += kBlock) {
    const int block = std::min(kBlock, options.repetitions - done);
    for (Entry& e : entries) {
      for (int i = 0; i < block; ++i) e.ms.push_back(timed_update_ms(*e.agent));
    }
  }
  // The layout measured_ms() reads: every algorithm at K = 4, FPER-CDDPG at
  // every K (its K = 4 entry in both).
  nlohmann::json out;
  out["update_ms"] = nlohmann::json::object();
  nlohmann::json by_users = nlohmann::json::object();
  for (std::size_t i = 0; i < kTableIv.size(); ++i) {
    const TableIvRow& row = kTableIv[i];
    const double ms = median(entries[i].ms);
    if (row.users == kTableIvUsers) out["update_ms"][row.algorithm] = ms;
    if (std::string_view(row.algorithm) == policy::kFperCddpg) {
      by_users[std::to_string(row.users)] = ms;
    }
  }
  out["fper_cddpg_update_ms_by_users"] = by_users;
  out["settings"] = {
      {"profile", options.profile},
      {"users", kTableIvUsers},
      {"batch_size", agent.ddpg.batch_size},
      {"hidden_layers", agent.ddpg.hidden_layers},
      {"hidden_units", agent.ddpg.hidden_units},
      {"buffer_size", agent.replay.capacity},
      {"repetitions", options.repetitions},
      {"warmup", options.warmup},
      {"threads", 1},
      {"statistic", "median"},
      {"interleaved_block", kBlock},
  };
  return out;
}

}  // namespace dtec::experiment
