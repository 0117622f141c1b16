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
                             const AgentConfig& agent, int state_dim, std::uint64_t seed,
                             std::optional<agent::ActorStart> start)
    : name_(info.name),
      offline_(info.training == policy::Training::kOffline),
      learner_(agent.learner),
      belief_(config, agent.learner.channel_belief),
      planned_(config),
      mapping_(config, agent.learner, planned_, belief_),
      features_(agent.learner.state_features, config.system.users),
      label_(make_reward_label(agent.learner, model::SystemParams(config.system), config.twin,
                                planned_)),
      agent_(agent, replay_of(info), state_dim + features_.dim(), mapping_.dim(), seed,
             start.value_or(ActionMapping::actor_start(agent.learner.action_space))),
      state_(static_cast<std::size_t>(state_dim + features_.dim())),
      next_state_(state_.size()),
      action_(static_cast<std::size_t>(mapping_.dim())),
      greedy_action_(action_.size()),
      greedy_allocation_(config.system.users),
      current_(config, state_dim + features_.dim(), mapping_.dim()),
      state_dim_(state_dim + features_.dim()),
      slots_per_round_(static_cast<std::size_t>(config.system.slots_per_round)) {
  if (belief_.own()) selector_.emplace(config, learner_, seed);
  // Offline DDPG trains on twin data and then executes frozen: no gate.
  if (learner_.deployment == Deployment::kGated && !offline_) {
    gate_.emplace(learner_, model::SystemParams(config.system), seed);
    if (learner_.gate_hfqoe_margin > 0) {
      guard_.emplace(config);
      guard_below_ = config.system.hfqoe_th + learner_.gate_hfqoe_margin;
    }
  }
  if (label_->waits_for_round_end()) {
    pending_.reserve(static_cast<std::size_t>(config.system.slots_per_round));
    for (int i = 0; i < config.system.slots_per_round; ++i) {
      pending_.emplace_back(config, state_dim_, mapping_.dim());
    }
  }
}

void LearnerPolicy::observe(const policy::DecisionContext& context, std::span<float> out) {
  const auto obs = context.observation();
  if (obs.size() + static_cast<std::size_t>(features_.dim()) != out.size()) {
    throw std::logic_error("LearnerPolicy: the environment's state is not the size it was built for");
  }
  std::copy(obs.begin(), obs.end(), out.begin());
  features_.write(context, out.subspan(obs.size()));
  belief_.observe(context);
}

void LearnerPolicy::decide(const policy::DecisionContext& context, model::Allocation& out) {
  observe(context, state_);
  mapping_.begin_slot(context);
  act(state_, action_);
  mapping_.map(context, action_, out);
}

bool LearnerPolicy::learn_asynchronously() {
  if (!training_) return false;
  if (!async_) {
    // Twice a round's transitions staged before the thread takes them, so
    // that a round-end label's burst allocates nothing either.
    async_ = std::make_unique<AsyncLearning>(agent_, learner_.gradient_steps, state_dim_,
                                             mapping_.dim(), 2 * slots_per_round_);
  }
  return true;
}

void LearnerPolicy::act(std::span<const float> state, std::span<float> action) {
  if (async_) {
    async_->act(state, action);
  } else {
    agent_.act(state, action);
  }
}

void LearnerPolicy::explore(std::span<const float> state, std::span<float> action) {
  if (async_) {
    async_->explore(state, action);
  } else {
    agent_.explore(state, action);
  }
}

void LearnerPolicy::store(std::span<const float> state, std::span<const float> action,
                          double reward, std::span<const float> next_state, bool terminated) {
  if (async_) {
    async_->store(state, action, reward, next_state, terminated);
  } else {
    agent_.store(state, action, reward, next_state, terminated);
  }
}

