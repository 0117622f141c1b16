#pragma once
/// Student's t quantile, for the confidence intervals of the reports
/// (reproduce::mean_ci95) and of a learner's deployment gate
/// (learner::DeploymentGate).

namespace dtec {

/// Two-sided 95% quantile of Student's t with `df` degrees of freedom
/// (std::invalid_argument below 1).
double student_t975(int df);

}  // namespace dtec
