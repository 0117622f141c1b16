#include "dtec/twin/channel_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dtec::twin {
namespace {

constexpr double kMinGain = 1e-300;  // a measured 0 would be ln 0 = −∞
/// scored: the evidence that moves a user's belief to fitted's, ln 20.
const double kScoredEvidence = std::log(20.0);
/// scored: kernels beyond this many bandwidths are not summed.
constexpr double kKernelReach = 8.0;

/// Log of the paper's Exp(1) density of the log-gain x = ln h: the density
/// of h, e^{−h}, times dh/dx = h.
double rayleigh_log_density(double x) { return x - std::exp(x); }

/// The least-squares AR(1) of a window of log-gains (in arrival order from
/// `first`, wrapping): mean μ and lag-one coefficient a, clamped to keep the
/// prediction stable.
void fit_ar1(const std::vector<double>& ring, int count, int first, double& mu, double& a) {
  const auto n = static_cast<std::size_t>(count);
  const auto w = ring.size();
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += ring[(first + i) % w];
  mu = sum / static_cast<double>(n);
  double num = 0, den = 0;
  double prev = ring[first % w] - mu;
  for (std::size_t i = 1; i < n; ++i) {
    const double cur = ring[(first + i) % w] - mu;
    num += prev * cur;
    den += prev * prev;
    prev = cur;
  }
  a = den > 0 ? std::clamp(num / den, -0.99, 0.99) : 0.0;
}

}  // namespace

ChannelEstimate::ChannelEstimate(int users, const TwinConfig& config)
    : kind_(config.channel_estimator),
      ewma_weight_(config.channel_ewma_weight),
      window_(config.channel_window_slots) {
  if (kind_ == ChannelEstimator::kMean) {
    throw std::invalid_argument("ChannelEstimate: the mean estimator has no estimate to keep");
  }
  users_.resize(static_cast<std::size_t>(users));
  for (User& u : users_) {
    u.ring.assign(static_cast<std::size_t>(window_), 0.0);
    u.sorted.assign(static_cast<std::size_t>(window_), 0.0);
    u.history.assign(static_cast<std::size_t>(window_), 0.0);
  }
  reset();
}

void ChannelEstimate::reset() {
  for (User& u : users_) {
    std::fill(u.ring.begin(), u.ring.end(), 0.0);
    std::fill(u.sorted.begin(), u.sorted.end(), 0.0);
    std::fill(u.history.begin(), u.history.end(), 0.0);
    u.count = u.next = u.history_count = u.history_next = 0;
    u.center = 0;
    u.mean_exp_residual = 1;
    u.log_score_difference = 0;
    u.measured = false;
  }
}

void ChannelEstimate::record(const std::vector<double>& measured_gain) {
  for (std::size_t k = 0; k < users_.size(); ++k) {
    User& u = users_[k];
    const double x = std::log(std::max(measured_gain[k], kMinGain));
    // The residual of the prediction made before this gain was measured.
    if (u.measured) {
      const double r = x - u.center;
      if (kind_ == ChannelEstimator::kScored && u.count >= kMinResiduals) {
        // Both beliefs scored at this gain before it joins the residuals.
        const double forget = 1.0 - 1.0 / window_;
        u.log_score_difference = forget * u.log_score_difference + fitted_log_density(u, r) -
                                 rayleigh_log_density(x);
      }
      add_residual(u, r);
    }
    u.history[static_cast<std::size_t>(u.history_next)] = x;
    u.history_next = (u.history_next + 1) % window_;
    u.history_count = std::min(u.history_count + 1, window_);
    predict_next(u, x);
    u.measured = true;
  }
}

void ChannelEstimate::predict_next(User& u, double x) const {
  switch (kind_) {
    case ChannelEstimator::kLast: u.center = x; return;
    case ChannelEstimator::kEwma:
      u.center = u.measured ? u.center + ewma_weight_ * (x - u.center) : x;
      return;
    case ChannelEstimator::kFitted:
    case ChannelEstimator::kScored: {
      if (u.history_count < 3) {
        u.center = x;
        return;
      }
      const int first = (u.history_next - u.history_count + window_) % window_;
      double mu = 0, a = 0;
      fit_ar1(u.history, u.history_count, first, mu, a);
      u.center = mu + a * (x - mu);
      return;
    }
    case ChannelEstimator::kMean: break;
  }
  throw std::logic_error("ChannelEstimate: an estimator without a rule");
}

