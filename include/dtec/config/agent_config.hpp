#pragma once
/// One agent profile's configuration, split by the component that reads
/// each part: the DDPG agent, its replay buffer, and the learner that
/// drives the agent through a run. The keys of the TOML file keep the
/// Stable-Baselines3 and PER names (alpha, beta, epsilon, buffer_size,
/// gradient_steps); fields are named for what they are, so that PER's
/// exponents cannot be taken for Adam's β₁, β₂. The section description in
/// src/config maps key to field, once (docs/learning.md lists both).
#include <array>
#include <string>
#include <string_view>
#include <utility>

namespace dtec {

/// The DDPG agent's hyper-parameters (Table II's algorithm parameters for
/// profile "paper"; the paper's symbols in the comments).
struct DdpgConfig {
  double gamma = 0.99;                  ///< γ, discount
  double tau = 0.01;                    ///< ς, Polyak coefficient of the target nets
  double actor_learning_rate = 1e-7;    ///< ϱ_χ
  double critic_learning_rate = 2e-4;   ///< ϱ_Q
  int hidden_layers = 3;                ///< L_ac − 2 = L_cr − 2
  int hidden_units = 256;               ///< n_{ac,l} = n_{cr,l}
  int batch_size = 64;                  ///< B
  /// Transitions stored before the first update; the agent acts uniformly
  /// at random until then.
  int learning_starts = 1000;
  double noise_std_start = 0.2;         ///< Gaussian action noise σ at slot 0
  double noise_std_end = 0.05;          ///< σ after the decay
  int noise_decay_slots = 100000;       ///< linear decay of σ over this many slots
  double reward_scale = 1.0;            ///< the critic learns (r − reward_offset)·reward_scale
  double reward_offset = 0.0;
  double max_grad_norm = 0.0;           ///< 0: no clipping
  /// TD3's pessimism (Fujimoto et al. 2018) as an option: two critics and
  /// the smaller of their targets, a delayed actor, a smoothed target
  /// action (docs/learning.md, "TD3").
  bool td3 = false;
  int policy_delay = 2;                 ///< actor (and its target) updated every this many updates
  double target_policy_noise = 0.2;     ///< σ of the target action's Gaussian smoothing
  double target_noise_clip = 0.5;       ///< the smoothing noise clipped to ±this
};

/// The replay buffer's parameters (Table II). agent::replay_config() adds
/// the replay kind that the algorithm picks; the config module knows
/// nothing of the replay module.
struct ReplayBufferConfig {
  int capacity = 10000;                 ///< 𝓜, transitions kept (key buffer_size)
  double priority_exponent = 0.9;       ///< β1, degree of prioritisation (key alpha, PER's α)
  double importance_exponent = 0.8;     ///< β2, importance-sampling correction (key beta, PER's β)
  double priority_epsilon = 1e-3;       ///< ε2 of eq. (priority) (key epsilon)
  double freshness_epsilon = 1e-3;      ///< ε3 of eq. (freshnessPER)
  double mu = 0.95;                     ///< μ, freshness discount of eq. (freshnessPER)
  bool stratified = true;               ///< stratified proportional sampling
};

/// Reward the critic learns from: the DT environment's (Algorithm 1), the
/// measured outcome's, or the DT environment's expected over the fading
/// (docs/learning.md, "Reward source").
/// kTwinHindsight: kTwinExpected, labelled at the round's end on the bias
/// estimates that the round's own feedback gives (docs/learning.md,
/// "Hindsight labels").
enum class RewardSource { kTwin, kPhysical, kTwinExpected, kTwinHindsight };

/// What the learner subtracts from each reward before the critic sees it
/// (docs/learning.md, "Reward baseline").
/// - kNone: nothing (the paper).
/// - kDtOpt: the twin's expected reward (oracle::ExpectedReward) of dt-opt's
///   planned allocation on the same twin view: a function of the slot's
///   state only, so with γ = 0 it moves no argmax, and it removes from the
///   critic's targets the part of the reward that no action changes.
/// - kDtOptMeasured: eq. (13) of that same planned allocation on the view
///   with the slot's measured channel gains and rate biases (its feedback):
///   a control variate for a physical reward. It depends on the state and
///   on the slot's fading, never on the action, so with γ = 0 it moves no
///   argmax either, and it cancels most of the fading's noise.
enum class RewardBaseline { kNone, kDtOpt, kDtOptMeasured };

/// What the learner's networks see (docs/learning.md, "State features").
/// - kTwin: eq. (12), the twin's state (the paper).
/// - kFeedback: eq. (12) and, per user, features of the physical feedback
///   of the last slots: the measured channel gain (the last one and two
///   moving averages of its log), the measured rate bias against the twin's
///   estimate, and the slots since the user's last delivered FoV.
enum class StateFeatures { kTwin, kFeedback };

/// What the actor's output means (docs/learning.md, "Action spaces").
/// - kDirect: the paper's 4K values, resolutions and share weights.
/// - kGuided: one miss risk per user; the DT controller's solver turns the
///   risks into the allocation on the twin's view of the slot.
/// - kResidual: a correction, in the 4K values' units, to dt-opt's
///   allocation written as 4K values.
enum class ActionSpace { kDirect, kGuided, kResidual };

/// What a learner executes each slot (docs/learning.md, "Deployment gate").
/// - kLearner: its own action, always (the paper).
/// - kGated: its own action or dt-opt's plan, whichever the gate's paired
///   test of their measured outcomes over the last rounds holds better: dt-opt's
///   plan until the learner's is better with 95% confidence, and again once
///   its mean advantage falls to 0. A share of the slots always executes the
///   other one, so both stay measured; the slots that execute dt-opt's plan
///   teach the critic the learner's own action, priced at the measured gains.
enum class Deployment { kLearner, kGated };

/// Which channel belief the learner's view of a slot holds (its plan, its
/// guided or residual mapping, the labels' and the gate's dt-opt plan:
/// docs/learning.md, "The learner's own channel belief").
/// - kTwin: the DTEC twin's ([twin] channel_estimator; the paper's Exp(1)).
/// - kLast, kEwma, kFitted, kScored: the learner's own estimate of that
///   kind (twin::ChannelEstimate), from the measured gains of the slots it
///   decided, with [twin]'s channel_ewma_weight and channel_window_slots.
enum class ChannelBelief { kTwin, kLast, kEwma, kFitted, kScored };

/// How a learner drives its agent through a run.
struct LearnerConfig {
  RewardSource reward_source = RewardSource::kTwin;
  RewardBaseline reward_baseline = RewardBaseline::kNone;
  StateFeatures state_features = StateFeatures::kTwin;
  ActionSpace action_space = ActionSpace::kDirect;
  /// kGuided: the actor's [−1, 1] maps log-linearly onto these miss risks.
  std::array<double, 2> guided_miss_risk_range = {1e-4, 0.09};
  /// Gradient updates per slot (Stable-Baselines3's gradient_steps; the key
  /// was train_freq before).
  int gradient_steps = 1;
  int offline_rounds = 1000;            ///< offline DDPG: rounds of twin data it trains on
  Deployment deployment = Deployment::kLearner;
  /// kGated: the share of slots that executes the plan the gate did not pick.
  double gate_probe_share = 0.1;
  /// kGated: the rounds whose paired differences the gate tests.
  int gate_window_rounds = 20;
  /// kGated, if above 0: while the measured hfQoE history is under
  /// system.hfqoe_th plus this, dt-opt's own decision executes (the gate's
  /// paired test cannot see the constraint: its penalty falls on both plans'
  /// slots alike). 0: no guard (docs/learning.md: why it is off).
  double gate_hfqoe_margin = 0;
  ChannelBelief channel_belief = ChannelBelief::kTwin;
};

/// One agent profile: its three parts.
struct AgentConfig {
  DdpgConfig ddpg;
  ReplayBufferConfig replay;
  LearnerConfig learner;
};

/// The agent profiles' names, as a run's --profile and the configuration
/// spell them: the paper's Table II, the one that learns on the twin's
/// reward, and the one that learns from the world's feedback.
inline constexpr std::array<std::string_view, 4> kAgentProfileNames = {"paper", "tuned", "feedback",
                                                                       "gated"};
/// "paper, tuned, feedback or gated", for messages.
std::string agent_profile_names_text();

/// The agent section: the profiles and which one a run uses by default.
struct AgentProfiles {
  std::string default_profile = "tuned";  ///< one of kAgentProfileNames
  AgentConfig paper;
  AgentConfig tuned;
  /// tuned, learning from the physical outcome against dt-opt's at the
  /// measured gains, with the feedback state features (docs/learning.md,
  /// "Learning from the world's feedback").
  AgentConfig feedback;
  /// feedback behind the deployment gate: it executes dt-opt's plan until
  /// its own is measured to be better (docs/learning.md, "Deployment gate").
  AgentConfig gated;
  /// The profile called `name`; InputError for another name.
  const AgentConfig& profile(std::string_view name) const;
  AgentConfig& profile(std::string_view name) {
    return const_cast<AgentConfig&>(std::as_const(*this).profile(name));
  }
};

/// The word the configuration spells a choice with.
std::string_view to_string(RewardSource source);
std::string_view to_string(ActionSpace space);

}  // namespace dtec
