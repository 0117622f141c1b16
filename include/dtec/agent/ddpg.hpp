#pragma once
/// DDPG (Lillicrap et al.) with a swappable replay: uniform (CDDPG), PER
/// (PER-CDDPG) or FPER (FPER-CDDPG), as in Algorithm 1 of the paper. Generic:
/// it sees float vectors (normalised states, actions in [−1, 1]) and scalar
/// rewards, and knows nothing of the system it controls.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "dtec/config/agent_config.hpp"
#include "dtec/nn/adam.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/nn/mlp_gradients.hpp"
#include "dtec/nn/mlp_workspace.hpp"
#include "dtec/replay/replay_buffer.hpp"
#include "dtec/replay/sample_batch.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::agent {

/// What one gradient update measured.
struct UpdateStats {
  bool updated = false;      ///< false before learning_starts transitions
  double critic_loss = 0;    ///< eq. (criticloss) with importance weights, scaled reward units
  double actor_q = 0;        ///< mean Q(s, μ(s)) over the batch (0: TD3's actor did not step)
  double mean_abs_td = 0;    ///< mean |δ| (eq. TDerror)
};

/// Thrown when a loss, gradient, weight, priority, reward or action becomes
/// non-finite: the first one stops training, rather than training on NaN.
class DivergenceError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Every scratch buffer of one update, allocated once (RLtools style).
struct TrainingBuffers {
  replay::SampleBatch batch;
  Eigen::MatrixXf critic_input;       ///< [s'; μ'(s')], then [s; a], then [s; μ(s)]
  Eigen::MatrixXf target;             ///< y, 1 × B
  Eigen::MatrixXf d_q;                ///< ∂loss/∂Q, 1 × B
  Eigen::MatrixXf d_policy_action;    ///< ∂(−Q)/∂a at a = μ(s), A × B
  Eigen::MatrixXf next_action;        ///< μ'(s') (smoothed, TD3), A × B
  std::vector<float> td_error;        ///< δ per sample
  /// The passes of the actor and its target, of the critic and its target.
  nn::MlpWorkspace actor_ws, critic_ws;
  nn::MlpWorkspace act_ws;            ///< batch 1, action selection
  nn::MlpGradients actor_grads, critic_grads;
  Eigen::VectorXf act_out;
  TrainingBuffers(const nn::Mlp& actor, const nn::Mlp& critic, int batch, int state_dim,
                  int action_dim);
};

/// How the actor begins: what a user of the agent derives from what its
/// actions mean (learner::ActionMapping::actor_start), not configuration.
struct ActorStart {
  /// Half-width of the actor's last-layer init (0: the actor starts at μ = 0).
  double final_layer_bound = 3e-3;
  /// Warm-up acts uniformly at random; otherwise with μ(s) plus the noise.
  bool uniform_warmup = true;
};

class DdpgAgent {
public:
  /// Networks initialised from `seed`, replay configured by `buffer`.
  DdpgAgent(const DdpgConfig& config, const replay::ReplayConfig& buffer, int state_dim,
            int action_dim, std::uint64_t seed, ActorStart start = {});
  /// The DDPG and replay parts of a profile, with a replay of kind `kind`.
  DdpgAgent(const AgentConfig& profile, replay::ReplayKind kind, int state_dim, int action_dim,
            std::uint64_t seed, ActorStart start = {});

  /// Bytes an agent of this configuration allocates, estimated without
  /// allocating: the replay buffer exactly, the networks with their targets,
  /// Adam moments and gradients, and the mini-batch workspaces.
  static std::size_t bytes_for(const DdpgConfig& config, const replay::ReplayConfig& buffer,
                               int state_dim, int action_dim);
  /// The same for the DDPG and replay parts of a profile.
  static std::size_t bytes_for(const AgentConfig& profile, replay::ReplayKind kind, int state_dim,
                               int action_dim);

  /// μ(s), the deterministic policy, into `action`.
  void act(std::span<const float> state, std::span<float> action);
  /// The same with `actor`, a copy of actor() that another thread published
  /// while this agent trains (learning on a thread of its own: the learner
  /// module's AsyncLearning). Uses only the acting workspace, which update()
  /// never touches.
  void act_with(const nn::Mlp& actor, std::span<const float> state, std::span<float> action);

  /// The action to execute while learning: uniform random before
  /// learning_starts transitions (unless the ActorStart said otherwise),
  /// then μ(s) + N(0, σ(t)²) clipped to [−1, 1],
  /// σ decaying linearly from noise_std_start to noise_std_end.
  void explore(std::span<const float> state, std::span<float> action);
  /// The same with `actor` (see act_with), warming up while fewer than
  /// learning_starts of the `stored` transitions are in the replay (the
  /// replay itself belongs to the training thread then).
  void explore_with(const nn::Mlp& actor, std::size_t stored, std::span<const float> state,
                    std::span<float> action);

