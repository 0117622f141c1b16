#include "dtec/nn/loss.hpp"

#include <stdexcept>
#include <string>

namespace dtec::nn {

template <typename Scalar>
double weighted_squared_error(const Eigen::Ref<const MatrixX<Scalar>>& prediction,
                              const Eigen::Ref<const MatrixX<Scalar>>& target,
                              const Eigen::Ref<const VectorX<Scalar>>& weights,
                              MatrixX<Scalar>& d_prediction) {
  const Eigen::Index n = prediction.cols();
  if (n < 1 || target.rows() != prediction.rows() || target.cols() != n || weights.size() != n) {
    throw std::invalid_argument(
        "weighted_squared_error: prediction " + std::to_string(prediction.rows()) + " x " +
        std::to_string(n) + ", target " + std::to_string(target.rows()) + " x " +
        std::to_string(target.cols()) + ", weights " + std::to_string(weights.size()) +
        " (need equal shapes, one weight per column, at least one column)");
  }
  d_prediction.resize(prediction.rows(), n);
  double loss = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    d_prediction.col(j) = prediction.col(j) - target.col(j);
    loss += static_cast<double>(weights[j]) * static_cast<double>(d_prediction.col(j).squaredNorm());
    d_prediction.col(j) *= Scalar(2) * weights[j] / Scalar(n);
  }
  return loss / static_cast<double>(n);
}

template double weighted_squared_error<float>(const Eigen::Ref<const MatrixX<float>>&,
                                              const Eigen::Ref<const MatrixX<float>>&,
                                              const Eigen::Ref<const VectorX<float>>&,
                                              MatrixX<float>&);
template double weighted_squared_error<double>(const Eigen::Ref<const MatrixX<double>>&,
                                               const Eigen::Ref<const MatrixX<double>>&,
                                               const Eigen::Ref<const VectorX<double>>&,
                                               MatrixX<double>&);

}  // namespace dtec::nn
