#include "dtec/learner/learner_policy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "dtec/env/dtec_env.hpp"
#include "dtec/util/binary_io.hpp"
#include "dtec/util/error.hpp"

namespace dtec::learner {
namespace {

/// A learner row's replay (a row without one is a registry bug).
replay::ReplayKind replay_of(const policy::PolicyInfo& info) {
  if (!info.replay) throw std::logic_error("policy " + info.name + ": a learner without a replay");
  return *info.replay;
}

}  // namespace

LearnerPolicy::LearnerPolicy(const policy::PolicyInfo& info, const Config& config,
                             const AgentConfig& agent, int state_dim, std::uint64_t seed)
    : name_(info.name),
      offline_(info.training == policy::Training::kOffline),
      learner_(agent.learner),
      params_(config.system),
      greedy_allocation_(config.system.users),
      greedy_action_(static_cast<std::size_t>(
          ActionMapping::dim_for(agent.learner.action_space, config.system.users))),
      twin_expected_(params_),
      twin_view_(config.system.users),
      baseline_planner_(oracle::make_twin_planner(config)),
      baseline_risks_(static_cast<std::size_t>(config.system.users),
                      config.baseline.dt_opt_miss_risk),
      baseline_allocation_(config.system.users),
      executed_allocation_(config.system.users),
      mapping_(config, agent.learner),
      agent_(ActionMapping::adapt(agent), replay_of(info), state_dim, mapping_.dim(), seed),
      state_(static_cast<std::size_t>(state_dim)),
      action_(greedy_action_.size()) {
  if (learner_.reward_source == RewardSource::kTwinHindsight) {
    pending_.reserve(static_cast<std::size_t>(config.system.slots_per_round));
    for (int i = 0; i < config.system.slots_per_round; ++i) {
      pending_.emplace_back(state_dim, mapping_.dim(), config);
    }
  }
}

LearnerPolicy::PendingSlot::PendingSlot(int state_dim, int action_dim, const Config& config)
    : state(static_cast<std::size_t>(state_dim)),
      action(static_cast<std::size_t>(action_dim)),
      next_state(static_cast<std::size_t>(state_dim)),
      view(config.system.users),
      executed(config.system.users),
      baseline(config.system.users),
      fairness(config.system.users, config.system.hfqoe_horizon,
               config.system.hfqoe_window_slots) {}

void LearnerPolicy::decide(const policy::DecisionContext& env, model::Allocation& out) {
  const auto obs = env.observation();
  std::copy(obs.begin(), obs.end(), state_.begin());
  mapping_.begin_slot(env);
  agent_.act(state_, action_);
  mapping_.map(env, action_, out);
}

policy::StepResult LearnerPolicy::learn_step(policy::Environment& env) {
  const auto obs = env.observation();
  std::copy(obs.begin(), obs.end(), state_.begin());
  // The greedy action's allocation in this very slot, before exploring: the
  // run loop prices it in the world (what the learner would score without
  // its noise). act() draws no randomness.
  mapping_.begin_slot(env);
  agent_.act(state_, greedy_action_);
  mapping_.map(env, greedy_action_, greedy_allocation_);
  agent_.explore(state_, action_);
  mapping_.map(env, action_, executed_allocation_);
  const bool baseline = learner_.reward_baseline == RewardBaseline::kDtOpt;
  if (learner_.reward_source == RewardSource::kTwinHindsight) {
    // Held until the round's feedback has updated the twin's bias estimates
    // (store_pending, at the round's end): what the slot decided on, and
    // where it led.
    if (pending_count_ == pending_.size()) {
      throw std::logic_error("LearnerPolicy: a round's transitions were not stored before the next");
    }
    PendingSlot& p = pending_[pending_count_];
    p.view = slot_view(env);  // same sizes: copies, allocate nothing
    p.executed = executed_allocation_;
    p.fairness = env.twin_fairness();
    if (baseline) p.baseline = dt_opt_plan(p.view);
    const policy::StepResult r = env.execute(executed_allocation_);
    std::copy(state_.begin(), state_.end(), p.state.begin());
    std::copy(action_.begin(), action_.end(), p.action.begin());
    std::copy(r.state.begin(), r.state.end(), p.next_state.begin());
    p.terminated = r.terminated;
    ++pending_count_;
    env_ = &env;
    train();
    return r;
  }
  double expected = 0, baseline_reward = 0;
  const bool twin_expected = learner_.reward_source == RewardSource::kTwinExpected;
  if (twin_expected || baseline) {
    const model::SlotConditions& view = slot_view(env);
    // The twin's reward integrated over the fading (oracle::ExpectedReward)
    // on the twin's view before the slot: smooth in the action, and it
    // still prices the risk of a miss.
    if (twin_expected) {
      expected = twin_expected_.evaluate(view, executed_allocation_, &env.twin_fairness());
    }
    // The same expected reward of dt-opt's plan for this view: it depends on
    // the state, not on the action, so it leaves the critic only the part
    // of the reward that the action decides.
    if (baseline) {
      baseline_reward = twin_expected_.evaluate(view, dt_opt_plan(view), &env.twin_fairness());
    }
  }
  const policy::StepResult r = env.execute(executed_allocation_);
  // Rounds end by truncation: never a terminal state, always bootstrap.
  double reward = r.reward;  // RewardSource::kTwin, Algorithm 1
  switch (learner_.reward_source) {
    case RewardSource::kTwin: break;
    case RewardSource::kPhysical: reward = r.info->physical_reward; break;
    case RewardSource::kTwinExpected: reward = expected; break;
    case RewardSource::kTwinHindsight: break;  // handled above
  }
  reward -= baseline_reward;
  agent_.store(state_, action_, reward, r.state, r.terminated);
  train();
  return r;
}

const model::SlotConditions& LearnerPolicy::slot_view(const policy::DecisionContext& env) {
  if (const model::SlotConditions* v = mapping_.twin_view()) return *v;
  env.twin().conditions(env.slot(), twin_view_);
  return twin_view_;
}

const model::Allocation& LearnerPolicy::dt_opt_plan(const model::SlotConditions& view) {
  if (const model::Allocation* a = mapping_.dt_opt_allocation()) return *a;
  baseline_planner_.solve_at(view, baseline_risks_, baseline_allocation_);
  return baseline_allocation_;
}

void LearnerPolicy::train() {
  for (int i = 0; i < learner_.gradient_steps; ++i) {
    const agent::UpdateStats u = agent_.update();
    if (u.updated) {
      stats_.critic_loss += u.critic_loss;
      stats_.mean_abs_td += u.mean_abs_td;
      stats_.actor_q += u.actor_q;
      ++stats_.updates;
    }
  }
}

void LearnerPolicy::store_pending(const policy::DecisionContext& env) {
  // Hindsight: the round's feedback has updated the twin's bias estimates
  // (DigitalTwin::begin_round); each slot's expected reward is priced on
  // them, with the tiles and hfQoE horizon it was decided on. The baseline
  // is dt-opt's plan of that slot, priced the same way.
  const bool baseline = learner_.reward_baseline == RewardBaseline::kDtOpt;
  for (std::size_t i = 0; i < pending_count_; ++i) {
    PendingSlot& p = pending_[i];
    for (int k = 0; k < p.view.users(); ++k) {
      p.view.rate_bias[static_cast<std::size_t>(k)] = env.twin().rate_bias_estimate(k);
      p.view.cpu_bias[static_cast<std::size_t>(k)] = env.twin().cpu_bias_estimate(k);
    }
    double reward = twin_expected_.evaluate(p.view, p.executed, &p.fairness);
    if (baseline) reward -= twin_expected_.evaluate(p.view, p.baseline, &p.fairness);
    agent_.store(p.state, p.action, reward, p.next_state, p.terminated);
  }
  pending_count_ = 0;
}

policy::StepResult LearnerPolicy::step(policy::Environment& env) {
  if (training_) return learn_step(env);
  decide(env, executed_allocation_);  // frozen: the executed action is the greedy one
  return env.execute(executed_allocation_);
}

void LearnerPolicy::prepare(const Config& config,
                            std::shared_ptr<const gaze::AttentionTrace> trace,
                            std::uint64_t seed) {
  if (!offline_) return;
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
    for (; t < slots; ++t) {
      learn_step(offline);
      if (pending_count_ == pending_.size() && !pending_.empty()) store_pending(offline);
    }
    pending_count_ = 0;  // a last partial round of twin data is not learnt from
    env_ = nullptr;
    agent_.check_finite();
  } catch (const agent::DivergenceError& e) {
    throw RunFailure(fmt::format("offline training diverged in round {} of its {}: {}",
                                 std::min(t, slots - 1) / config.system.slots_per_round + 1,
                                 rounds, e.what()));
  }
  training_ = false;
  stats_ = policy::RoundStats{};
}

