#include "dtec/experiment/learner.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "dtec/util/binary_io.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
replay::ReplayKind replay_of(LearnerKind k) {
  switch (k) {
    case LearnerKind::kPerCddpg: return replay::ReplayKind::kPrioritized;
    case LearnerKind::kFperCddpg: return replay::ReplayKind::kFreshness;
    default: return replay::ReplayKind::kUniform;
  }
}

std::optional<LearnerKind> learner_kind(std::string_view name) {
  if (name == "cddpg") return LearnerKind::kCddpg;
  if (name == "per-cddpg") return LearnerKind::kPerCddpg;
  if (name == "fper-cddpg") return LearnerKind::kFperCddpg;
  if (name == "ddpg") return LearnerKind::kOfflineDdpg;
  return std::nullopt;
}

LearnerPolicy::LearnerPolicy(LearnerKind kind, const AgentConfig& config, int state_dim,
                             int action_dim, std::uint64_t seed)
    : kind_(kind),
      learner_(config.learner),
      agent_(config, replay_of(kind), state_dim, action_dim, seed),
      state_(static_cast<std::size_t>(state_dim)),
      action_(static_cast<std::size_t>(action_dim)) {}

std::string_view LearnerPolicy::name() const {
  switch (kind_) {
    case LearnerKind::kCddpg: return "cddpg";
    case LearnerKind::kPerCddpg: return "per-cddpg";
    case LearnerKind::kFperCddpg: return "fper-cddpg";
    case LearnerKind::kOfflineDdpg: return "ddpg";
  }
  return "?";
}

void LearnerPolicy::decide(const env::DtecEnv& env, model::Allocation& out) {
  const auto obs = env.observation();
  std::copy(obs.begin(), obs.end(), state_.begin());
  agent_.act(state_, action_);
  env.map_action(action_, out);
}

env::StepResult LearnerPolicy::learn_step(env::DtecEnv& env) {
  const auto obs = env.observation();
  std::copy(obs.begin(), obs.end(), state_.begin());
  agent_.explore(state_, action_);
  const env::StepResult r = env.step(action_);
  // Rounds end by truncation: never a terminal state, always bootstrap.
  const double reward =
      learner_.reward_source == RewardSource::kPhysical ? r.info->physical_reward : r.reward;
  agent_.store(state_, action_, reward, r.state, r.terminated);
  for (int i = 0; i < learner_.gradient_steps; ++i) {
    const agent::UpdateStats u = agent_.update();
    if (u.updated) {
      stats_.critic_loss += u.critic_loss;
      stats_.mean_abs_td += u.mean_abs_td;
      stats_.actor_q += u.actor_q;
      ++stats_.updates;
    }
  }
  return r;
}

env::StepResult LearnerPolicy::step(env::DtecEnv& env) {
  if (training_) return learn_step(env);
  const auto obs = env.observation();
  std::copy(obs.begin(), obs.end(), state_.begin());
  agent_.act(state_, action_);
  return env.step(action_);
}

void LearnerPolicy::prepare(const Config& config,
                            std::shared_ptr<const gaze::AttentionTrace> trace,
                            std::uint64_t seed) {
  if (kind_ != LearnerKind::kOfflineDdpg) return;
  const int rounds = learner_.offline_rounds;
  const long long slots = static_cast<long long>(rounds) * config.system.slots_per_round;
  if (trace->slots < slots) {
    throw InputError("agent.offline_rounds = " + std::to_string(rounds) +
                     ": the attention data holds only " + std::to_string(trace->slots) +
                     " slots");
  }
  // Offline training: the twin data of the first offline_rounds rounds, each
  // round an episode; then the policy executes frozen.
  env::DtecEnv offline(config, trace);
  offline.reset(seed);
  long long t = 0;
  try {
    for (; t < slots; ++t) learn_step(offline);
    agent_.check_finite();
  } catch (const agent::DivergenceError& e) {
    throw RunFailure(fmt::format("offline training diverged in round {} of its {}: {}",
                                 std::min(t, slots - 1) / config.system.slots_per_round + 1,
                                 rounds, e.what()));
  }
  training_ = false;
  stats_ = Stats{};
}

void LearnerPolicy::save(std::ostream& out) const {
  bin::write<std::uint8_t>(out, training_ ? 1 : 0);
  agent_.save(out);
}

void LearnerPolicy::load(std::istream& in) {
  // Online learners train throughout; offline DDPG is frozen from its first
  // round on (checkpoints are written only after prepare()).
  const auto training = bin::read<std::uint8_t>(in, "learner");
  if (training != (kind_ == LearnerKind::kOfflineDdpg ? 0 : 1)) {
    throw std::runtime_error("checkpoint: learner training flag " + std::to_string(training) +
                             " does not fit " + std::string(name()));
  }
  training_ = training != 0;
  agent_.load(in);
}

LearnerPolicy::Stats LearnerPolicy::take_stats() {
  Stats s = stats_;
  if (s.updates > 0) {
    s.critic_loss /= static_cast<double>(s.updates);
    s.mean_abs_td /= static_cast<double>(s.updates);
    s.actor_q /= static_cast<double>(s.updates);
  }
  stats_ = Stats{};
  return s;
}

}  // namespace dtec::experiment
