#pragma once
/// Binary save/load of nets and Adam state for checkpoints.
///
/// Format (all integers and scalars little-endian, whatever the host):
///   net:  "DTECMLP\0", u32 version (1), u32 sizeof(Scalar), u32 output
///         activation, u32 count of layer sizes, u64 × count sizes, then per
///         layer W (column-major) and b.
///   Adam: "DTECADAM", u32 version (1), u32 sizeof(Scalar), u32 layers,
///         u64 × 2 × layers (rows, cols of each W), u64 t, then per layer
///         m_W, m_b, v_W, v_b. Hyper-parameters are configuration, not state,
///         and are not saved.
/// Loading checks every header field against the object loaded into and
/// throws std::runtime_error naming the first mismatch (or a truncated
/// stream); the object is left unchanged on any error.
#include <istream>
#include <ostream>

#include "dtec/nn/adam.hpp"
#include "dtec/nn/mlp.hpp"

namespace dtec::nn {

/// Writes `net`'s shape and parameters. Throws std::runtime_error if the
/// stream fails.
template <typename Scalar>
void save(std::ostream& out, const BasicMlp<Scalar>& net);

/// Reads parameters saved by save() into `net`, which must have the saved
/// layer sizes, output activation and scalar type.
template <typename Scalar>
void load(std::istream& in, BasicMlp<Scalar>& net);

/// Writes Adam's step count and moments.
template <typename Scalar>
void save(std::ostream& out, const BasicAdam<Scalar>& adam);

/// Reads Adam state saved by save() into `adam`, which must have the saved
/// shapes and scalar type.
template <typename Scalar>
void load(std::istream& in, BasicAdam<Scalar>& adam);

extern template void save<float>(std::ostream&, const BasicMlp<float>&);
extern template void save<double>(std::ostream&, const BasicMlp<double>&);
extern template void load<float>(std::istream&, BasicMlp<float>&);
extern template void load<double>(std::istream&, BasicMlp<double>&);
extern template void save<float>(std::ostream&, const BasicAdam<float>&);
extern template void save<double>(std::ostream&, const BasicAdam<double>&);
extern template void load<float>(std::istream&, BasicAdam<float>&);
extern template void load<double>(std::istream&, BasicAdam<double>&);

}  // namespace dtec::nn
