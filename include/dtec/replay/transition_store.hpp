#pragma once
/// Ring buffer of transitions in one preallocated row-major float matrix.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace dtec::replay {

/// Capacity M rows, each [state (S), action (A), reward (1), next_state (S),
/// terminated (1)], plus a replay counter n(m) per row (eq. freshnessPER).
/// Writes go to a ring-buffer index: once full, the oldest row is
/// overwritten. Only `terminated` is stored: truncation (the end of a round)
/// is bootstrapped through, so it never reaches the buffer.
class TransitionStore {
public:
  /// M = `capacity` ≥ 1 rows of dimension S = `state_dim` ≥ 1, A = `action_dim` ≥ 1
  /// (std::invalid_argument otherwise). Allocates everything once; a row's
  /// memory is touched first when it is written, so the rows not yet
  /// written take no physical memory (a server's 64 learners each reserve
  /// megabytes they fill over hours), and none is ever read.
  TransitionStore(std::size_t capacity, std::size_t state_dim, std::size_t action_dim);
  /// Copies the rows written (and the counters).
  TransitionStore(const TransitionStore& other);
  TransitionStore& operator=(const TransitionStore& other);
  TransitionStore(TransitionStore&&) noexcept = default;
  TransitionStore& operator=(TransitionStore&&) noexcept = default;

  /// M, the number of rows.
  std::size_t capacity() const { return capacity_; }
  /// Number of rows written so far, at most M.
  std::size_t size() const { return size_; }
  /// Row the next write() goes to.
  std::size_t next_slot() const { return next_; }
  /// S.
  std::size_t state_dim() const { return state_dim_; }
  /// A.
  std::size_t action_dim() const { return action_dim_; }
  /// Floats per row: 2S + A + 2.
  std::size_t row_width() const { return width_; }

  /// Writes one transition at next_slot() and resets its replay counter to
  /// 0 (Algorithm 1, line "reset the counter"); returns the slot. Spans must
  /// have sizes S, A, S (std::invalid_argument otherwise).
  std::size_t write(std::span<const float> state, std::span<const float> action, float reward,
                    std::span<const float> next_state, bool terminated);

  /// Whole row i (i < size()).
  std::span<const float> row(std::size_t i) const {
    return {data_.get() + i * width_, width_};
  }
  /// State of row i (S values).
  std::span<const float> state(std::size_t i) const { return row(i).subspan(0, state_dim_); }
  /// Action of row i (A values).
  std::span<const float> action(std::size_t i) const {
    return row(i).subspan(state_dim_, action_dim_);
  }
  /// Reward of row i.
  float reward(std::size_t i) const { return row(i)[state_dim_ + action_dim_]; }
  /// Next state of row i (S values).
  std::span<const float> next_state(std::size_t i) const {
    return row(i).subspan(state_dim_ + action_dim_ + 1, state_dim_);
  }
  /// 1.0f when the transition ended in a terminal state, else 0.0f.
  float terminated(std::size_t i) const { return row(i)[width_ - 1]; }

  /// n(m): how many times row i was replayed since it was written.
  std::uint32_t replay_count(std::size_t i) const { return replay_counts_[i]; }
  /// n(m) ← n(m) + 1 (saturating at 2^32 − 1, where μ^n is 0 anyway).
  void count_replay(std::size_t i) {
    if (replay_counts_[i] != UINT32_MAX) ++replay_counts_[i];
  }

  /// The checkpoint state (util/archive.hpp): capacity and dimensions
  /// (checked), size, write index, the first size() rows and counters. On
  /// reading, std::runtime_error when the stream is short or its capacity or
  /// dimensions differ from this store's; a mismatch in the header changes
  /// nothing, a stream that ends inside the rows leaves the size as it was
  /// but the rows' contents unspecified (ReplayBuffer::load is
  /// all-or-nothing). `Self` is TransitionStore or const TransitionStore.
  template <class A, class Self>
  static void visit_state(A& archive, Self& self);

private:
  std::size_t capacity_;
  std::size_t state_dim_;
  std::size_t action_dim_;
  std::size_t width_;
  std::size_t size_ = 0;
  std::size_t next_ = 0;
  std::unique_ptr<float[]> data_;             // capacity × width, row-major; rows < size_ set
  std::vector<std::uint32_t> replay_counts_;  // capacity
};

}  // namespace dtec::replay
