#pragma once
/// Nets and Adam state in the checkpoint format (util/archive.hpp).
///
/// Layout (integers and scalars little-endian):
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
#include <string_view>
#include <type_traits>

#include "dtec/nn/adam.hpp"
#include "dtec/nn/mlp.hpp"

namespace dtec::nn {

namespace detail {
template <class T>
inline constexpr bool kIsMlp = false;
template <class S>
inline constexpr bool kIsMlp<BasicMlp<S>> = true;
template <class T>
inline constexpr bool kIsAdam = false;
template <class S>
inline constexpr bool kIsAdam<BasicAdam<S>> = true;
}  // namespace detail

/// A net's state as checkpoint fields, for the state of a component that
/// holds nets: with a bin::ArchiveWriter and a const net, written; with a
/// bin::ArchiveReader and a net, read, checked and committed only once all
/// of it arrived. `name` ("actor") names the net in messages.
template <class A, class Net>
  requires detail::kIsMlp<std::remove_const_t<Net>>
void visit_state(A& archive, std::string_view name, Net& net);

/// The same for Adam's step count and moments.
template <class A, class Optimizer>
  requires detail::kIsAdam<std::remove_const_t<Optimizer>>
void visit_state(A& archive, std::string_view name, Optimizer& adam);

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
