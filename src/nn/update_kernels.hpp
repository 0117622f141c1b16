#pragma once
/// Element-wise parameter updates (internal): Adam and the soft target
/// update, shared by BasicAdam::step, polyak_update and the fused
/// BasicMlp::backward_step, so that the fused and the separate paths give
/// the same bits.
#include <cmath>
#include <type_traits>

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

// The kernels below spell out every multiply-add as a fused one (pmadd,
// std::fma): left to the compiler, a·b + c·d may be contracted into an FMA
// one way in one loop and the other way in another, and the fused and the
// separate paths would then differ in the last bit.

/// The chosen kernel path's Adam and soft update on floats (gemm.cpp: the
/// AVX-512 or AVX2 kernel TU, whatever the rest of the build was compiled
/// for); false on the generic path, which runs the Eigen loops below. The
/// kernel paths give the same bits (IEEE square root); the Eigen loop takes
/// Eigen's fast square root (rsqrt and a Newton step), which differs in the
/// last bits and, for 8-lane packets, between CPU vendors.
bool dispatched_adam_step(float* theta, const float* g, float* m, float* v, Eigen::Index n,
                          const AdamCoefficients<float>& c, float* target,
                          const PolyakCoefficients<float>& p);
bool dispatched_polyak(float* target, const float* source, Eigen::Index n,
                       const PolyakCoefficients<float>& c);

/// θ' ← a·θ + b·θ' for one packet or scalar.
template <typename T, typename Scalar>
T blend(const T& a, const T& theta, const T& b, const T& target) {
  if constexpr (std::is_same_v<T, Scalar>) {
    return std::fma(a, theta, b * target);
  } else {
    return Eigen::internal::pmadd(a, theta, Eigen::internal::pmul(b, target));
  }
}

/// θ' ← a·θ + b·θ' over n elements.
template <typename Scalar>
void polyak_kernel(Scalar* target, const Scalar* source, Eigen::Index n,
                   const PolyakCoefficients<Scalar>& c) {
  if constexpr (std::is_same_v<Scalar, float>) {
    if (dispatched_polyak(target, source, n, c)) return;
  }
  namespace ei = Eigen::internal;
  using Packet = typename ei::packet_traits<Scalar>::type;
  constexpr Eigen::Index kSize = ei::packet_traits<Scalar>::size;
  const Packet pa = ei::pset1<Packet>(c.a), pb = ei::pset1<Packet>(c.b);
  const Eigen::Index packed = n / kSize * kSize;
  for (Eigen::Index i = 0; i < packed; i += kSize) {
    ei::pstoreu(target + i, blend<Packet, Scalar>(pa, ei::ploadu<Packet>(source + i), pb,
                                                  ei::ploadu<Packet>(target + i)));
  }
  for (Eigen::Index i = packed; i < n; ++i) {
    target[i] = blend<Scalar, Scalar>(c.a, source[i], c.b, target[i]);
  }
}

/// Adam on n elements and, when target is not null, the soft update of the
/// same elements of the target, in one loop: each of θ, g, m, v (and θ') is
/// read and written once, all streams at a time, where one pass per formula
/// would read m, v and θ again. The step is bound by memory traffic: the
/// parameters, moments and targets of the update's nets are several times
/// the L2 cache.
template <typename Scalar>
void adam_kernel(Scalar* theta, const Scalar* g,
                 Scalar* m, Scalar* v, Eigen::Index n, const AdamCoefficients<Scalar>& c,
                 Scalar* target, const PolyakCoefficients<Scalar>& p) {
  if constexpr (std::is_same_v<Scalar, float>) {
    if (dispatched_adam_step(theta, g, m, v, n, c, target, p)) return;
  }
  namespace ei = Eigen::internal;
  using Packet = typename ei::packet_traits<Scalar>::type;
  constexpr Eigen::Index kSize = ei::packet_traits<Scalar>::size;
  const Packet b1 = ei::pset1<Packet>(c.beta1), g1 = ei::pset1<Packet>(c.g1);
  const Packet b2 = ei::pset1<Packet>(c.beta2), g2 = ei::pset1<Packet>(c.g2);
  const Packet step = ei::pset1<Packet>(c.step_size), isb = ei::pset1<Packet>(c.inv_sqrt_bc2);
  const Packet eps = ei::pset1<Packet>(c.epsilon);
  const Packet pa = ei::pset1<Packet>(p.a), pb = ei::pset1<Packet>(p.b);
  const Eigen::Index packed = n / kSize * kSize;
  for (Eigen::Index i = 0; i < packed; i += kSize) {
    const Packet gr = ei::ploadu<Packet>(g + i);
    // m ← β₁m + (1−β₁)g, v ← β₂v + (1−β₂)g², θ ← θ − α̂·m / (√v·c₂ + ε).
    const Packet mm = ei::pmadd(b1, ei::ploadu<Packet>(m + i), ei::pmul(g1, gr));
    const Packet vv = ei::pmadd(b2, ei::ploadu<Packet>(v + i), ei::pmul(g2, ei::pmul(gr, gr)));
    ei::pstoreu(m + i, mm);
    ei::pstoreu(v + i, vv);
    const Packet th = ei::psub(ei::ploadu<Packet>(theta + i),
                               ei::pdiv(ei::pmul(step, mm), ei::pmadd(ei::psqrt(vv), isb, eps)));
    ei::pstoreu(theta + i, th);
    if (target != nullptr) {
      ei::pstoreu(target + i, blend<Packet, Scalar>(pa, th, pb, ei::ploadu<Packet>(target + i)));
    }
  }
  for (Eigen::Index i = packed; i < n; ++i) {
    const Scalar gr = g[i];
    m[i] = std::fma(c.beta1, m[i], c.g1 * gr);
    v[i] = std::fma(c.beta2, v[i], c.g2 * (gr * gr));
    theta[i] -= c.step_size * m[i] / std::fma(std::sqrt(v[i]), c.inv_sqrt_bc2, c.epsilon);
    if (target != nullptr) target[i] = blend<Scalar, Scalar>(p.a, theta[i], p.b, target[i]);
  }
}

}  // namespace dtec::nn::detail