policy::StepResult LearnerPolicy::learn_step(policy::Environment& env) {
  observe(env, state_);
  if (selector_ && env.slot() == 0) {  // a new run: the twin's belief first
    selector_->reset();
    belief_.trust(false);
  }
  // The greedy action's allocation in this very slot, before exploring: the
  // run loop prices it in the world (what the learner would score without
  // its noise). act() draws no randomness.
  mapping_.begin_slot(env);
  act(state_, greedy_action_);
  mapping_.map(env, greedy_action_, greedy_allocation_);
  explore(state_, action_);
  DecidedSlot& slot = next_slot();
  slot.slot = env.slot();
  mapping_.map(env, action_, slot.executed);
  if (label_->prices_view() || selector_) {
    read_view(env, slot.view);
    slot.fairness = env.twin_fairness();  // same sizes: copies, allocates nothing
  }
  if (selector_) selector_->plan(env, belief_, mapping_.admission(), slot);
  label_->decided(slot);
  slot.proposal_executed = !gate_ || gate_->learner_executes();  // a draw every slot
  const bool plan_probe = selector_ && selector_->probes();      // and another
  // The gate's test pairs slots of one history, so a penalty on the whole
  // run's hfQoE cancels out of it; near the threshold dt-opt decides, with
  // the 2K fallback that protects the constraint (its plan alone does not).
  slot.guarded = guard_ && env.fairness().value() < guard_below_;
  slot.plan_probe = false;
  if (!slot.proposal_executed || slot.guarded) {  // the label prices the learner's
    slot.proposed = slot.executed;  // same sizes: copies, allocates nothing
    slot.plan_probe = !slot.guarded && plan_probe;
    if (slot.guarded) {
      guard_->decide(env, slot.executed);
    } else if (slot.plan_probe) {  // the plan the selector does not trust
      slot.executed = slot.own_trusted ? slot.twin_plan : slot.own_plan;
    } else {
      slot.executed = slot.baseline;
    }
    slot.proposal_executed = false;
  }
  const policy::StepResult r = env.execute(slot.executed);
  slot.twin_reward = r.reward;
  slot.physical_reward = r.info->physical_reward;
  slot.measured_gain = env.last_feedback().channel_gain;  // same sizes: copies
  slot.measured_rate_bias = env.last_feedback().rate_bias_fraction;
  // A label that waits prices the slot in hindsight: the gate measures it then.
  if (!label_->waits_for_round_end()) {
    if (gate_) gate_->record(slot);
    if (selector_) selector_->record(slot);
  }
  observe(env, next_state_);  // S(t+1), r.state with the features of this slot's feedback
  // Rounds end by truncation: never a terminal state, always bootstrap.
  if (label_->waits_for_round_end()) {
    std::copy(state_.begin(), state_.end(), slot.state.begin());
    std::copy(action_.begin(), action_.end(), slot.action.begin());
    std::copy(next_state_.begin(), next_state_.end(), slot.next_state.begin());
    slot.terminated = r.terminated;
    ++pending_count_;
    env_ = &env;
  } else {
    store(state_, action_, label_->value(slot), next_state_, r.terminated);
  }
  if (!async_) train();  // else the store made the updates due on the training thread
  return r;
}

DecidedSlot& LearnerPolicy::next_slot() {
  if (!label_->waits_for_round_end()) return current_;
  if (pending_count_ == pending_.size()) {
    throw std::logic_error("LearnerPolicy: a round's transitions were not stored before the next");
  }
  return pending_[pending_count_];
}

void LearnerPolicy::read_view(const policy::DecisionContext& context,
                              model::SlotConditions& out) const {
  if (const model::SlotConditions* v = mapping_.planning_view()) {
    out = *v;  // same sizes: copies, allocates nothing
  } else {
    belief_.conditions(context, out);
  }
}

void LearnerPolicy::train() {
  for (int i = 0; i < learner_.gradient_steps; ++i) add_update_stats(stats_, agent_.update());
}

void LearnerPolicy::store_pending(const policy::DecisionContext& context) {
  for (std::size_t i = 0; i < pending_count_; ++i) {
    DecidedSlot& p = pending_[i];
    label_->round_ended(context, p);
    if (gate_) gate_->record(p);
    if (selector_) selector_->record(p);
    store(p.state, p.action, label_->value(p), p.next_state, p.terminated);
  }
  pending_count_ = 0;
}

policy::StepResult LearnerPolicy::step(policy::Environment& env) {
  if (training_) return learn_step(env);
  decide(env, current_.executed);  // frozen: the executed action is the greedy one
  return env.execute(current_.executed);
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
  const auto write = [&] {
    bin::write<std::uint8_t>(out, training_ ? 1 : 0);
    agent_.save(out);
    features_.save(out);  // nothing without state features: the paper's format
    if (gate_) gate_->save(out);
    belief_.save(out);  // nothing with the twin's belief
    if (selector_) selector_->save(out);
  };
  // Learning asynchronously: the training thread held between two updates.
  // Updates still due are not part of the state (a restart does not run them).
  if (async_) {
    async_->paused(write);
  } else {
    write();
  }
}

void LearnerPolicy::load(std::istream& in) {
  if (async_) throw std::logic_error("LearnerPolicy: load() while learning asynchronously");
  // Online learners train throughout; offline DDPG is frozen from its first
  // round on (checkpoints are written only after prepare()).
  const auto training = bin::read<std::uint8_t>(in, "learner");
  if (training != (offline_ ? 0 : 1)) {
    throw std::runtime_error("learner training flag " + std::to_string(training) +
                             " does not fit " + std::string(name()));
  }
  training_ = training != 0;
  agent_.load(in);
  features_.load(in);
  if (gate_) gate_->load(in);
  belief_.load(in);
  if (selector_) {
    selector_->load(in);
    belief_.trust(selector_->trusts_own());
  }
}

policy::RoundStats LearnerPolicy::on_round_end() {
  if (pending_count_ > 0) store_pending(*env_);
  if (gate_) gate_->end_round();
  if (selector_) {
    selector_->end_round();
    belief_.trust(selector_->trusts_own());
  }
  policy::RoundStats s = stats_;
  if (async_) {
    s = async_->flush_and_take_stats();  // its training thread checks each update finite
  } else {
    agent_.check_finite();
  }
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
  AgentConfig a = config.agent.profile(options.profile);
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
  return agent::DdpgAgent::bytes_for(agent, replay_of(info),
                                     options.state_dim + FeedbackFeatures::dim_for(
                                                             agent.learner.state_features,
                                                             config.system.users),
                                     ActionMapping::dim_for(agent.learner.action_space,
                                                            config.system.users));
}

}  // namespace dtec::learner