  /// Stores one transition (Algorithm 1, line 10). `terminated` only for a
  /// true terminal state: a round's end is a truncation and bootstraps.
  void store(std::span<const float> state, std::span<const float> action, double reward,
             std::span<const float> next_state, bool terminated);

  /// One gradient update of critic and actor with soft target updates and
  /// priority updates (Algorithm 1, lines 12–22). Allocates nothing. With
  /// config.td3: both critics regress to r + γ·min(Q1', Q2') at a smoothed
  /// target action, the priorities follow critic 1's δ, and the actor (and
  /// its target) steps on Q1 every policy_delay-th update.
  UpdateStats update();

  /// DivergenceError unless every gradient, weight (networks and targets),
  /// Adam moment and replay priority is finite. A pass over all parameters,
  /// so the trainer calls it once per round (before the round's checkpoint)
  /// rather than per update; update() and act() check their scalars.
  void check_finite() const;

  /// σ of the exploration noise at the current step.
  double noise_std() const;
  std::uint64_t steps() const { return steps_; }     ///< explore() calls
  std::uint64_t updates() const { return updates_; }  ///< update() calls that trained
  const replay::ReplayBuffer& replay() const { return replay_; }
  const nn::Mlp& actor() const { return actor_; }
  const nn::Mlp& critic() const { return critic_; }
  const DdpgConfig& config() const { return config_; }

  /// Full state (networks, targets, Adam moments, replay with priorities and
  /// counters, RNG, counters), for checkpoints. load() throws
  /// std::runtime_error for a stream that is not such a state, including
  /// one holding a non-finite weight or moment.
  void save(std::ostream& out) const;
  void load(std::istream& in);

  /// That state as checkpoint fields (util/archive.hpp), for save() and
  /// load(). `Self` is DdpgAgent or const DdpgAgent.
  template <class A, class Self>
  static void visit_state(A& archive, Self& self);

private:
  /// What a DivergenceError says when `seen_as` ("the critic loss at update
  /// 7") is not finite: the first non-finite gradient, moment, weight or
  /// priority, which is where the divergence began.
  std::string diagnose(const std::string& seen_as) const;
  /// The first non-finite gradient, moment, weight or priority in update
  /// order (nullptr: all finite). Allocates nothing.
  const char* non_finite_origin() const;

  /// TD3's second critic with its target and optimiser.
  struct SecondCritic {
    nn::Mlp net, target;
    nn::Adam opt;
    SecondCritic(const nn::Mlp& initialised, const nn::AdamConfig& adam)
        : net(initialised), target(initialised), opt(initialised, adam) {}
  };

  /// The target of each sample into buf_.target (eq. targetvalue, or TD3's).
  void compute_targets(const replay::SampleBatch& batch);
  /// One critic's weighted regression to buf_.target: δ into `td` (if not
  /// null), the step and its target's soft update. Returns the loss.
  double critic_step(nn::Mlp& critic, nn::Mlp& target, nn::Adam& opt, float* td);

  DdpgConfig config_;
  bool uniform_warmup_;
  int state_dim_, action_dim_;
  nn::Mlp actor_, critic_, target_actor_, target_critic_;
  nn::Adam actor_opt_, critic_opt_;
  std::optional<SecondCritic> critic2_;  ///< config.td3 only
  replay::ReplayBuffer replay_;
  // Two streams, so that the replay's sampling (uniform or prioritised, and
  // how many draws a batch takes) never shifts the exploration noise: CDDPG,
  // PER- and FPER-CDDPG of one seed explore with the same draws.
  Rng exploration_rng_;  ///< warm-up actions and Gaussian noise (RngStream::kAgent)
  Rng replay_rng_;       ///< mini-batch sampling (RngStream::kReplay)
  TrainingBuffers buf_;
  std::uint64_t steps_ = 0, updates_ = 0;
};

/// Layer sizes {in, hidden…, out}.
std::vector<Eigen::Index> layer_sizes(int in, int out, const DdpgConfig& c);

/// The replay configuration of a profile's replay part for a replay kind:
/// the one place where the configuration's replay keys meet the replay
/// module (no annealing of β2: the paper keeps it constant).
replay::ReplayConfig replay_config(const ReplayBufferConfig& c, replay::ReplayKind kind);

}  // namespace dtec::agent
