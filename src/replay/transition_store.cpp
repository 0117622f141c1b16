#include "dtec/replay/transition_store.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "binary_io.hpp"

namespace dtec::replay {

namespace {
void check_size(std::size_t got, std::size_t expected, const char* name) {
  if (got != expected)
    throw std::invalid_argument(std::string("TransitionStore::write: ") + name + " has size " +
                                std::to_string(got) + ", expected " + std::to_string(expected));
}
}  // namespace

TransitionStore::TransitionStore(std::size_t capacity, std::size_t state_dim,
                                 std::size_t action_dim)
    : capacity_(capacity),
      state_dim_(state_dim),
      action_dim_(action_dim),
      width_(2 * state_dim + action_dim + 2) {
  if (capacity == 0) throw std::invalid_argument("TransitionStore: capacity must be >= 1");
  if (state_dim == 0) throw std::invalid_argument("TransitionStore: state_dim must be >= 1");
  if (action_dim == 0) throw std::invalid_argument("TransitionStore: action_dim must be >= 1");
  data_.assign(capacity_ * width_, 0.0f);
  replay_counts_.assign(capacity_, 0);
}

std::size_t TransitionStore::write(std::span<const float> state, std::span<const float> action,
                                   float reward, std::span<const float> next_state,
                                   bool terminated) {
  check_size(state.size(), state_dim_, "state");
  check_size(action.size(), action_dim_, "action");
  check_size(next_state.size(), state_dim_, "next_state");
  const std::size_t slot = next_;
  float* row = data_.data() + slot * width_;
  row = std::copy(state.begin(), state.end(), row);
  row = std::copy(action.begin(), action.end(), row);
  *row++ = reward;
  row = std::copy(next_state.begin(), next_state.end(), row);
  *row = terminated ? 1.0f : 0.0f;
  replay_counts_[slot] = 0;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  return slot;
}

void TransitionStore::save(std::ostream& os) const {
  binary::write<std::uint64_t>(os, capacity_);
  binary::write<std::uint64_t>(os, state_dim_);
  binary::write<std::uint64_t>(os, action_dim_);
  binary::write<std::uint64_t>(os, size_);
  binary::write<std::uint64_t>(os, next_);
  binary::write_array(os, std::span<const float>(data_).first(size_ * width_));
  binary::write_array(os, std::span<const std::uint32_t>(replay_counts_).first(size_));
}

void TransitionStore::load(std::istream& is) {
  binary::expect_u64(is, capacity_, "transition capacity");
  binary::expect_u64(is, state_dim_, "state_dim");
  binary::expect_u64(is, action_dim_, "action_dim");
  const auto size = binary::read<std::uint64_t>(is, "transition count");
  const auto next = binary::read<std::uint64_t>(is, "write index");
  // A ring buffer fills slots 0, 1, ... in order, so until it is full the
  // write index equals the size.
  if (size > capacity_ || next >= capacity_ || (size < capacity_ && next != size))
    throw std::runtime_error("replay checkpoint: inconsistent transition count " +
                             std::to_string(size) + " and write index " + std::to_string(next) +
                             " for capacity " + std::to_string(capacity_));
  // Straight into the preallocated rows: a copy would double the memory of
  // a large buffer, and ReplayBuffer::load already loads into a fresh one.
  binary::read_array(is, std::span<float>(data_).first(size * width_), "transition rows");
  binary::read_array(is, std::span<std::uint32_t>(replay_counts_).first(size), "replay counters");
  size_ = size;
  next_ = next;
}

}  // namespace dtec::replay
