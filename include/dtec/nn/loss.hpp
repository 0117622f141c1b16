#pragma once
/// Regression loss with per-sample weights (a critic's TD loss with
/// importance-sampling weights).
#include <Eigen/Core>

#include "dtec/nn/dense_layer.hpp"

namespace dtec::nn {

/// L = (1/n) Σ_i w_i Σ_j (ŷ_ji − y_ji)² over the n columns (samples) of
/// `prediction` ŷ and `target` y (same shape; `weights` has length n).
/// Writes ∂L/∂ŷ = (2/n)·w_i·(ŷ_ji − y_ji) into d_prediction (resized to the
/// prediction's shape: size it once to stay allocation-free) and returns L,
/// summed in double. Throws std::invalid_argument on a shape mismatch.
template <typename Scalar>
double weighted_squared_error(const Eigen::Ref<const MatrixX<Scalar>>& prediction,
                              const Eigen::Ref<const MatrixX<Scalar>>& target,
                              const Eigen::Ref<const VectorX<Scalar>>& weights,
                              MatrixX<Scalar>& d_prediction);

extern template double weighted_squared_error<float>(const Eigen::Ref<const MatrixX<float>>&,
                                                     const Eigen::Ref<const MatrixX<float>>&,
                                                     const Eigen::Ref<const VectorX<float>>&,
                                                     MatrixX<float>&);
extern template double weighted_squared_error<double>(const Eigen::Ref<const MatrixX<double>>&,
                                                      const Eigen::Ref<const MatrixX<double>>&,
                                                      const Eigen::Ref<const VectorX<double>>&,
                                                      MatrixX<double>&);

}  // namespace dtec::nn
