#pragma once
/// Mean and 95% confidence interval over seeds (Student's t), the statistic
/// every aggregated CSV and the report use.
#include <span>
#include <vector>

#include "dtec/util/student_t.hpp"

namespace dtec::reproduce {

struct MeanCi {
  double mean = 0;
  double ci95 = 0;  ///< half-width; NaN with a single sample
  int n = 0;
  /// The samples, in seed order: verdicts compare two quantities by their
  /// paired differences, seed by seed, not by their separate intervals.
  std::vector<double> samples;

  double lo() const { return mean - ci95; }  ///< NaN where ci95 is
  double hi() const { return mean + ci95; }
};

/// Two-sided 95% quantile of Student's t (util/student_t.hpp).
using dtec::student_t975;

/// mean ± t_{0.975, n-1} · s / √n of the samples.
MeanCi mean_ci95(std::span<const double> samples);

/// a − b, seed by seed, with its mean and 95% CI. std::invalid_argument if
/// the two do not hold the same number of samples (they must come from the
/// same seeds, in the same order).
MeanCi paired_difference(const MeanCi& a, const MeanCi& b);

/// a / b − 1 seed by seed (a relative paired difference, e.g. -0.003 for
/// "0.3% below"); same requirement as paired_difference.
MeanCi paired_relative_difference(const MeanCi& a, const MeanCi& b);

}  // namespace dtec::reproduce
