#pragma once
/// The interface every controller implements: baselines, the oracle, the
/// learners and whatever comes next. The run loop (experiment::run_rounds)
/// knows only this; a new policy is one class of this kind plus one row of
/// the registry (docs/extending.md).
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string_view>

#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze.hpp"
#include "dtec/model/system.hpp"
#include "dtec/policy/decision_context.hpp"

namespace dtec::policy {

/// What a policy learned in one round: the learner columns of metrics.csv
/// (zeros for a policy that does not train).
struct RoundStats {
  double critic_loss = 0;    ///< mean critic loss of the round's updates
  double mean_abs_td = 0;    ///< mean |δ| of those updates
  double actor_q = 0;        ///< mean Q(s, μ(s)) of those updates
  std::uint64_t updates = 0; ///< gradient updates in the round
};

/// Chooses the allocation of the slot the environment executes next.
class Policy {
public:
  virtual ~Policy() = default;
  /// The `--algorithm` value of the policy (its registry row's name).
  virtual std::string_view name() const = 0;
  /// Fills `out` (sized for the context's users) from what a deployable
  /// DTEC knows. Must not allocate.
  virtual void decide(const DecisionContext& context, model::Allocation& out) = 0;
  /// Runs one slot: decide, then execute. Learning policies override it
  /// (act, execute, store the transition, train).
  virtual StepResult step(Environment& env);
  /// Called once before a run's first slot with the run's attention data
  /// (offline training happens here). Default: nothing.
  virtual void prepare(const Config& config, std::shared_ptr<const gaze::AttentionTrace> trace,
                       std::uint64_t seed);
  /// Called after each round's last slot, before its metrics row and any
  /// checkpoint: returns what the policy learned in the round and resets
  /// that count. A learner checks here that its networks are finite and
  /// throws agent::DivergenceError if not, so that only finite states are
  /// kept. Default: zeros.
  virtual RoundStats on_round_end();
  /// Whether the next step() may execute another allocation than the
  /// policy's greedy one (a learner's exploration). The run loop then keeps
  /// the slot's truth, to price greedy_allocation() on it.
  virtual bool explores() const;
  /// After a step() that explored: the allocation the policy's greedy
  /// action stood for in that slot; nullptr when the executed allocation
  /// was the greedy one. The run loop prices it in the world (metrics.csv's
  /// greedy_reward) — the policy itself never sees the truth.
  virtual const model::Allocation* greedy_allocation() const;
  /// Moves the policy's training off step() onto a thread of its own, its
  /// decisions made with what that thread last published (a served
  /// learner, docs/learning.md "Asynchronous learning"): no longer
  /// deterministic for a seed. Returns whether it did; default false (a
  /// policy that does not train).
  virtual bool learn_asynchronously();
  /// Slots of training that thread has yet to do (0 when not asynchronous).
  virtual double learner_lag_slots() const;
  /// From inside step(): the environment has sent the slot's decision out
  /// (a served session). Once an environment calls this, an asynchronous
  /// learner runs the updates its transitions make due only between a
  /// decision's publication and the next transition's storing, so that no
  /// update it starts shares a core with the computing of a decision.
  /// Default: nothing.
  virtual void decision_published();
  /// Full learning state, for checkpoints (stateless policies write nothing).
  virtual void save(std::ostream& out) const;
  /// Restores what save() wrote.
  virtual void load(std::istream& in);

private:
  model::Allocation allocation_;
};

}  // namespace dtec::policy
