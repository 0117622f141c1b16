#pragma once
/// Student's t quantile, for the confidence intervals of the reports
/// (reproduce::mean_ci95) and of a learner's deployment gate
/// (learner::DeploymentGate).

#include <span>

namespace dtec {

/// Two-sided 95% quantile of Student's t with `df` degrees of freedom
/// (std::invalid_argument below 1).
double student_t975(int df);

/// The mean of `x` and the half-width of its 95% confidence interval
/// (Student's t); NaN for both without values, NaN half-width with one.
/// Allocates nothing (the deployment gate calls it every round).
struct MeanHalfWidth {
  double mean = 0, ci95 = 0;
};
MeanHalfWidth mean_ci95_of(std::span<const double> x);

}  // namespace dtec
