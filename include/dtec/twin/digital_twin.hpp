#pragma once
/// The digital twins (docs/model.md): the users' DTs D_k = {N_{k,a}, QoE_k}
/// and the DTEC D_e = {R_k, f_k, hfQoE} with its bias estimates. What the
/// twin cannot know: the current slot's fading gain and the current true
/// biases. It predicts with a gain estimate (E[h] = 1 by default) and the
/// biases it estimated from the previous round's physical feedback, and it
/// holds the distribution of the gain that it believes
/// (model::FadingDistribution, the paper's Rayleigh fading), which the
/// planners that decide on its view price the fading with.
///
/// The twin learns the world only through what a real DTEC receives: the
/// users' attention reports (gaze::AttentionTrace, begin_round) and the
/// physical feedback of each executed slot (record_feedback).
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/gaze/tile_counts.hpp"
#include "dtec/model/fading_distribution.hpp"
#include "dtec/model/fairness.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/twin/channel_estimate.hpp"
#include "dtec/util/archive.hpp"
#include "dtec/world/physical_world.hpp"

namespace dtec::twin {

class DigitalTwin {
public:
  DigitalTwin(const model::SystemParams& params, const TwinConfig& config);

  /// Start of a run: no feedback yet, so the bias estimates are 0.
  void reset();

  /// Algorithm 1, lines 1–2, at the start of round `round`: the users' DTs
  /// receive the round's attention reports (perfect, or lagged) and the
  /// DTEC re-estimates ΔR_k, Δf_k from the previous round's feedback.
  void begin_round(int round, const gaze::AttentionTrace& attention);
  /// The same with the round's reports given: slots_per_round × K counts,
  /// [slot in round · K + user], as round_reports() makes them (a served
  /// DTEC receives them from the headsets).
  void begin_round(int round, std::span<const gaze::TileCounts> reports);
  /// What the users' DTs receive at the start of round `round` from the
  /// users' attention data: their N_{k,a} for each slot of the round,
  /// perfect or lagged by `[twin] attention_lag_slots`.
  void round_reports(int round, const gaze::AttentionTrace& attention,
                     std::span<gaze::TileCounts> out) const;

  /// The twin's N_{k,a}(t) for slot `slot` of the current round.
  const gaze::TileCounts& tiles(int slot, int user) const;

  /// Executes an allocation in the twin for slot `slot`: model::evaluate_slot
  /// under conditions(slot). Allocates nothing.
  void predict(int slot, const model::Allocation& allocation, model::SlotOutcome& out);

  /// What the twin expects of slot `slot` (current round): its N_{k,a}, the
  /// gain estimate for every h_k, the bias estimates as fractions and its
  /// fading distribution. Resizes `out` only if it is not for K users.
  void conditions(int slot, model::SlotConditions& out) const;

  /// Records the physical feedback of one executed slot.
  void record_feedback(const world::Feedback& feedback);

  double rate_bias_estimate(int user) const { return rate_bias_[static_cast<std::size_t>(user)]; }
  double cpu_bias_estimate(int user) const { return cpu_bias_[static_cast<std::size_t>(user)]; }
  /// The twin's point estimate of h_k: channel_gain_estimate for the paper's
  /// twin, the channel estimator's mean otherwise.
  double channel_gain_estimate(int user) const {
    return estimate_ ? estimate_->point_gain(user) : config_.channel_gain_estimate;
  }
  /// The distribution of h_k the twin believes: the paper's Exp(1), or the
  /// channel estimator's (`[twin] channel_estimator`, channel_estimate.hpp).
  const model::FadingDistribution& fading() const {
    return estimate_ ? static_cast<const model::FadingDistribution&>(*estimate_) : fading_;
  }
  /// Effective rate (1 − ρ̂_R,k)·R_k and CPU (1 − ρ̂_f,k)·f_k the twin
  /// expects (model::effective_amount).
  double expected_rate_bps(int user, double bandwidth_hz) const;
  double expected_cpu_hz(int user, double cpu_hz) const;

  int round_first_slot() const { return round_first_slot_; }

  /// Full state (the round's tiles, the estimates and the round's feedback
  /// so far) as checkpoint fields (util/archive.hpp), each checked on
  /// reading; expects a twin of the same configuration.
  /// kStateVersion is their format version (a checkpoint section's): raise
  /// it when a field is added, removed or changes meaning. A channel
  /// estimator's fields follow the twin's own when `[twin] channel_estimator`
  /// is not "mean" (the configuration is part of the checkpoint).
  static constexpr std::uint32_t kStateVersion = 1;
  void save_state(bin::ArchiveWriter& archive) const;
  void load_state(bin::ArchiveReader& archive);

private:
  template <class A, class Self>
  static void visit_state(A& archive, Self& self);
  void begin_round_reported(int round);

  const model::SystemParams& params_;
  TwinConfig config_;
  model::RayleighFading fading_;
  std::unique_ptr<ChannelEstimate> estimate_;  ///< null for the paper's twin (mean)
  int round_first_slot_ = 0;
  std::vector<gaze::TileCounts> round_tiles_;  ///< [slot in round · K + user]
  std::vector<double> rate_bias_, cpu_bias_;   ///< ρ̂_R,k, ρ̂_f,k
  std::vector<double> rate_sum_, cpu_sum_;     ///< this round's feedback
  int feedback_count_ = 0;
  model::SlotConditions conditions_;  ///< predict()'s scratch, sized for K
};

}  // namespace dtec::twin
