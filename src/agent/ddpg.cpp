#include "dtec/agent/ddpg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <istream>
#include <ostream>
#include <string>

#include "dtec/nn/finite.hpp"
#include "dtec/nn/polyak.hpp"
#include "dtec/nn/serialize.hpp"
#include "dtec/util/archive.hpp"

namespace dtec::agent {
namespace {

using Matrix = Eigen::MatrixXf;
using ConstMap = Eigen::Map<const Matrix>;

nn::AdamConfig adam_config(double learning_rate, const DdpgConfig& c) {
  nn::AdamConfig a;
  a.learning_rate = learning_rate;
  a.max_grad_norm = c.max_grad_norm;
  return a;
}

constexpr std::uint32_t kMagic = 0x44445047;  // "DDPG"
constexpr std::uint32_t kVersion = 2;  // 2: a TD3 flag and, with it, the second critic

}  // namespace

std::vector<Eigen::Index> layer_sizes(int in, int out, const DdpgConfig& c) {
  std::vector<Eigen::Index> sizes{in};
  for (int l = 0; l < c.hidden_layers; ++l) sizes.push_back(c.hidden_units);
  sizes.push_back(out);
  return sizes;
}

replay::ReplayConfig replay_config(const ReplayBufferConfig& c, replay::ReplayKind kind) {
  replay::ReplayConfig r;
  r.capacity = static_cast<std::size_t>(c.capacity);
  r.kind = kind;
  r.priority_exponent = c.priority_exponent;
  r.importance_exponent = c.importance_exponent;
  r.importance_exponent_final = c.importance_exponent;
  r.priority_epsilon = c.priority_epsilon;
  r.freshness_epsilon = c.freshness_epsilon;
  r.mu = c.mu;
  r.stratified = c.stratified;
  return r;
}

std::size_t DdpgAgent::bytes_for(const AgentConfig& profile, replay::ReplayKind kind,
                                 int state_dim, int action_dim) {
  return bytes_for(profile.ddpg, replay_config(profile.replay, kind), state_dim, action_dim);
}

std::size_t DdpgAgent::bytes_for(const DdpgConfig& config, const replay::ReplayConfig& buffer,
                                 int state_dim, int action_dim) {
  auto parameters = [&](int in, int out) {
    const std::vector<Eigen::Index> sizes = layer_sizes(in, out, config);
    std::size_t n = 0;
    for (std::size_t l = 1; l < sizes.size(); ++l) {
      n += static_cast<std::size_t>(sizes[l - 1] + 1) * static_cast<std::size_t>(sizes[l]);
    }
    return n;
  };
  const std::size_t critics = config.td3 ? 2 : 1;
  const std::size_t params =
      parameters(state_dim, action_dim) + critics * parameters(state_dim + action_dim, 1);
  // Weights, targets, two Adam moments, gradients (and slack for the fused paths).
  const std::size_t networks = params * 6 * sizeof(float);
  // Activations and deltas of every layer for a mini-batch, for the actor
  // and the critic, forward and backward.
  const std::size_t widest =
      static_cast<std::size_t>(std::max({config.hidden_units, state_dim + action_dim, 1}));
  const std::size_t workspaces = static_cast<std::size_t>(config.batch_size) * widest *
                                 static_cast<std::size_t>(config.hidden_layers + 2) * 8 *
                                 sizeof(float);
  return replay::ReplayBuffer::bytes_for(buffer, static_cast<std::size_t>(state_dim),
                                         static_cast<std::size_t>(action_dim)) +
         networks + workspaces;
}

TrainingBuffers::TrainingBuffers(const nn::Mlp& actor, const nn::Mlp& critic, int batch,
                                 int state_dim, int action_dim)
    : critic_input(state_dim + action_dim, batch),
      target(1, batch),
      d_q(1, batch),
      d_policy_action(action_dim, batch),
      next_action(action_dim, batch),
      td_error(static_cast<std::size_t>(batch)),
      actor_ws(actor, batch),
      critic_ws(critic, batch),
      act_ws(actor, 1),
      actor_grads(actor),
      critic_grads(critic),
      act_out(action_dim) {
  this->batch.resize(static_cast<std::size_t>(batch), static_cast<std::size_t>(state_dim),
                     static_cast<std::size_t>(action_dim));
}

DdpgAgent::DdpgAgent(const AgentConfig& profile, replay::ReplayKind kind, int state_dim,
                     int action_dim, std::uint64_t seed, ActorStart start)
    : DdpgAgent(profile.ddpg, replay_config(profile.replay, kind), state_dim, action_dim, seed,
                start) {}

DdpgAgent::DdpgAgent(const DdpgConfig& config, const replay::ReplayConfig& buffer, int state_dim,
                     int action_dim, std::uint64_t seed, ActorStart start)
    : config_(config),
      uniform_warmup_(start.uniform_warmup),
      state_dim_(state_dim),
      action_dim_(action_dim),
      actor_(layer_sizes(state_dim, action_dim, config), nn::Activation::kTanh),
      critic_(layer_sizes(state_dim + action_dim, 1, config), nn::Activation::kIdentity),
      target_actor_(actor_),
      target_critic_(critic_),
      actor_opt_(actor_, adam_config(config.actor_learning_rate, config)),
      critic_opt_(critic_, adam_config(config.critic_learning_rate, config)),
      replay_(buffer, static_cast<std::size_t>(state_dim), static_cast<std::size_t>(action_dim)),
      exploration_rng_(make_rng(seed, RngStream::kAgent)),
      replay_rng_(make_rng(seed, RngStream::kReplay)),
      buf_(actor_, critic_, config.batch_size, state_dim, action_dim) {
  Rng init = make_rng(seed, RngStream::kPolicy);
  nn::MlpInit actor_init;
  actor_init.final_layer_bound = start.final_layer_bound;
  actor_.initialize(init, actor_init);
  critic_.initialize(init);
  nn::hard_update(target_actor_, actor_);
  nn::hard_update(target_critic_, critic_);
  if (config.td3) {
    nn::Mlp second(layer_sizes(state_dim + action_dim, 1, config), nn::Activation::kIdentity);
    second.initialize(init);  // after the first critic's draws: a seed names both
    critic2_.emplace(second, adam_config(config.critic_learning_rate, config));
  }
}

void DdpgAgent::act(std::span<const float> state, std::span<float> action) {
  act_with(actor_, state, action);
}

void DdpgAgent::act_with(const nn::Mlp& actor, std::span<const float> state,
                         std::span<float> action) {
  const Eigen::Map<const Eigen::VectorXf> s(state.data(), state_dim_);
  actor.infer(s, buf_.act_out, buf_.act_ws);
  if (!buf_.act_out.allFinite()) {
    // A published copy is diagnosed by its trainer (check_finite): actor_
    // may be mid-update on the training thread.
    if (&actor != &actor_) {
      throw DivergenceError("the published actor's output at step " + std::to_string(steps_ + 1) +
                            " is not finite");
    }
    throw DivergenceError(diagnose("the actor's output at step " + std::to_string(steps_ + 1)));
  }
  for (int i = 0; i < action_dim_; ++i) action[static_cast<std::size_t>(i)] = buf_.act_out[i];
}

double DdpgAgent::noise_std() const {
  if (config_.noise_decay_slots <= 0) return config_.noise_std_end;
  const double f = std::min(1.0, static_cast<double>(steps_) / config_.noise_decay_slots);
  return config_.noise_std_start + f * (config_.noise_std_end - config_.noise_std_start);
}

void DdpgAgent::explore(std::span<const float> state, std::span<float> action) {
  explore_with(actor_, replay_.size(), state, action);
}

void DdpgAgent::explore_with(const nn::Mlp& actor, std::size_t stored,
                             std::span<const float> state, std::span<float> action) {
  if (uniform_warmup_ && stored < static_cast<std::size_t>(config_.learning_starts)) {
    // Warm-up: uniform random actions fill the buffer before learning starts.
    for (float& a : action) a = static_cast<float>(exploration_rng_.uniform(-1.0, 1.0));
  } else {
    act_with(actor, state, action);
    const double sigma = noise_std();
    for (float& a : action) {
      a = static_cast<float>(std::clamp(a + sigma * exploration_rng_.normal(), -1.0, 1.0));
    }
  }
  ++steps_;
}

void DdpgAgent::store(std::span<const float> state, std::span<const float> action, double reward,
                      std::span<const float> next_state, bool terminated) {
  const auto scaled = static_cast<float>((reward - config_.reward_offset) * config_.reward_scale);
  if (!std::isfinite(scaled)) {
    throw DivergenceError("the scaled reward (r - reward_offset) * reward_scale = " +
                          std::to_string(scaled) + " is not finite (r = " + std::to_string(reward) +
                          ")");
  }
  replay_.add(state, action, scaled, next_state, terminated);
}

UpdateStats DdpgAgent::update() {
  UpdateStats stats;
  if (replay_.size() < static_cast<std::size_t>(std::max(config_.learning_starts, 1))) {
    return stats;
  }
  const int b = config_.batch_size;
  const int s = state_dim_, a = action_dim_;
  replay::SampleBatch& batch = buf_.batch;
  replay_.sample(static_cast<std::size_t>(b), replay_rng_, batch);
  const ConstMap states(batch.states.data(), s, b);
  const ConstMap actions(batch.actions.data(), a, b);

  // One actor and one critic workspace serve every pass, and one input
  // buffer every critic input: each pass's results are used up before the
  // next pass on the same buffers, and the fewer buffers an update touches,
  // the more of them stay in cache from pass to pass.
  Eigen::MatrixXf& input = buf_.critic_input;

  compute_targets(batch);
  // Critic (eq. criticloss) with each sample's importance weight; TD3's
  // second critic regresses to the same targets.
  input.topRows(s) = states;
  input.bottomRows(a) = actions;
  const double loss = critic_step(critic_, target_critic_, critic_opt_, buf_.td_error.data());
  double abs_td = 0;
  for (const float delta : buf_.td_error) abs_td += std::abs(delta);
  if (critic2_) critic_step(critic2_->net, critic2_->target, critic2_->opt, nullptr);
  replay_.update_priorities(batch.indices, buf_.td_error);

  stats.updated = true;
  stats.critic_loss = loss;
  stats.mean_abs_td = abs_td / b;
  // TD3 delays the actor: it steps every policy_delay-th update.
  if (critic2_ && (updates_ + 1) % static_cast<std::uint64_t>(config_.policy_delay) != 0) {
    ++updates_;
    return stats;
  }

  // Actor: ascend the weighted sampled policy gradient of Q(s, χ(s)).
  input.bottomRows(a) = actor_.forward(states, buf_.actor_ws);  // the top rows hold s
  const auto policy_q = critic_.forward(input, buf_.critic_ws);
  double mean_q = 0;
  for (int i = 0; i < b; ++i) {
    mean_q += policy_q(0, i);
    buf_.d_q(0, i) = -batch.weights[i] / static_cast<float>(b);
  }
  // ∂Q/∂a only: the critic's input rows from s on.
  critic_.backward_input(buf_.critic_ws, buf_.d_q, buf_.d_policy_action, s);
  if (!std::isfinite(mean_q)) {
    throw DivergenceError(
        diagnose("the actor objective at update " + std::to_string(updates_ + 1)));
  }
  actor_.backward_step(buf_.actor_ws, buf_.d_policy_action, buf_.actor_grads, actor_opt_,
                       &target_actor_, config_.tau);
  ++updates_;
  stats.actor_q = mean_q / b;
  return stats;
}

void DdpgAgent::compute_targets(const replay::SampleBatch& batch) {
  const int b = config_.batch_size;
  const int s = state_dim_, a = action_dim_;
  // Target value (eq. targetvalue): y = r + γ·Q'(s', χ'(s')), bootstrapping
  // through truncations. With γ = 0 (profile "tuned") y is r exactly, so the
  // target passes, a fifth of the update's products, are skipped. (Only a
  // non-finite Q' could tell the difference, and the target nets are
  // averages of the online nets, whose divergence the checks catch.)
  if (config_.gamma == 0.0) {
    for (int i = 0; i < b; ++i) buf_.target(0, i) = batch.rewards[i];
    return;
  }
  const ConstMap next_states(batch.next_states.data(), s, b);
  Eigen::MatrixXf& input = buf_.critic_input;
  input.topRows(s) = next_states;
  buf_.next_action = target_actor_.forward(next_states, buf_.actor_ws);
  if (critic2_) {
    // TD3's target smoothing: a clipped Gaussian on the target action.
    const double c = config_.target_noise_clip;
    for (int i = 0; i < b; ++i) {
      for (int j = 0; j < a; ++j) {
        const double noise = std::clamp(config_.target_policy_noise * replay_rng_.normal(), -c, c);
        buf_.next_action(j, i) =
            static_cast<float>(std::clamp(buf_.next_action(j, i) + noise, -1.0, 1.0));
      }
    }
  }
  input.bottomRows(a) = buf_.next_action;
  const auto next_q = target_critic_.forward(input, buf_.critic_ws);
  for (int i = 0; i < b; ++i) buf_.target(0, i) = next_q(0, i);
  if (critic2_) {
    const auto next_q2 = critic2_->target.forward(input, buf_.critic_ws);
    for (int i = 0; i < b; ++i) buf_.target(0, i) = std::min(buf_.target(0, i), next_q2(0, i));
  }
  for (int i = 0; i < b; ++i) {
    const float not_done = 1.0f - batch.terminated[i];
    buf_.target(0, i) =
        batch.rewards[i] + static_cast<float>(config_.gamma) * not_done * buf_.target(0, i);
  }
}

double DdpgAgent::critic_step(nn::Mlp& critic, nn::Mlp& target, nn::Adam& opt, float* td) {
  const int b = config_.batch_size;
  const replay::SampleBatch& batch = buf_.batch;
  const auto q = critic.forward(buf_.critic_input, buf_.critic_ws);
  double loss = 0;
  for (int i = 0; i < b; ++i) {
    const float delta = buf_.target(0, i) - q(0, i);  // eq. (TDerror)
    if (td) td[i] = delta;
    const float w = batch.weights[i];
    loss += static_cast<double>(w) * delta * delta;
    buf_.d_q(0, i) = -2.0f * w * delta / static_cast<float>(b);
  }
  loss /= b;
  // Only scalars are checked per update (a pass over every parameter would
  // cost a few per cent of the update): a non-finite gradient, weight or
  // moment shows in the next loss, objective or action within one update,
  // before anything uses it, and diagnose() then names it. check_finite()
  // covers the last update of a round before its checkpoint.
  if (!std::isfinite(loss)) {
    throw DivergenceError(diagnose("the critic loss at update " + std::to_string(updates_ + 1)));
  }
  // Backward, Adam and the critic's soft target update in one fused pass
  // (nn::BasicMlp::backward_step: the same bits as the three steps). The
  // target critic is next read by the next update, so updating it here
  // rather than after the actor changes nothing.
  critic.backward_step(buf_.critic_ws, buf_.d_q, buf_.critic_grads, opt, &target, config_.tau);
  return loss;
}

const char* DdpgAgent::non_finite_origin() const {
  // In the order an update computes them, so the first one found is the
  // origin: a critic gradient, the critic's Adam step (its second moment
  // can overflow float for a huge but finite gradient), then the actor's.
  if (!nn::all_finite(buf_.critic_grads)) return "a critic gradient";
  if (!nn::all_finite(critic_opt_)) return "a critic Adam moment";
  if (!nn::all_finite(critic_)) return "a critic weight";
  if (!nn::all_finite(buf_.actor_grads)) return "an actor gradient";
  if (!nn::all_finite(actor_opt_)) return "an actor Adam moment";
  if (!nn::all_finite(actor_)) return "an actor weight";
  if (!nn::all_finite(target_actor_) || !nn::all_finite(target_critic_)) {
    return "a target-network weight";
  }
  if (critic2_ && (!nn::all_finite(critic2_->net) || !nn::all_finite(critic2_->opt) ||
                   !nn::all_finite(critic2_->target))) {
    return "a second-critic weight or moment";
  }
  if (!std::isfinite(replay_.max_priority())) return "a replay priority";
  return nullptr;
}

std::string DdpgAgent::diagnose(const std::string& seen_as) const {
  const char* origin = non_finite_origin();
  if (!origin) return seen_as + " is not finite";
  return std::string(origin) + " is not finite (seen as " + seen_as + ")";
}

void DdpgAgent::check_finite() const {
  // The message is built only on failure: the check runs every round and
  // allocates nothing when all is finite.
  if (non_finite_origin()) {
    throw DivergenceError(diagnose("the check after update " + std::to_string(updates_)));
  }
}

template <class A, class Self>
void DdpgAgent::visit_state(A& a, Self& self) {
  a.expect("magic", kMagic, [](std::uint32_t) { return std::string("not an agent state"); });
  a.expect("version", kVersion,
           [](std::uint32_t) { return std::string("agent state of another version"); });
  a.expect("dimensions", std::array<std::int32_t, 2>{self.state_dim_, self.action_dim_},
           [](const auto&) { return std::string("state or action dimension differs"); });
  nn::visit_state(a, "actor", self.actor_);
  nn::visit_state(a, "critic", self.critic_);
  nn::visit_state(a, "target actor", self.target_actor_);
  nn::visit_state(a, "target critic", self.target_critic_);
  nn::visit_state(a, "actor optimiser", self.actor_opt_);
  nn::visit_state(a, "critic optimiser", self.critic_opt_);
  a.expect("td3", static_cast<std::uint8_t>(self.critic2_ ? 1 : 0), [](std::uint8_t) {
    return std::string("written with td3 = the other value");
  });
  if (self.critic2_) {
    nn::visit_state(a, "second critic", self.critic2_->net);
    nn::visit_state(a, "second target critic", self.critic2_->target);
    nn::visit_state(a, "second critic optimiser", self.critic2_->opt);
  }
  replay::ReplayBuffer::visit_state(a, self.replay_);
  Rng::State exploration = self.exploration_rng_.state(), sampling = self.replay_rng_.state();
  a.field("exploration stream", exploration);
  a.field("replay sampling stream", sampling);
  a.field("steps", self.steps_);
  a.field("updates", self.updates_);
  if constexpr (A::kReading) {
    self.exploration_rng_.set_state(exploration);
    self.replay_rng_.set_state(sampling);
    // A written state was finite (training stops on the first non-finite
    // value, before any checkpoint); one that is not did not come from us.
    if (!nn::all_finite(self.actor_) || !nn::all_finite(self.critic_) ||
        !nn::all_finite(self.target_actor_) || !nn::all_finite(self.target_critic_) ||
        !nn::all_finite(self.actor_opt_) || !nn::all_finite(self.critic_opt_) ||
        (self.critic2_ && (!nn::all_finite(self.critic2_->net) ||
                           !nn::all_finite(self.critic2_->target) ||
                           !nn::all_finite(self.critic2_->opt)))) {
      a.fail("a weight or Adam moment is not finite");
    }
  }
}

template void DdpgAgent::visit_state(bin::ArchiveWriter&, const DdpgAgent&);
template void DdpgAgent::visit_state(bin::ArchiveReader&, DdpgAgent&);

void DdpgAgent::save(std::ostream& out) const {
  bin::ArchiveWriter archive(out, "DdpgAgent::save");
  visit_state(archive, *this);
}

void DdpgAgent::load(std::istream& in) {
  bin::ArchiveReader archive(in, "DdpgAgent::load");
  visit_state(archive, *this);
}

}  // namespace dtec::agent
