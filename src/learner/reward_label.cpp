#include "dtec/learner/reward_label.hpp"

#include <algorithm>
#include <stdexcept>

#include "dtec/oracle/expected_reward.hpp"
#include "dtec/oracle/oracle.hpp"

namespace dtec::learner {

DecidedSlot::DecidedSlot(const Config& config, int state_dim, int action_dim)
    : view(config.system.users),
      twin_plan(config.system.users),
      own_plan(config.system.users),
      fairness(config.system.users, config.system.hfqoe_horizon,
               config.system.hfqoe_window_slots),
      executed(config.system.users),
      baseline(config.system.users),
      proposed(config.system.users),
      measured_gain(static_cast<std::size_t>(config.system.users)),
      measured_rate_bias(static_cast<std::size_t>(config.system.users)),
      state(static_cast<std::size_t>(state_dim)),
      action(static_cast<std::size_t>(action_dim)),
      next_state(static_cast<std::size_t>(state_dim)) {}

double measured_reward(oracle::SlotEvaluator& evaluator, model::SlotConditions& scratch,
                       const DecidedSlot& slot, const model::Allocation& a) {
  scratch = slot.view;  // same sizes: these copies allocate nothing
  scratch.channel_gain = slot.measured_gain;
  scratch.rate_bias = slot.measured_rate_bias;
  return evaluator.reward(scratch, a, &slot.fairness);
}

void RewardLabel::decided(DecidedSlot&) {}
void RewardLabel::round_ended(const policy::DecisionContext&, DecidedSlot&) {}

namespace {

/// Algorithm 1: the twin's reward of the executed slot.
class TwinLabel final : public RewardLabel {
public:
  double value(const DecidedSlot& slot) override { return slot.twin_reward; }
};

/// The world's reward of the executed slot.
class PhysicalLabel final : public RewardLabel {
public:
  double value(const DecidedSlot& slot) override { return slot.physical_reward; }
};

/// The twin's expected reward over the fading on the decision's view:
/// smooth in the action, and it still prices the risk of a miss.
class TwinExpectedLabel : public RewardLabel {
public:
  explicit TwinExpectedLabel(const model::SystemParams& params) : expected_(params) {}
  bool prices_view() const override { return true; }
  double value(const DecidedSlot& slot) override {
    return expected_.evaluate(slot.view, slot.executed, &slot.fairness);
  }

private:
  oracle::ExpectedReward expected_;
};

/// twin_expected priced at the round's end: the round's feedback has
/// updated the twin's bias estimates (DigitalTwin::begin_round), and each
/// slot is priced on them with the tiles and hfQoE history it was decided on.
class TwinHindsightLabel final : public TwinExpectedLabel {
public:
  using TwinExpectedLabel::TwinExpectedLabel;
  bool waits_for_round_end() const override { return true; }
  void round_ended(const policy::DecisionContext& context, DecidedSlot& slot) override {
    for (int k = 0; k < slot.view.users(); ++k) {
      slot.view.rate_bias[static_cast<std::size_t>(k)] = context.twin().rate_bias_estimate(k);
      slot.view.cpu_bias[static_cast<std::size_t>(k)] = context.twin().cpu_bias_estimate(k);
    }
  }
};

/// The dt_opt baselines around any label: minus dt-opt's planned allocation
/// on the same view and history, priced one of two ways.
/// - dt_opt: its twin's expected reward on the view. It depends on the state,
///   not the action, so with γ = 0 it moves no argmax; it leaves the critic
///   only the part of the reward that the action decides.
/// - dt_opt_measured: eq. (13) on the view with the gains and rate biases
///   that the slot's feedback measured. Those come from the fading and the
///   drift, never from the action, and the CPU biases stay the view's (under
///   render contention the measured one depends on the load the action
///   caused): so the subtracted value depends on the state and the slot's
///   draw only, its mean over the draw is a function of the state, and with
///   γ = 0 no argmax moves. Against a physical reward it is a control
///   variate: a deep fade lowers both terms alike. A slot whose executed
///   plan was dt-opt's (the deployment gate's) labels the learner's own
///   action in its place, priced the same way: the difference is then how
///   much better it would have done on the slot's measured channel.
class DtOptBaseline final : public RewardLabel {
public:
  /// `report_lag_slots` > 0: the counterfactual label's hindsight tiles
  /// (the header's dt_opt_measured), from reports that many slots later.
  DtOptBaseline(std::unique_ptr<RewardLabel> inner, const model::SystemParams& params,
                PlannedRiskSolve& planned, bool measured, int report_lag_slots)
      : inner_(std::move(inner)), planned_(planned), measured_(measured),
        report_lag_slots_(report_lag_slots), slots_per_round_(params.config.slots_per_round),
        expected_(params), evaluator_(params), measured_view_(params.users()) {
    if (report_lag_slots_ > 0) {
      reported_tiles_.resize(static_cast<std::size_t>(slots_per_round_) *
                             static_cast<std::size_t>(params.users()));
    }
  }
  bool prices_view() const override { return true; }
  bool waits_for_round_end() const override {
    return report_lag_slots_ > 0 || inner_->waits_for_round_end();
  }
  void decided(DecidedSlot& slot) override {
    inner_->decided(slot);
    // Same sizes: copies, allocates nothing.
    if (slot.own_belief) {
      slot.baseline = slot.own_trusted ? slot.own_plan : slot.twin_plan;
    } else {
      slot.baseline = planned_.at(slot.view);
    }
    if (report_lag_slots_ > 0) {  // the tiles of this slot's report: slot t − L's own
      const int users = slot.view.users();
      std::copy(slot.view.tiles.begin(), slot.view.tiles.end(),
                reported_tiles_.begin() + (slot.slot % slots_per_round_) * users);
    }
  }
  void round_ended(const policy::DecisionContext& context, DecidedSlot& slot) override {
    inner_->round_ended(context, slot);
    // Slot t's own tiles came with the report of slot t + L, if that slot is
    // of this round (by the round's end the twin holds the next round's).
    const int report = slot.slot + report_lag_slots_;
    if (report_lag_slots_ > 0 && report / slots_per_round_ == slot.slot / slots_per_round_) {
      const int users = slot.view.users();
      const auto first = reported_tiles_.begin() + (report % slots_per_round_) * users;
      std::copy(first, first + users, slot.view.tiles.begin());
    }
  }
  double value(const DecidedSlot& slot) override {
    if (!measured_) {
      return inner_->value(slot) - expected_.evaluate(slot.view, slot.baseline, &slot.fairness);
    }
    const double reward = slot.proposal_executed
                              ? inner_->value(slot)
                              : measured_reward(evaluator_, measured_view_, slot, slot.proposed);
    return reward - measured_reward(evaluator_, measured_view_, slot, slot.baseline);
  }

private:
  std::unique_ptr<RewardLabel> inner_;
  PlannedRiskSolve& planned_;
  bool measured_;
  int report_lag_slots_;
  int slots_per_round_;
  std::vector<gaze::TileCounts> reported_tiles_;  ///< the round's, [slot in round · K + user]
  oracle::ExpectedReward expected_;
  oracle::SlotEvaluator evaluator_;
  model::SlotConditions measured_view_;
};

}  // namespace

std::unique_ptr<RewardLabel> make_reward_label(const LearnerConfig& learner,
                                               const model::SystemParams& params,
                                               const TwinConfig& twin, PlannedRiskSolve& planned) {
  std::unique_ptr<RewardLabel> label;
  switch (learner.reward_source) {
    case RewardSource::kTwin: label = std::make_unique<TwinLabel>(); break;
    case RewardSource::kPhysical: label = std::make_unique<PhysicalLabel>(); break;
    case RewardSource::kTwinExpected: label = std::make_unique<TwinExpectedLabel>(params); break;
    case RewardSource::kTwinHindsight: label = std::make_unique<TwinHindsightLabel>(params); break;
  }
  if (!label) throw std::logic_error("make_reward_label: unknown reward source");
  switch (learner.reward_baseline) {
    case RewardBaseline::kNone: break;
    case RewardBaseline::kDtOpt:
      label = std::make_unique<DtOptBaseline>(std::move(label), params, planned, false, 0);
      break;
    case RewardBaseline::kDtOptMeasured: {
      // Only the gate's counterfactual labels need the hindsight tiles: an
      // executed slot's physical reward already met the true ones.
      const bool lagged = twin.attention_prediction == AttentionPrediction::kLag;
      const int lag =
          learner.deployment == Deployment::kGated && lagged ? twin.attention_lag_slots : 0;
      label = std::make_unique<DtOptBaseline>(std::move(label), params, planned, true, lag);
      break;
    }
  }
  return label;
}

}  // namespace dtec::learner
