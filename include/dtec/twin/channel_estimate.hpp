#pragma once
/// The DTEC's estimate of each user's channel power gain h_k, learned from
/// the measured gains in the physical feedback (`[twin] channel_estimator`,
/// docs/model.md "The twin's channel estimators"). The paper's twin believes
/// h_k ~ Exp(1) whatever it measures; these estimators are the best
/// model-based twin we compare learning against.
///
/// Each works on the log-gain x = ln h. It predicts the coming slot's log-gain
/// c_k from the past (the estimator's rule) and keeps the last W prediction
/// residuals r = x − c_k, each made before its gain was measured, so the
/// spread it plans with is the one it actually achieved:
///   - last:   c_k = x_k(t−1)
///   - ewma:   c_k = the exponentially weighted mean of x_k up to t−1
///   - fitted: c_k = μ̂_k + â_k·(x_k(t−1) − μ̂_k), an AR(1) fitted by least
///             squares to the window of past log-gains
/// The belief about h_k(t) is exp(c_k + r) with r drawn from the residuals'
/// empirical distribution (Hazen plotting positions, linear between them,
/// tails ∝ h and ∝ 1/h beyond the extreme residuals). Until a user has
/// kMinResiduals residuals, the belief is the paper's Exp(1).
///
/// scored keeps fitted's prediction and residuals, and believes, per user,
/// whichever of fitted's belief and the paper's Exp(1) has predicted that
/// user's measured gains better: each gain is scored, before it is
/// recorded, by the log of both beliefs' densities at it (the prequential
/// log score, a proper scoring rule: the true distribution has the highest
/// expected score), and the differences are summed with a forgetting
/// factor 1 − 1/W. Fitted's belief is believed once that sum is above
/// ln 20 (its likelihood 20 times Exp(1)'s over about the last W slots).
/// Where the channel is the paper's i.i.d. Rayleigh, Exp(1) is the truth
/// and keeps the higher score; where it has memory, fitted's narrower
/// prediction wins within tens of slots.
#include <cstdint>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/model/fading_distribution.hpp"
#include "dtec/util/archive.hpp"

namespace dtec::twin {

class ChannelEstimate final : public model::FadingDistribution {
public:
  /// Residuals a user needs before its own belief replaces Exp(1).
  static constexpr int kMinResiduals = 50;

  /// `config.channel_estimator` must not be kMean (std::invalid_argument).
  ChannelEstimate(int users, const TwinConfig& config);

  /// Back to no measurement.
  void reset();
  /// Records the gains measured after a slot (K values, > 0). Allocates nothing.
  void record(const std::vector<double>& measured_gain);

  double mean(int user) const override;
  double survival(int user, double gain) const override;
  double quantile(int user, double miss_risk) const override;

  /// The twin's point estimate of h_k: the belief's mean.
  double point_gain(int user) const { return mean(user); }
  /// c_k, the predicted log-gain of the coming slot.
  double predicted_log_gain(int user) const { return users_[static_cast<std::size_t>(user)].center; }
  /// Residuals held for `user`.
  int residuals(int user) const { return users_[static_cast<std::size_t>(user)].count; }
  /// Whether `user`'s belief is the estimator's own (not yet Exp(1)'s).
  bool believes_own(int user) const { return believes_own(users_.at(static_cast<std::size_t>(user))); }
  /// scored: the forgetting sum of log(fitted's density) − log(Exp(1)'s)
  /// at `user`'s measured gains (0 for the other estimators).
  double log_score_difference(int user) const {
    return users_.at(static_cast<std::size_t>(user)).log_score_difference;
  }

  void save_state(bin::ArchiveWriter& archive) const;
  void load_state(bin::ArchiveReader& archive);

private:
  struct User {
    std::vector<double> ring;    ///< residuals in arrival order (W)
    std::vector<double> sorted;  ///< the same, sorted (first `count`)
    std::vector<double> history; ///< past log-gains x in arrival order (W, fitted)
    int count = 0, next = 0;     ///< residuals held, next ring slot
    int history_count = 0, history_next = 0;
    double center = 0;           ///< c_k for the coming slot
    double mean_exp_residual = 1;  ///< mean of exp(r) over the residuals
    double log_score_difference = 0;  ///< scored: see log_score_difference()
    bool measured = false;       ///< a gain has been recorded
  };
  bool believes_own(const User& u) const;
  /// scored: log of the fitted belief's density at residual r, in the
  /// log-gain (a Gaussian kernel density of the residuals).
  double fitted_log_density(const User& u, double r) const;
  void predict_next(User& u, double x) const;
  void add_residual(User& u, double r);
  double cdf_of_residual(const User& u, double r) const;
  double residual_at(const User& u, double p) const;
  template <class A, class Self>
  static void visit_state(A& archive, Self& self);

  ChannelEstimator kind_;
  double ewma_weight_;
  int window_;
  std::vector<User> users_;
};

}  // namespace dtec::twin
