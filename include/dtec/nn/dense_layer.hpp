#pragma once
/// One dense (affine) layer's tensors, and the matrix types of the module.
#include <Eigen/Core>

namespace dtec::nn {

/// Dynamic column-major matrix of the module's scalar type.
template <typename Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

/// Dynamic column vector of the module's scalar type.
template <typename Scalar>
using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

/// Tensors of one affine map z = W·x + b with W of shape out × in. The same
/// struct holds a layer's parameters, their gradients and Adam's moments, so
/// every per-parameter operation (update, copy, check, save) is one loop over
/// layers with the same shapes.
template <typename Scalar>
struct BasicDenseLayer {
  MatrixX<Scalar> weight;  ///< W, out × in (column-major)
  VectorX<Scalar> bias;    ///< b, length out
};

}  // namespace dtec::nn
