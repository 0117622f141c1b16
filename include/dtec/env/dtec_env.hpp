#pragma once
/// The RL environment of Section III (a small Gymnasium-like API): state
/// (eq. 12) normalised to O(1), actor output → allocation mapping that keeps
/// Σ B_k ≤ B_max and Σ f_k ≤ f_max by construction, and the reward (eq. 13)
/// observed in the twin. Each step executes the same allocation in the twin
/// (for learning) and in the physical world (the measured outcome).
/// Rounds end by truncation (bootstrap through them), never termination.
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze.hpp"
#include "dtec/env/edge_state.hpp"
#include "dtec/model/fairness.hpp"
#include "dtec/model/system.hpp"
#include "dtec/policy/decision_context.hpp"
#include "dtec/twin/digital_twin.hpp"
#include "dtec/world/physical_world.hpp"

namespace dtec::bin {
class SectionReader;
class SectionWriter;
}  // namespace dtec::bin

namespace dtec::env {

using StepInfo = policy::StepInfo;
using StepResult = policy::StepResult;

/// The environment the run loop drives: the deployable policies see it as
/// a policy::DecisionContext (or policy::Environment, to execute), and only
/// the bounds' factories as a policy::WorldTruth.
class DtecEnv final : public policy::Environment, public policy::WorldTruth {
public:
  /// `trace` holds the true attention data of every slot the run may reach.
  DtecEnv(const Config& config, std::shared_ptr<const gaze::AttentionTrace> trace);

  /// Starts a run at slot 0 with streams for `seed`; returns S(0).
  std::span<const float> reset(std::uint64_t seed);

  /// One slot with a normalised actor output in [−1, 1]^(4K) (values
  /// outside are clamped; NaN is a bug and throws std::invalid_argument).
  StepResult step(std::span<const float> action);

  /// One slot with an allocation chosen directly (baselines).
  StepResult step_allocation(const model::Allocation& allocation);
  StepResult execute(const model::Allocation& allocation) override {
    return step_allocation(allocation);
  }

  /// Actor output → allocation (EdgeState::map_action): per user
  /// (r_{k,1}, r_{k,2}, bandwidth weight, CPU weight); r in its range,
  /// shares normalised over users.
  void map_action(std::span<const float> action, model::Allocation& out) const override {
    edge_.map_action(action, out);
  }
  /// The inverse of map_action (EdgeState::action_of).
  void action_of(const model::Allocation& allocation, std::span<float> action) const override {
    edge_.action_of(allocation, action);
  }

  int state_dim() const override { return edge_.state_dim(); }
  int action_dim() const override { return edge_.action_dim(); }
  /// The same for `users` users, before an environment exists.
  static int state_dim_for(int users) { return EdgeState::state_dim_for(users); }
  static int action_dim_for(int users) { return 4 * users; }
  int slot() const override { return edge_.slot(); }  ///< the slot the next step executes
  int round() const { return edge_.round(); }
  int total_slots() const { return world_.slots_available(); }
  std::span<const float> observation() const override { return edge_.observation(); }
  const model::SystemParams& params() const override { return edge_.params(); }
  const twin::DigitalTwin& twin() const override { return edge_.twin(); }
  /// The physical truth of the slot about to execute: for the bounds, the
  /// run loop's measures and tests; a deployable policy sees the twin.
  const world::PhysicalWorld& world() const override { return world_; }
  /// The hfQoE history of the QoE the users experienced.
  const model::HorizonFairness& fairness() const override { return edge_.fairness(); }
  const model::HorizonFairness& twin_fairness() const override { return edge_.twin_fairness(); }
  const world::Feedback& last_feedback() const override { return edge_.last_feedback(); }
  const model::DeliveryLedger& deliveries() const override { return edge_.deliveries(); }
  /// The DTEC's side of the environment: what a served DTEC holds too.
  const EdgeState& edge() const { return edge_; }

  /// Full state for checkpoints, as three sections (util/sections.hpp):
  /// kSection (the environment's own fields: slot, fairness trackers, the
  /// delivery ledger, the
  /// last allocation and outcomes that the next state is built from, the
  /// previous tiles, the RL state), kWorldSection and kTwinSection. load()
  /// expects an environment built with the same configuration and
  /// attention data; it checks the three agree (the world's slot, the
  /// twin's round) once all are read, naming the section at fault.
  void save(bin::SectionWriter& out) const;
  void load(bin::SectionReader& in);
  static constexpr std::string_view kSection = "environment";
  static constexpr std::string_view kWorldSection = "world";
  static constexpr std::string_view kTwinSection = "twin";
  /// The format version of the environment section: raise it when
  /// visit_state's fields change.
  static constexpr std::uint32_t kStateVersion = 2;  // 2: the delivery ledger

private:
  void begin_slot();

  /// The users' attention data: the world shows it, the twin receives it
  /// as the users' reports.
  std::shared_ptr<const gaze::AttentionTrace> attention_;
  EdgeState edge_;  // before world_: the world reads its params
  world::PhysicalWorld world_;
  // Preallocated: step() allocates nothing.
  model::Allocation allocation_;
  model::SlotOutcome physical_;
  std::vector<gaze::TileCounts> reports_;
};

}  // namespace dtec::env
