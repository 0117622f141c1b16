#pragma once
/// Element-wise parameter updates (internal): Adam and the soft target
/// update, shared by BasicAdam::step, polyak_update and the fused
/// BasicMlp::backward_step, so that the fused and the separate paths give
/// the same bits.
#include <algorithm>

#include <Eigen/Core>

namespace dtec::nn::detail {

/// One Adam step's coefficients (computed once per step in double, see
/// adam.cpp), rounded to the scalar type.
template <typename Scalar>
struct AdamCoefficients {
  Scalar beta1, beta2;
  Scalar g1;            ///< (1 − β₁)·s, s the clipping scale
  Scalar g2;            ///< (1 − β₂)·s²
  Scalar step_size;     ///< α / (1 − β₁ᵗ)
  Scalar inv_sqrt_bc2;  ///< 1 / √(1 − β₂ᵗ)
  Scalar epsilon;
};

/// Coefficients of θ' ← a·θ + b·θ' (a = τ, b = 1 − τ).
template <typename Scalar>
struct PolyakCoefficients {
  Scalar a, b;
};

/// Elements per chunk of the fused loops: the five arrays of a chunk (θ, g,
/// m, v, θ') take 5 · 4 KiB of the 48 KiB L1 in float. A multiple of every
/// packet size, so that chunks of an aligned tensor start aligned and
/// split into the same packets as the whole tensor would.
inline constexpr Eigen::Index kUpdateChunk = 1024;

/// θ' ← a·θ + b·θ' over n elements.
template <typename Scalar>
void polyak_kernel(Scalar* target, const Scalar* source, Eigen::Index n,
                   const PolyakCoefficients<Scalar>& c) {
  using Array = Eigen::Array<Scalar, Eigen::Dynamic, 1>;
  for (Eigen::Index i0 = 0; i0 < n; i0 += kUpdateChunk) {
    const Eigen::Index len = std::min(kUpdateChunk, n - i0);
    Eigen::Map<Array> t(target + i0, len);
    const Eigen::Map<const Array> s(source + i0, len);
    t = c.a * s + c.b * t;
  }
}

/// Adam on n elements, then (when target is not null) the soft update of
/// the same elements of the target: one pass over memory, chunk by chunk,
/// instead of one pass per formula. Bound by memory traffic, not by the
/// arithmetic: θ, g, m, v (and θ') are each read and written once.
template <typename Scalar>
void adam_kernel(Scalar* theta, const Scalar* g, Scalar* m, Scalar* v, Eigen::Index n,
                 const AdamCoefficients<Scalar>& c, Scalar* target,
                 const PolyakCoefficients<Scalar>& p) {
  using Array = Eigen::Array<Scalar, Eigen::Dynamic, 1>;
  for (Eigen::Index i0 = 0; i0 < n; i0 += kUpdateChunk) {
    const Eigen::Index len = std::min(kUpdateChunk, n - i0);
    Eigen::Map<Array> th(theta + i0, len);
    const Eigen::Map<const Array> gr(g + i0, len);
    Eigen::Map<Array> mm(m + i0, len);
    Eigen::Map<Array> vv(v + i0, len);
    mm = c.beta1 * mm + c.g1 * gr;
    vv = c.beta2 * vv + c.g2 * gr.square();
    th -= c.step_size * mm / (vv.sqrt() * c.inv_sqrt_bc2 + c.epsilon);
    if (target != nullptr) {
      Eigen::Map<Array> t(target + i0, len);
      t = p.a * th + p.b * t;
    }
  }
}

}  // namespace dtec::nn::detail
