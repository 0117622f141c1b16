#pragma once
/// Mean and 95% confidence interval over seeds (Student's t), the statistic
/// every aggregated CSV and the report use.
#include <span>

namespace dtec::reproduce {

struct MeanCi {
  double mean = 0;
  double ci95 = 0;  ///< half-width; NaN with a single sample
  int n = 0;
};

/// Two-sided 95% quantile of Student's t with `df` degrees of freedom.
double student_t975(int df);

/// mean ± t_{0.975, n-1} · s / √n of the samples.
MeanCi mean_ci95(std::span<const double> samples);

}  // namespace dtec::reproduce