void ChannelEstimate::add_residual(User& u, double r) {
  const auto n = static_cast<std::ptrdiff_t>(u.count);
  auto* s = u.sorted.data();
  if (u.count == window_) {
    // The oldest residual leaves the sorted window.
    const double old = u.ring[static_cast<std::size_t>(u.next)];
    double* at = std::lower_bound(s, s + n, old);
    std::move(at + 1, s + n, at);
    --u.count;
  }
  double* at = std::upper_bound(s, s + u.count, r);
  std::move_backward(at, s + u.count, s + u.count + 1);
  *at = r;
  ++u.count;
  u.ring[static_cast<std::size_t>(u.next)] = r;
  u.next = (u.next + 1) % window_;
  // Mean of exp(r), recomputed (W terms) rather than updated, so that no
  // rounding drift accumulates over a long run.
  double sum = 0;
  for (int i = 0; i < u.count; ++i) sum += std::exp(s[i]);
  u.mean_exp_residual = sum / u.count;
}

double ChannelEstimate::cdf_of_residual(const User& u, double r) const {
  const double n = u.count;
  const double* s = u.sorted.data();
  const double tail = 0.5 / n;  // Hazen: F(s_i) = (i + 1/2) / n
  if (r <= s[0]) return tail * std::exp(r - s[0]);
  if (r >= s[u.count - 1]) return 1.0 - tail * std::exp(s[u.count - 1] - r);
  const double* hi = std::upper_bound(s, s + u.count, r);
  const double* lo = hi - 1;
  const double frac = (r - *lo) / (*hi - *lo);
  return (static_cast<double>(lo - s) + 0.5 + frac) / n;
}

double ChannelEstimate::residual_at(const User& u, double p) const {
  const double n = u.count;
  const double* s = u.sorted.data();
  const double tail = 0.5 / n;
  if (p <= tail) {
    if (p <= 0) return -std::numeric_limits<double>::infinity();
    return s[0] + std::log(p / tail);
  }
  if (p >= 1.0 - tail) return s[u.count - 1] - std::log((1.0 - p) / tail);
  const double pos = p * n - 0.5;
  const auto i = static_cast<int>(std::floor(pos));
  const double frac = pos - i;
  return s[i] + frac * (s[i + 1] - s[i]);
}

bool ChannelEstimate::believes_own(const User& u) const {
  if (u.count < kMinResiduals) return false;
  return kind_ != ChannelEstimator::kScored || u.log_score_difference > kScoredEvidence;
}

double ChannelEstimate::fitted_log_density(const User& u, double r) const {
  // Silverman's bandwidth, 0.9 min(sd, IQR/1.34) n^(−1/5): the empirical
  // distribution smoothed, since its own piecewise-linear density would be
  // scored by its spacings' noise rather than by its fit.
  const int n = u.count;
  const double* s = u.sorted.data();
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    sum += s[i];
    sum2 += s[i] * s[i];
  }
  const double mean = sum / n;
  const double sd = std::sqrt(std::max(sum2 / n - mean * mean, 0.0));
  const double iqr = s[(3 * n) / 4] - s[n / 4];
  double h = 0.9 * std::min(sd, iqr / 1.34) * std::pow(n, -0.2);
  if (!(h > 1e-6)) h = std::max(0.9 * sd * std::pow(n, -0.2), 1e-6);
  // log Σ φ((r − s_i)/h) / (n h) over the residuals within reach, written
  // relative to the nearest one's term so that a far gain's log is finite
  // (it is then that term's alone).
  const double* lo = std::lower_bound(s, s + n, r - kKernelReach * h);
  const double* hi = std::upper_bound(s, s + n, r + kKernelReach * h);
  const double* above = std::lower_bound(s, s + n, r);
  double nearest_z = std::numeric_limits<double>::infinity();
  if (above < s + n) nearest_z = (*above - r) / h;
  if (above > s) nearest_z = std::min(nearest_z, (r - *(above - 1)) / h);
  double terms = 1;  // the nearest one's, when none is within reach
  if (lo < hi) {
    terms = 0;
    for (const double* p = lo; p < hi; ++p) {
      const double z = (r - *p) / h;
      terms += std::exp(-0.5 * (z * z - nearest_z * nearest_z));
    }
  }
  return -0.5 * nearest_z * nearest_z + std::log(terms) -
         0.5 * std::log(2 * std::numbers::pi) - std::log(n * h);
}

