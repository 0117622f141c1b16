#pragma once
/// A sampled mini-batch, gathered into contiguous batch-major buffers.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dtec::replay {

/// B sampled transitions. Sized once (resize, or the first sample()); later
/// samples of the same shape reuse the buffers without allocating.
struct SampleBatch {
  std::size_t batch_size = 0;          ///< B
  std::size_t state_dim = 0;           ///< S
  std::size_t action_dim = 0;          ///< A
  std::vector<std::uint32_t> indices;  ///< B buffer slots, for update_priorities
  std::vector<float> weights;          ///< B importance weights w(m)/max w ∈ (0, 1] (eq. ISweight)
  std::vector<float> states;           ///< B×S, row b = state of sample b
  std::vector<float> actions;          ///< B×A
  std::vector<float> rewards;          ///< B
  std::vector<float> next_states;      ///< B×S
  std::vector<float> terminated;       ///< B, 1.0f where the next state is terminal

  /// Shapes every buffer for B×(S, A); allocates only when growing.
  void resize(std::size_t batch, std::size_t state, std::size_t action) {
    batch_size = batch;
    state_dim = state;
    action_dim = action;
    indices.resize(batch);
    weights.resize(batch);
    states.resize(batch * state);
    actions.resize(batch * action);
    rewards.resize(batch);
    next_states.resize(batch * state);
    terminated.resize(batch);
  }
};

}  // namespace dtec::replay
