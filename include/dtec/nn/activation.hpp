#pragma once
/// Output activations of an Mlp. Hidden layers are always ReLU; only the
/// last layer's activation is a choice, because that is what differs between
/// a bounded actor (tanh, sigmoid) and an unbounded critic (identity).
#include <cstdint>

namespace dtec::nn {

/// Activation of an Mlp's last layer. The values are part of the checkpoint
/// format (serialize.hpp): never renumber them.
enum class Activation : std::uint32_t {
  kIdentity = 0,  ///< y = z (critic: Q is unbounded)
  kTanh = 1,      ///< y = tanh z ∈ (−1, 1) (actor with symmetric bounds)
  kSigmoid = 2,   ///< y = 1 / (1 + e^(−z)) ∈ (0, 1) (actor with [0, 1] bounds)
};

/// Lower-case name ("identity", "tanh", "sigmoid") for messages.
const char* to_string(Activation activation);

}  // namespace dtec::nn
