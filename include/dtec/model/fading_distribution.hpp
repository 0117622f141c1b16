#pragma once
/// The distribution of each user's channel power gain h_k in the slot about
/// to execute, as a controller knows it: what turns an allocation's delivery
/// threshold h*_k into a delivery probability (model::delivery_probability)
/// and a miss risk into the gain to plan for (the risk planners).
///
/// The world's channel process (world::ChannelProcess) says from which
/// distribution, given the past, the current slot's gains came (the causal
/// bound plans on it); the digital twin holds the one it believes (dt-opt
/// and the learners plan on that). The paper's channel is Rayleigh fading, h_k ~ Exp(1)
/// independently every slot: RayleighFading. A distribution conditioned on
/// the last measured gain (a correlated channel) implements the same
/// interface with per-user parameters that its owner updates from the
/// feedback; the users are why every member takes one.
namespace dtec::model {

class FadingDistribution {
public:
  virtual ~FadingDistribution() = default;
  /// E[h_k].
  virtual double mean(int user) const = 0;
  /// P(h_k ≥ gain) for gain ≥ 0 (gain = +∞ gives 0).
  virtual double survival(int user, double gain) const = 0;
  /// The gain that h_k stays above with probability 1 − miss_risk, so that
  /// an allocation delivered at it misses with probability at most
  /// miss_risk. miss_risk in [0, 1); std::invalid_argument otherwise.
  virtual double quantile(int user, double miss_risk) const = 0;
};

/// Rayleigh fading with unit-mean power gain: h_k ~ Exp(1) for every user,
/// S(h) = exp(−h), quantile −ln(1 − q).
class RayleighFading final : public FadingDistribution {
public:
  double mean(int) const override { return 1.0; }
  double survival(int, double gain) const override;
  double quantile(int, double miss_risk) const override;
};

/// The paper's distribution, one shared instance: SlotConditions' default.
const FadingDistribution& rayleigh_fading();

}  // namespace dtec::model
