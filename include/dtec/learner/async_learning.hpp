#pragma once
/// Learning on a thread of its own (docs/learning.md, "Asynchronous
/// learning"): the acting thread explores with the actor the training
/// thread last published and stages its transitions; the training thread
/// moves them into the replay and runs the gradient updates they make due
/// (gradient_steps per transition), checking the agent finite and publishing
/// the actor after each. So a
/// decision never waits for an update. It is what a served learner does
/// (dtec serve --learning async); `dtec run` learns in step(), deterministic
/// for a seed, which this is not (how many updates precede a decision
/// depends on the threads' timing).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "dtec/agent/ddpg.hpp"
#include "dtec/policy/policy.hpp"

namespace dtec::learner {

/// Adds one update's statistics to the round's sums (no update if it did
/// not train): LearnerPolicy's training in step() and the training thread's.
void add_update_stats(policy::RoundStats& sums, const agent::UpdateStats& u);

class AsyncLearning {
public:
  /// Publishes `agent`'s actor and starts the training thread. `agent`
  /// outlives this and is touched, from now on, only through it.
  AsyncLearning(agent::DdpgAgent& agent, int gradient_steps, int state_dim, int action_dim,
                std::size_t staging_reserve);
  /// Stops the training thread (an update in progress finishes first).
  ~AsyncLearning();
  AsyncLearning(const AsyncLearning&) = delete;
  AsyncLearning& operator=(const AsyncLearning&) = delete;

  // The acting thread's side. Each rethrows the training thread's error
  // (agent::DivergenceError) once it has one.
  /// μ(s) of the published actor.
  void act(std::span<const float> state, std::span<float> action);
  /// The exploring action with the published actor (DdpgAgent::explore).
  void explore(std::span<const float> state, std::span<float> action);
  /// Stages a transition for the replay and makes gradient_steps updates
  /// due. Allocates nothing once as many were staged at once before.
  void store(std::span<const float> state, std::span<const float> action, double reward,
             std::span<const float> next_state, bool terminated);
  /// The decision the acting thread computed went out: the updates due may
  /// run until the next store(). From the first call on, a store() no
  /// longer wakes the training thread (it holds it until this call), so
  /// that an update never starts while a decision is being computed; before
  /// it, every store() wakes it (a caller that publishes nothing).
  void decision_published();
  /// Moves every staged transition into the replay now (waiting for an
  /// update in progress) and returns the sums
  /// of the updates' statistics since the last call (RoundStats with sums,
  /// not means).
  policy::RoundStats flush_and_take_stats();
  /// Runs `f` with the training thread held between two updates and no
  /// transition staged (a checkpoint's consistent state): std::logic_error
  /// if one is staged (flush_and_take_stats first).
  template <class F>
  void paused(F&& f) const {
    const auto hold = hold_training();
    check_nothing_staged();
    f();
  }

  /// Gradient updates due and not yet run, in slots (gradient_steps each):
  /// how far the published actor is behind the transitions stored.
  double lag_slots() const;

private:
  struct Staged {
    Staged(std::size_t state_dim, std::size_t action_dim)
        : state(state_dim), action(action_dim), next_state(state_dim) {}
    std::vector<float> state, action, next_state;
    double reward = 0;
    bool terminated = false;
  };
  void train_forever();
  /// training_mu_, the training thread kept from taking it again meanwhile.
  std::unique_lock<std::mutex> hold_training() const;
  /// Under training_mu_: the staged transitions into the replay.
  void move_staged_locked();
  void check_nothing_staged() const;
  void rethrow_training_error() const;

  agent::DdpgAgent& agent_;
  const int gradient_steps_, state_dim_, action_dim_;
  const std::size_t replay_capacity_;
  std::size_t stored_;  ///< transitions ever stored (acting thread)

  // Lock order: training_mu_, then staging_mu_.
  mutable std::mutex training_mu_;  ///< held by each update and by flush/paused
  mutable std::mutex staging_mu_;
  mutable std::condition_variable cv_;
  mutable int waiting_ = 0;  ///< acting-thread calls waiting for training_mu_ (staging_mu_)
  std::vector<Staged> front_, back_;  ///< front_: being staged; back_: being stored
  std::size_t front_count_ = 0;
  std::uint64_t due_ = 0;  ///< updates due (staging_mu_)
  std::atomic<std::uint64_t> due_snapshot_{0};
  bool stop_ = false;
  bool held_ = false;  ///< a decision is being computed: no update starts (staging_mu_)
  bool gated_ = false;  ///< decision_published() was called (staging_mu_)

  // The published actor, triple-buffered so that neither thread ever waits
  // for the other (a lock here made a decision wait for a low-priority
  // thread's copy): the training thread copies the actor into
  // actors_[back_] and exchanges that index into ready_, marked fresh; the
  // acting thread, before it acts, exchanges its front_ for a fresh ready_.
  static constexpr unsigned kFresh = 4;
  nn::Mlp actors_[3];
  unsigned front_actor_ = 0;           ///< acting thread's
  unsigned back_actor_ = 1;            ///< training thread's
  std::atomic<unsigned> ready_{2};     ///< index, | kFresh when published since taken
  /// The acting thread's actor, the newest published.
  const nn::Mlp& published_actor();

  policy::RoundStats sums_;  ///< training_mu_
  std::exception_ptr error_;  ///< the training thread's (staging_mu_)
  std::atomic<bool> failed_{false};
  std::thread thread_;
};

}  // namespace dtec::learner
