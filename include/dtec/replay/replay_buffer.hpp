#pragma once
/// Experience replay for DDPG: uniform (CDDPG), prioritised (PER-CDDPG) and
/// freshness-prioritised (FPER-CDDPG) behind one interface. Knows nothing
/// of networks: it stores float vectors and returns sampled batches.
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <vector>

#include "dtec/replay/min_tree.hpp"
#include "dtec/replay/replay_config.hpp"
#include "dtec/replay/sample_batch.hpp"
#include "dtec/replay/sum_tree.hpp"
#include "dtec/replay/transition_store.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::replay {

/// The replay buffer 𝓜 of Algorithm 1. The variant is chosen by
/// config.kind; the hot path branches on it once per call, not per draw.
/// Prioritised kinds keep p^β1 per slot in a SumTree (sampling) and a
/// MinTree (weight normalisation).
class ReplayBuffer {
public:
  /// Validates `config` (std::invalid_argument) and allocates all storage
  /// for config.capacity transitions of state dimension `state_dim` and
  /// action dimension `action_dim`.
  ReplayBuffer(const ReplayConfig& config, std::size_t state_dim, std::size_t action_dim);

  /// Bytes a buffer of this configuration and these dimensions allocates
  /// (rows, replay counters, and the two trees of the prioritised kinds),
  /// without allocating them: what a run checks before it starts.
  static std::size_t bytes_for(const ReplayConfig& config, std::size_t state_dim,
                               std::size_t action_dim);

  /// The configuration in use.
  const ReplayConfig& config() const { return config_; }
  /// Stored transitions, at most capacity().
  std::size_t size() const { return store_.size(); }
  /// 𝓜 = config.capacity.
  std::size_t capacity() const { return store_.capacity(); }
  /// Read access to the stored rows and replay counters n(m).
  const TransitionStore& store() const { return store_; }

  /// Stores one transition (Algorithm 1, "store ... at index m"), over the
  /// oldest once full; its counter n(m) is reset to 0 and, for the
  /// prioritised kinds, it enters with the largest priority seen so far
  /// (1.0 before any update). Returns the slot m.
  std::size_t add(std::span<const float> state, std::span<const float> action, float reward,
                  std::span<const float> next_state, bool terminated);

  /// Draws `batch_size` slots with replacement into `out` (sized here if its
  /// shape differs; no allocation otherwise): uniform for kUniform, with
  /// P(m) = p^β1/Σp^β1 (eq. probabilityofSE) otherwise; weights are
  /// (M·P(m))^−β2 / max_m' (M·P(m'))^−β2 (eq. ISweight) with M = size(), or
  /// 1 for kUniform. Each appearance in the batch increments n(m).
  /// Throws std::logic_error when empty, std::invalid_argument when
  /// batch_size is 0.
  void sample(std::size_t batch_size, Rng& rng, SampleBatch& out);

  /// Sets the priority of each slot `indices[k]` from its TD error
  /// `td_errors[k]`: p = |δ|+ε2 (eq. priority) for kPrioritized,
  /// p = μ^{n(m)}|δ|+ε3 (eq. freshnessPER) for kFreshness, using the counter
  /// after this batch's increments; no-op for kUniform. A slot listed twice
  /// keeps its last value. The whole batch is checked first: sizes differ →
  /// std::invalid_argument; slot ≥ size() → std::out_of_range; non-finite δ →
  /// std::domain_error naming the entry; then nothing is changed.
  void update_priorities(std::span<const std::uint32_t> indices,
                         std::span<const float> td_errors);

  /// Largest priority p set so far (1.0 initially); new transitions get it.
  double max_priority() const { return max_priority_; }
  /// p^β1 held for `slot` (< size()); 1 for kUniform.
  double sampling_weight_at(std::size_t slot) const;
  /// β2 that the next sample() uses (config.importance_exponent_at(sample_calls())).
  double current_importance_exponent() const {
    return config_.importance_exponent_at(sample_calls_);
  }
  /// Number of sample() calls so far (drives β2 annealing).
  std::uint64_t sample_calls() const { return sample_calls_; }

  /// Writes the full state (rows, size, write index, counters, tree leaves,
  /// max priority, sample count) in the checkpoint format (util/archive.hpp).
  void save(std::ostream& os) const;
  /// Restores what save() wrote. std::runtime_error when the stream is short
  /// or was written with another kind, β1, capacity or dimensions; this
  /// buffer is unchanged then.
  void load(std::istream& is);

  /// The state as checkpoint fields, for save() and load() and for the
  /// state of a component that holds a buffer. Reads in place: a stream that
  /// fails part-way leaves the buffer unusable (load() is all-or-nothing).
  /// `Self` is ReplayBuffer or const ReplayBuffer.
  template <class A, class Self>
  static void visit_state(A& archive, Self& self);

private:
  bool prioritized() const { return config_.kind != ReplayKind::kUniform; }
  void set_priority(std::size_t slot, double priority);

  ReplayConfig config_;
  TransitionStore store_;
  SumTree sum_;  // empty for kUniform
  MinTree min_;  // empty for kUniform
  double max_priority_ = 1.0;
  std::uint64_t sample_calls_ = 0;
  // sample()'s scratch for the prioritised descents (sized by the first
  // sample of a batch size; not state: never saved).
  std::vector<double> queries_;
  std::vector<std::size_t> slots_;
};

}  // namespace dtec::replay