void LearnerPolicy::save(std::ostream& out) const {
  bin::write<std::uint8_t>(out, training_ ? 1 : 0);
  agent_.save(out);
}

void LearnerPolicy::load(std::istream& in) {
  // Online learners train throughout; offline DDPG is frozen from its first
  // round on (checkpoints are written only after prepare()).
  const auto training = bin::read<std::uint8_t>(in, "learner");
  if (training != (offline_ ? 0 : 1)) {
    throw std::runtime_error("checkpoint: learner training flag " + std::to_string(training) +
                             " does not fit " + std::string(name()));
  }
  training_ = training != 0;
  agent_.load(in);
}

policy::RoundStats LearnerPolicy::on_round_end() {
  if (pending_count_ > 0) store_pending(*env_);
  agent_.check_finite();
  policy::RoundStats s = stats_;
  if (s.updates > 0) {
    s.critic_loss /= static_cast<double>(s.updates);
    s.mean_abs_td /= static_cast<double>(s.updates);
    s.actor_q /= static_cast<double>(s.updates);
  }
  stats_ = policy::RoundStats{};
  return s;
}

namespace {

/// The agent profile with the replay sized to what the run can fill. Rows
/// that are never written change nothing: sampling and weights use the
/// number of stored rows, and the trees' unused leaves are zeros.
AgentConfig sized_agent(const Config& config, const policy::PolicyOptions& options) {
  AgentConfig a = ActionMapping::adapt(config.agent.profile(options.profile));
  if (options.max_transitions > 0 && options.max_transitions < a.replay.capacity) {
    a.replay.capacity = static_cast<int>(options.max_transitions);
  }
  return a;
}

}  // namespace

std::unique_ptr<policy::Policy> LearnerPolicy::make(const policy::PolicyInfo& info,
                                                    const Config& config,
                                                    const policy::PolicyOptions& options) {
  return std::make_unique<LearnerPolicy>(info, config, sized_agent(config, options),
                                         options.state_dim, options.seed);
}

std::size_t LearnerPolicy::bytes(const policy::PolicyInfo& info, const Config& config,
                                 const policy::PolicyOptions& options) {
  const AgentConfig agent = sized_agent(config, options);
  return agent::DdpgAgent::bytes_for(agent, replay_of(info), options.state_dim,
                                     ActionMapping::dim_for(agent.learner.action_space,
                                                            config.system.users));
}

}  // namespace dtec::learner
