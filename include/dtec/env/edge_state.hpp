#pragma once
/// The DTEC's own state (docs/design.md, "The edge and the world"): the
/// digital twins, the hfQoE trackers, the users' delivery ledger, the last
/// allocation and outcomes and the RL state (eq. 12) built from them —
/// everything an edge server holds, and nothing of the physical world.
///
/// It is the policy::DecisionContext every deployable policy decides on.
/// env::DtecEnv runs it beside a simulated world::PhysicalWorld; `dtec
/// serve` runs one per session, fed by the headsets' reports. Both call the
/// same three steps per slot: predict() (the twin's outcome of the chosen
/// allocation), record() (the physical outcome and feedback that came back)
/// and begin_slot() (the next slot; at a round's start, the DT update with
/// the users' attention reports).
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/tile_counts.hpp"
#include "dtec/model/delivery_ledger.hpp"
#include "dtec/model/fairness.hpp"
#include "dtec/model/system.hpp"
#include "dtec/policy/decision_context.hpp"
#include "dtec/twin/digital_twin.hpp"
#include "dtec/world/physical_world.hpp"

namespace dtec::env {

class EdgeState final : public policy::DecisionContext {
public:
  /// `slot_limit`: the first slot that can never run (a simulation's
  /// attention data ends there; a served session has none), checked when a
  /// checkpoint is read.
  explicit EdgeState(const Config& config, int slot_limit = std::numeric_limits<int>::max());
  EdgeState(const EdgeState&) = delete;  // the twin refers to params_
  EdgeState& operator=(const EdgeState&) = delete;

  /// Slot 0 of a run: no feedback, zero outcomes, round 0's attention
  /// reports (slots_per_round × K, twin::DigitalTwin::round_reports).
  void reset(std::span<const gaze::TileCounts> round_reports);

  /// The twin's outcome of `allocation` in slot(); keeps the allocation for
  /// the next state. Allocates nothing.
  const model::SlotOutcome& predict(const model::Allocation& allocation);
  /// What came back of slot(): the physical outcome (the users'
  /// acknowledgements) and the measured feedback. Updates the twin's
  /// feedback, the trackers, the ledger and info(), then moves to the next
  /// slot; begin_slot() must follow before the next decision.
  void record(const model::SlotOutcome& physical, const world::Feedback& feedback);
  /// Whether slot() starts a DT-update round (begin_slot needs its reports).
  bool round_starts() const { return slot_ % params_.config.slots_per_round == 0; }
  /// Makes slot()'s state: at a round's start, the DT update (Algorithm 1,
  /// lines 1–2) with `round_reports`; otherwise they are not read (pass {}).
  void begin_slot(std::span<const gaze::TileCounts> round_reports);

  /// The last recorded slot's measures (valid after record()).
  const policy::StepInfo& info() const { return info_; }
  const model::Allocation& last_allocation() const { return allocation_; }
  const model::SlotOutcome& twin_outcome() const { return twin_outcome_; }
  const model::SlotOutcome& physical_outcome() const { return physical_; }

  // policy::DecisionContext
  int slot() const override { return slot_; }
  int round() const { return slot_ / params_.config.slots_per_round; }
  std::span<const float> observation() const override { return state_; }
  int state_dim() const override { return state_dim_; }
  int action_dim() const override { return 4 * params_.users(); }
  const model::SystemParams& params() const override { return params_; }
  const twin::DigitalTwin& twin() const override { return twin_; }
  twin::DigitalTwin& twin() { return twin_; }
  const model::HorizonFairness& fairness() const override { return physical_fairness_; }
  const model::HorizonFairness& twin_fairness() const override { return twin_fairness_; }
  const world::Feedback& last_feedback() const override { return feedback_; }
  /// Sets last_feedback() (a checkpoint holds it in the world's section).
  void set_last_feedback(const world::Feedback& feedback) { feedback_ = feedback; }
  const model::DeliveryLedger& deliveries() const override { return deliveries_; }
  void map_action(std::span<const float> action, model::Allocation& out) const override;
  void action_of(const model::Allocation& allocation, std::span<float> action) const override;

  static int state_dim_for(int users);

  /// The state's own fields (util/archive.hpp): the checkpoint section
  /// env::DtecEnv::kSection, each field once with its checks on reading.
  template <class A, class Self>
  static void visit_state(A& archive, Self& self);

private:
  void write_state();

  Config config_;
  model::SystemParams params_;
  int slot_limit_;
  twin::DigitalTwin twin_;
  model::HorizonFairness physical_fairness_, twin_fairness_;
  model::DeliveryLedger deliveries_;  ///< from the physical outcomes (the users' acknowledgements)
  world::Feedback feedback_;
  int slot_ = 0;
  int state_dim_ = 0;
  // Preallocated: a slot allocates nothing.
  model::Allocation allocation_;
  model::SlotOutcome physical_, twin_outcome_;
  std::vector<double> qoe_scratch_;
  std::vector<float> state_;
  std::vector<gaze::TileCounts> previous_tiles_;
  policy::StepInfo info_;
  // Normalisation scales.
  double qoe_scale_ = 1;
  std::vector<double> rate_scale_;
};

}  // namespace dtec::env
