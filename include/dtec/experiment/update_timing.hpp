#pragma once
/// Timing of one behavioural-model update, the quantity of the paper's
/// Table IV: one full DDPG update (replay sample, target passes, critic and
/// actor updates, soft target updates, priority update) of a CDDPG,
/// PER-CDDPG or FPER-CDDPG agent at the DTEC environment's dimensions for K
/// users, single thread. `dtec bench` and the benchmarks use it; a
/// reproduction report can call table_iv_timings() without the CLI.
#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "dtec/agent/ddpg.hpp"
#include "dtec/config/config.hpp"
#include "dtec/replay/replay_config.hpp"

namespace dtec::experiment {

/// What to time and how often.
struct UpdateTimingOptions {
  std::string profile = "paper";  ///< agent profile ([agent.PROFILE]) whose sizes are timed
  int repetitions = 100;          ///< timed updates per entry (≥ 1); an entry is their median
  int warmup = 20;                ///< untimed updates before them (≥ 0): caches, code, Adam state
  std::uint64_t seed = 1;         ///< networks, replay contents and sampling

  /// Throws InputError unless repetitions ≥ 1 and warmup ≥ 0.
  void validate() const;
};

/// State and action dimensions of env::DtecEnv at K users (14K + 1 and 4K),
/// without building one.
int dtec_state_dim(int users);
int dtec_action_dim(int users);

/// An agent of `kind` for K = `users` whose replay is full (buffer_size
/// transitions of uniform random states and actions in [−1, 1] and rewards
/// around the environment's scale), so that update() trains at once: the
/// steady state of a long run, where PER/FPER trees are at full depth.
/// Replay contents do not change the cost of an update (dense products and
/// tree walks of fixed depth), only the learning, which is not timed here.
std::unique_ptr<agent::DdpgAgent> make_update_ready_agent(const AgentConfig& config,
                                                          replay::ReplayKind kind, int users,
                                                          std::uint64_t seed);

/// Floating-point operations of the matrix products of one update at K =
/// `users` (2 per multiply-add; what `dtec bench --floor` divides by the
/// core's FMA peak), from the layer shapes (actor 14K+1 → hidden^L → 4K,
/// critic 18K+1 → hidden^L → 1) and the batch B: the target actor and target
/// critic forward on s' (skipped when γ = 0), the critic's forward and its
/// backward (every weight gradient, the δ of every layer but the first), the
/// actor's forward, the critic's forward on (s, μ(s)) and its ∂Q/∂a (the δ of
/// every layer but the first, then the first layer's product for the 4K
/// action columns only), the actor's backward (weight gradients, δ of every
/// layer but the first). One critic (td3 = false). The bias adds, Adam and
/// the soft updates (element-wise, memory-bound) are not counted.
double update_flops(const AgentConfig& config, int users);

/// Table IV's rows as measured here:
///   {"update_ms": {"cddpg": x, "per-cddpg": x, "fper-cddpg": x},   // K = 4
///    "fper_cddpg_update_ms_by_users": {"2": x, "4": x, "8": x, "16": x},
///    "settings": {...}}   // profile, batch, hidden layers, repetitions, threads
/// each x the median of options.repetitions timed updates, one thread. The
/// first object is at K = 4 (the paper's table), whatever
/// config.system.users says: the configuration gives the profile's network
/// sizes and hyper-parameters, the user counts are the table's. The FPER
/// entry at K = 4 is one measurement, reported in both objects. The entries
/// are timed in turns of 10 updates each (settings.interleaved_block), so
/// that a busy spell of a shared machine falls on all of them alike.
nlohmann::json table_iv_timings(const Config& config, const UpdateTimingOptions& options);

}  // namespace dtec::experiment