double ChannelEstimate::mean(int user) const {
  const User& u = users_.at(static_cast<std::size_t>(user));
  if (!believes_own(u)) return model::rayleigh_fading().mean(user);
  return std::exp(u.center) * u.mean_exp_residual;
}

double ChannelEstimate::survival(int user, double gain) const {
  const User& u = users_.at(static_cast<std::size_t>(user));
  if (!believes_own(u)) return model::rayleigh_fading().survival(user, gain);
  if (!(gain > 0)) return 1.0;
  if (std::isinf(gain)) return 0.0;
  return 1.0 - cdf_of_residual(u, std::log(gain) - u.center);
}

double ChannelEstimate::quantile(int user, double miss_risk) const {
  if (!(miss_risk >= 0 && miss_risk < 1)) {
    throw std::invalid_argument("ChannelEstimate::quantile: miss risk " +
                                std::to_string(miss_risk) + " is outside [0, 1)");
  }
  const User& u = users_.at(static_cast<std::size_t>(user));
  if (!believes_own(u)) return model::rayleigh_fading().quantile(user, miss_risk);
  return std::exp(u.center + residual_at(u, miss_risk));
}

template <class A, class Self>
void ChannelEstimate::visit_state(A& a, Self& self) {
  const long long w = self.window_;
  for (auto& user : self.users_) {
    User u = user;
    std::int32_t count = u.count, next = u.next, hcount = u.history_count, hnext = u.history_next;
    std::uint8_t measured = u.measured ? 1 : 0;
    a.field("channel estimate residuals", u.ring, bin::exactly(w));
    a.field("channel estimate residuals", u.sorted, bin::exactly(w));
    a.field("channel estimate history", u.history, bin::exactly(w));
    a.field("channel estimate", count);
    a.field("channel estimate", next);
    a.field("channel estimate", hcount);
    a.field("channel estimate", hnext);
    a.field("channel estimate", u.center);
    a.field("channel estimate", u.mean_exp_residual);
    a.field("channel estimate", measured);
    // scored's evidence; the other estimators' format is as before it.
    if (self.kind_ == ChannelEstimator::kScored) {
      a.field("channel estimate score", u.log_score_difference);
    }
    if constexpr (A::kReading) {
      if (count < 0 || count > w || next < 0 || next >= w || hcount < 0 || hcount > w ||
          hnext < 0 || hnext >= w || measured > 1) {
        a.fail("the channel estimate's counters are out of range");
      }
      if (!bin::all_finite(u.ring) || !bin::all_finite(u.sorted) || !bin::all_finite(u.history) ||
          !std::isfinite(u.center) || !(u.mean_exp_residual > 0) ||
          !std::isfinite(u.log_score_difference)) {
        a.fail("the channel estimate holds a non-finite value");
      }
      if (!std::is_sorted(u.sorted.begin(), u.sorted.begin() + count)) {
        a.fail("the channel estimate's sorted residuals are not sorted");
      }
      u.count = count;
      u.next = next;
      u.history_count = hcount;
      u.history_next = hnext;
      u.measured = measured != 0;
      user = u;
    }
  }
}

void ChannelEstimate::save_state(bin::ArchiveWriter& archive) const { visit_state(archive, *this); }
void ChannelEstimate::load_state(bin::ArchiveReader& archive) { visit_state(archive, *this); }

}  // namespace dtec::twin
