#include "dtec/learner/async_learning.hpp"

#include <algorithm>
#include <stdexcept>

#include "dtec/nn/polyak.hpp"

namespace dtec::learner {

void add_update_stats(policy::RoundStats& sums, const agent::UpdateStats& u) {
  if (!u.updated) return;
  sums.critic_loss += u.critic_loss;
  sums.mean_abs_td += u.mean_abs_td;
  sums.actor_q += u.actor_q;
  ++sums.updates;
}

AsyncLearning::AsyncLearning(agent::DdpgAgent& agent, int gradient_steps, int state_dim,
                             int action_dim, std::size_t staging_reserve)
    : agent_(agent),
      gradient_steps_(gradient_steps),
      state_dim_(state_dim),
      action_dim_(action_dim),
      replay_capacity_(agent.replay().capacity()),
      stored_(agent.replay().size()),
      actors_{agent.actor(), agent.actor(), agent.actor()} {
  const Staged empty(static_cast<std::size_t>(state_dim), static_cast<std::size_t>(action_dim));
  front_.assign(std::max<std::size_t>(staging_reserve, 1), empty);
  back_ = front_;
  thread_ = std::thread([this] { train_forever(); });
}

AsyncLearning::~AsyncLearning() {
  {
    std::lock_guard lock(staging_mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void AsyncLearning::rethrow_training_error() const {
  if (!failed_.load(std::memory_order_acquire)) return;
  std::lock_guard lock(staging_mu_);
  std::rethrow_exception(error_);
}

void AsyncLearning::act(std::span<const float> state, std::span<float> action) {
  rethrow_training_error();
  agent_.act_with(published_actor(), state, action);
}

void AsyncLearning::explore(std::span<const float> state, std::span<float> action) {
  rethrow_training_error();
  agent_.explore_with(published_actor(), std::min(stored_, replay_capacity_), state, action);
}

const nn::Mlp& AsyncLearning::published_actor() {
  if (ready_.load(std::memory_order_relaxed) & kFresh) {
    front_actor_ = ready_.exchange(front_actor_, std::memory_order_acq_rel) & ~kFresh;
  }
  return actors_[front_actor_];
}

void AsyncLearning::store(std::span<const float> state, std::span<const float> action,
                          double reward, std::span<const float> next_state, bool terminated) {
  rethrow_training_error();
  {
    std::lock_guard lock(staging_mu_);
    if (front_count_ == front_.size()) {  // more staged at once than ever: grows once
      front_.emplace_back(static_cast<std::size_t>(state_dim_),
                          static_cast<std::size_t>(action_dim_));
    }
    Staged& s = front_[front_count_++];
    std::copy(state.begin(), state.end(), s.state.begin());
    std::copy(action.begin(), action.end(), s.action.begin());
    std::copy(next_state.begin(), next_state.end(), s.next_state.begin());
    s.reward = reward;
    s.terminated = terminated;
    due_ += static_cast<std::uint64_t>(std::max(gradient_steps_, 0));
    due_snapshot_.store(due_, std::memory_order_relaxed);
    held_ = gated_;  // the next decision is computed now: released once it went out
  }
  ++stored_;
  if (!gated_) cv_.notify_one();  // gated_ is the acting thread's to write
}

void AsyncLearning::decision_published() {
  {
    std::lock_guard lock(staging_mu_);
    gated_ = true;
    held_ = false;
  }
  cv_.notify_one();
}

void AsyncLearning::move_staged_locked() {
  std::size_t n = 0;
  {
    std::lock_guard lock(staging_mu_);
    std::swap(front_, back_);
    n = front_count_;
    front_count_ = 0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Staged& s = back_[i];
    agent_.store(s.state, s.action, s.reward, s.next_state, s.terminated);
  }
}

void AsyncLearning::train_forever() {
  // At the acting thread's own priority: a lower one made a round's end
  // wait for an update that a busy core gave no time (the flush and the
  // checkpoint wait for the update in progress), and a thread cannot raise
  // its priority back without privileges.
  try {
    for (;;) {
      {
        std::unique_lock lock(staging_mu_);
        // Not while the acting thread waits for training_mu_: a mutex is not
        // fair, and a thread that re-locks it at once can starve the other
        // for many updates (a decision waited 0.5 s so at a round's end).
        // Nor while the acting thread computes a decision (held_): an update
        // started then would share its core with it.
        cv_.wait(lock, [this] {
          return stop_ || (waiting_ == 0 && !held_ && (front_count_ > 0 || due_ > 0));
        });
        if (stop_) return;
      }
      std::lock_guard hold(training_mu_);
      move_staged_locked();
      bool update = false;
      {
        std::lock_guard lock(staging_mu_);
        update = due_ > 0;
      }
      if (!update) continue;
      const agent::UpdateStats u = agent_.update();
      // Checked here, after each update and before anything can take this
      // state (a checkpoint, the round's statistics), rather than at the
      // round's end on the acting thread, where scanning the networks and
      // their moments (megabytes) delayed the round's first decision by 2 ms.
      add_update_stats(sums_, u);
      if (u.updated) {
        agent_.check_finite();
        // Same shapes: copies, allocates nothing. The release publishes the
        // copy to the acting thread's acquire.
        nn::hard_update(actors_[back_actor_], agent_.actor());
        back_actor_ = ready_.exchange(back_actor_ | kFresh, std::memory_order_acq_rel) & ~kFresh;
      }
      std::lock_guard lock(staging_mu_);
      --due_;
      due_snapshot_.store(due_, std::memory_order_relaxed);
    }
  } catch (...) {
    std::lock_guard lock(staging_mu_);
    error_ = std::current_exception();
    failed_.store(true, std::memory_order_release);
  }
}

std::unique_lock<std::mutex> AsyncLearning::hold_training() const {
  {
    std::lock_guard lock(staging_mu_);
    ++waiting_;
  }
  std::unique_lock hold(training_mu_);
  {
    std::lock_guard lock(staging_mu_);
    --waiting_;
  }
  cv_.notify_all();
  return hold;
}

policy::RoundStats AsyncLearning::flush_and_take_stats() {
  rethrow_training_error();
  const auto hold = hold_training();
  move_staged_locked();  // the training thread checked every update's result finite
  const policy::RoundStats s = sums_;
  sums_ = policy::RoundStats{};
  return s;
}

void AsyncLearning::check_nothing_staged() const {
  std::lock_guard lock(staging_mu_);
  if (front_count_ > 0) {
    throw std::logic_error("AsyncLearning: a consistent state was asked for with transitions "
                           "staged (flush_and_take_stats first)");
  }
}

double AsyncLearning::lag_slots() const {
  const auto due = static_cast<double>(due_snapshot_.load(std::memory_order_relaxed));
  return gradient_steps_ > 0 ? due / gradient_steps_ : 0.0;
}

}  // namespace dtec::learner
