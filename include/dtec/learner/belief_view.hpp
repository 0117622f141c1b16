#pragma once
/// The learner's view of a slot (docs/learning.md, "The learner's own
/// channel belief"): the twin's conditions (DigitalTwin::conditions), with
/// the channel belief `[agent.<profile>] channel_belief` names. With "twin"
/// it is the twin's view itself; with an estimator's name the learner keeps
/// its own twin::ChannelEstimate, fed by the measured gains of the slots it
/// decided, and, once its PlanSelector trusts it, the view's fading and
/// point gains are that estimate's. The learner's plan, its guided and
/// residual mappings and its labels read this view, and the dt_opt
/// baseline is dt-opt's plan on it; until then they read the twin's. The
/// DTEC's twin (and dt-opt on it) stays as [twin] says either way.
#include <iosfwd>
#include <optional>

#include "dtec/config/agent_config.hpp"
#include "dtec/config/config.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/policy/decision_context.hpp"
#include "dtec/twin/channel_estimate.hpp"

namespace dtec::learner {

class BeliefView {
public:
  BeliefView(const Config& config, ChannelBelief belief);

  /// Whether the view's belief is the learner's own (not the twin's).
  bool own() const { return estimate_.has_value(); }
  /// Records the feedback of the slot before context.slot() if it has not
  /// been; a context at slot 0 (a new run) or behind the last one (an
  /// environment of its own, as offline training's) starts afresh. Call
  /// once before a slot's first view. Allocates nothing.
  void observe(const policy::DecisionContext& context);
  /// The view of context.slot() into `out` (sized once for K): the own
  /// belief's where it is trusted (trust()), else the twin's.
  void conditions(const policy::DecisionContext& context, model::SlotConditions& out) const;
  /// The own belief's view, trusted or not (own() only).
  void own_conditions(const policy::DecisionContext& context, model::SlotConditions& out) const;
  /// Whether conditions() is the own belief's (PlanSelector decides).
  void trust(bool own_belief) { trusted_ = own_belief && own(); }
  bool trusted() const { return trusted_; }

  /// The own estimate's state (nothing for "twin": the format without it).
  void save(std::ostream& out) const;
  void load(std::istream& in);

private:
  std::optional<twin::ChannelEstimate> estimate_;
  int next_slot_ = 0;  ///< the slot last observed
  bool trusted_ = false;
};

}  // namespace dtec::learner
