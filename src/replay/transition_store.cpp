#include "dtec/replay/transition_store.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dtec/util/archive.hpp"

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
  // Default-initialised: left untouched (a large block is mapped on demand).
  data_.reset(new float[capacity_ * width_]);
  replay_counts_.assign(capacity_, 0);
}

TransitionStore::TransitionStore(const TransitionStore& other)
    : capacity_(other.capacity_),
      state_dim_(other.state_dim_),
      action_dim_(other.action_dim_),
      width_(other.width_),
      size_(other.size_),
      next_(other.next_),
      data_(new float[other.capacity_ * other.width_]),
      replay_counts_(other.replay_counts_) {
  std::copy_n(other.data_.get(), size_ * width_, data_.get());
}

TransitionStore& TransitionStore::operator=(const TransitionStore& other) {
  if (this != &other) *this = TransitionStore(other);
  return *this;
}

std::size_t TransitionStore::write(std::span<const float> state, std::span<const float> action,
                                   float reward, std::span<const float> next_state,
                                   bool terminated) {
  check_size(state.size(), state_dim_, "state");
  check_size(action.size(), action_dim_, "action");
  check_size(next_state.size(), state_dim_, "next_state");
  const std::size_t slot = next_;
  float* row = data_.get() + slot * width_;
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

template <class A, class Self>
void TransitionStore::visit_state(A& a, Self& self) {
  a.expect("transition capacity", std::uint64_t{self.capacity_});
  a.expect("state_dim", std::uint64_t{self.state_dim_});
  a.expect("action_dim", std::uint64_t{self.action_dim_});
  std::uint64_t size = self.size_, next = self.next_;
  a.field("transition count", size);
  a.field("write index", next);
  if constexpr (A::kReading) {
    // A ring buffer fills slots 0, 1, ... in order, so until it is full the
    // write index equals the size.
    if (size > self.capacity_ || next >= self.capacity_ || (size < self.capacity_ && next != size))
      a.fail("inconsistent transition count " + std::to_string(size) + " and write index " +
             std::to_string(next) + " for capacity " + std::to_string(self.capacity_));
  }
  // Read straight into the preallocated rows: a copy would double the memory
  // of a large buffer, and ReplayBuffer::load already loads into a fresh one.
  a.items("transition rows", std::span(self.data_.get(), size * self.width_));
  a.items("replay counters", std::span(self.replay_counts_).first(size));
  if constexpr (A::kReading) {
    self.size_ = size;
    self.next_ = next;
  }
}

template void TransitionStore::visit_state(bin::ArchiveWriter&, const TransitionStore&);
template void TransitionStore::visit_state(bin::ArchiveReader&, TransitionStore&);

}  // namespace dtec::replay
