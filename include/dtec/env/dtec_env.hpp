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

  /// Actor output → allocation: per user (r_{k,1}, r_{k,2}, bandwidth
  /// weight, CPU weight); r in its range, shares normalised over users.
  void map_action(std::span<const float> action, model::Allocation& out) const override;

  /// The inverse of map_action: the actor output in [−1, 1]^(4K) whose
  /// mapping has `allocation`'s resolutions (clamped to their ranges) and
  /// its shares' proportions, the whole budget spread in them. Exact on
  /// map_action's image; a share under the floor's proportion rises to it.
  void action_of(const model::Allocation& allocation, std::span<float> action) const override;

  int state_dim() const override { return state_dim_; }
  int action_dim() const override { return 4 * params_.users(); }
  /// The same for `users` users, before an environment exists.
  static int state_dim_for(int users);
  static int action_dim_for(int users) { return 4 * users; }
  int slot() const override { return slot_; }  ///< the slot the next step executes
  int round() const { return slot_ / params_.config.slots_per_round; }
  int total_slots() const { return world_.slots_available(); }
  std::span<const float> observation() const override { return state_; }
  const model::SystemParams& params() const override { return params_; }
  const twin::DigitalTwin& twin() const override { return twin_; }
  /// The physical truth of the slot about to execute: for the bounds, the
  /// run loop's measures and tests; a deployable policy sees the twin.
  const world::PhysicalWorld& world() const override { return world_; }
  /// The hfQoE history of the QoE the users experienced.
  const model::HorizonFairness& fairness() const override { return physical_fairness_; }
  const model::HorizonFairness& twin_fairness() const override { return twin_fairness_; }
  const world::Feedback& last_feedback() const override { return world_.feedback(); }
  const model::DeliveryLedger& deliveries() const override { return deliveries_; }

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

  /// The environment's own fields (util/archive.hpp), for save() and
  /// load(): each field once, with its checks on reading. `Self` is DtecEnv
  /// or const DtecEnv.
  template <class A, class Self>
  static void visit_state(A& archive, Self& self);

private:
  void advance();
  void write_state();

  Config config_;
  model::SystemParams params_;
  /// The users' attention data: the world shows it, the twin receives it
  /// as the users' reports.
  std::shared_ptr<const gaze::AttentionTrace> attention_;
  world::PhysicalWorld world_;
  twin::DigitalTwin twin_;
  model::HorizonFairness physical_fairness_, twin_fairness_;
  model::DeliveryLedger deliveries_;  ///< from the physical outcomes (the users' acknowledgements)
  int slot_ = 0;
  int state_dim_ = 0;
  // Preallocated: step() allocates nothing.
  model::Allocation allocation_;
  model::SlotOutcome physical_, twin_outcome_;
  std::vector<double> qoe_scratch_;
  std::vector<float> state_;
  std::vector<gaze::TileCounts> previous_tiles_;
  StepInfo info_;
  // Normalisation scales.
  double qoe_scale_ = 1;
  std::vector<double> rate_scale_;
};

}  // namespace dtec::env
