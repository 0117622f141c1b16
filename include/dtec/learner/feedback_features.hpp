#pragma once
/// State features from the physical feedback (agent.PROFILE.state_features
/// = "feedback", docs/learning.md "State features"): what the twin's state
/// (eq. 12) leaves out and a learner needs to use the channel's memory.
/// Shadowing and blockage last many slots, so the gains measured in the
/// last slots say much about this slot's; the twin's state carries none of
/// them (its latencies are the twin's own, on the mean fading).
///
/// Per user, after eq. (12)'s values:
///  1. log10 of the last measured gain h_k(t−1) (clipped to [−4, 2], / 2),
///  2. and 3. two moving averages of it (weights 0.3 and 0.05: a few slots
///     and about 20 slots of memory),
///  4. the last measured rate bias minus the twin's estimate of it,
///  5. the slots since the user's last delivered FoV, / 20, at most 1.
/// Each slot's feedback is absorbed once, when a state after it is first
/// written; the averages are part of the learner's checkpoint.
#include <iosfwd>
#include <span>
#include <vector>

#include "dtec/config/agent_config.hpp"
#include "dtec/policy/decision_context.hpp"

namespace dtec::learner {

class FeedbackFeatures {
public:
  static constexpr int kPerUser = 5;

  FeedbackFeatures(StateFeatures kind, int users);
  /// The values appended to eq. (12)'s state: 0 for StateFeatures::kTwin.
  static int dim_for(StateFeatures kind, int users);
  int dim() const { return dim_; }

  /// The features of the state before context.slot(), into `out` (dim()
  /// values); absorbs the last slot's feedback first if it has not been.
  /// A context at slot 0 (a new run) starts them afresh. Allocates nothing.
  void write(const policy::DecisionContext& context, std::span<float> out);

  void save(std::ostream& out) const;
  void load(std::istream& in);

private:
  void absorb(const policy::DecisionContext& context);
  /// Whether any feedback has been absorbed: only a state after slot 0 has any.
  bool seen() const { return next_slot_ > 0; }

  int users_;
  int dim_;
  int next_slot_ = 0;  ///< the slot whose state was last written
  std::vector<double> last_, fast_, slow_, rate_bias_;
};

}  // namespace dtec::learner
