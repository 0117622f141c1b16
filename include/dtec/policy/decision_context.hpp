#pragma once
/// What a policy may know, as types (docs/design.md, "Deployable"):
/// - DecisionContext: what a deployable policy may read when it decides a
///   slot: the slot, the RL observation, the digital twins and their
///   estimates (tiles, biases, the believed fading), the past feedback, the
///   hfQoE history, the parameters and the actor-output mapping. Nothing of
///   the physical world's present.
/// - Environment: a DecisionContext that also executes the slot (a learner's
///   step: act, execute, learn from what came back).
/// - WorldTruth: the physical world itself. Only the registry rows that are
///   not deployable (the oracle, the causal bound) receive it, through their
///   factory (policy::PolicyInfo::make_with_truth).
/// env::DtecEnv implements all three; a policy never sees the DtecEnv.
#include <span>

#include "dtec/model/delivery_ledger.hpp"
#include "dtec/model/fairness.hpp"
#include "dtec/model/system.hpp"
#include "dtec/twin/digital_twin.hpp"
#include "dtec/world/physical_world.hpp"

namespace dtec::policy {

/// Everything measured in one executed slot.
struct StepInfo {
  int slot = 0;               ///< the slot just executed
  int round = 0;              ///< its DT-update round
  const model::SlotOutcome* physical = nullptr;
  const model::SlotOutcome* twin = nullptr;
  double physical_reward = 0;  ///< eq. (13) with physical QoE and hfQoE
  double twin_reward = 0;      ///< eq. (13) in the twin: the learning signal
  double physical_hfqoe = 1;
  double twin_hfqoe = 1;
  double desync_s = 0;         ///< mean over users of |T_k twin − T_k physical| (finite ones)
  int infinite_latencies = 0;  ///< physical users with T_k = +∞
};

/// What executing a slot returns (a small Gymnasium-like step).
struct StepResult {
  std::span<const float> state;  ///< normalised S(t+1)
  double reward = 0;             ///< the twin's reward (Algorithm 1, line 8)
  bool terminated = false;       ///< never: the system runs on
  bool truncated = false;        ///< true at the end of a DT-update round
  const StepInfo* info = nullptr;
};

class DecisionContext {
public:
  virtual ~DecisionContext() = default;
  /// The slot about to execute.
  virtual int slot() const = 0;
  /// S(t), eq. (12), normalised: built from the twin's outcomes.
  virtual std::span<const float> observation() const = 0;
  virtual int state_dim() const = 0;
  virtual int action_dim() const = 0;
  virtual const model::SystemParams& params() const = 0;
  /// The users' twins and the DTEC's (tiles of this round, bias estimates,
  /// the fading it believes): twin().conditions(slot(), ...) is the view a
  /// deployable planner decides on.
  virtual const twin::DigitalTwin& twin() const = 0;
  /// The hfQoE history (eqs. 9–11) of the QoE the users experienced, up to
  /// the last slot: the DTEC rebuilds it from each slot's acknowledgements
  /// (delivered or not, at the resolutions it chose). Planners that price
  /// hfQoE read this one.
  virtual const model::HorizonFairness& fairness() const = 0;
  /// The twin's own prediction of that history: the hfQoE of the twin's
  /// reward (Algorithm 1, line 8), the one the learners' reward labels use.
  virtual const model::HorizonFairness& twin_fairness() const = 0;
  /// What the physical system reported after the last slot.
  virtual const world::Feedback& last_feedback() const = 0;
  /// Each user's delivery history up to the last slot (slots without a
  /// delivery, delivery-floor deficit), from the users' acknowledgements:
  /// what the fairness guarantee admits by (docs/fairness.md).
  virtual const model::DeliveryLedger& deliveries() const = 0;
  /// Actor output in [−1, 1]^(4K) → allocation (env::DtecEnv::map_action).
  virtual void map_action(std::span<const float> action, model::Allocation& out) const = 0;
  /// Its inverse (env::DtecEnv::action_of).
  virtual void action_of(const model::Allocation& allocation, std::span<float> action) const = 0;
};

class Environment : public DecisionContext {
public:
  /// Executes `allocation` in the slot about to run (twin and world) and
  /// moves to the next slot.
  virtual StepResult execute(const model::Allocation& allocation) = 0;
};

class WorldTruth {
public:
  virtual ~WorldTruth() = default;
  /// The physical truth of the slot about to execute.
  virtual const world::PhysicalWorld& world() const = 0;
};

}  // namespace dtec::policy
