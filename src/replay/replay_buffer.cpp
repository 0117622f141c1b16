#include "dtec/replay/replay_buffer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/replay/priority.hpp"
#include "dtec/util/archive.hpp"

namespace dtec::replay {

namespace {
constexpr std::array<char, 8> kMagic = {'d', 't', 'e', 'c', 'R', 'P', 'L', 'Y'};
constexpr std::uint32_t kLayoutVersion = 1;
constexpr std::string_view kContext = "replay checkpoint";

const ReplayConfig& validated(const ReplayConfig& config) {
  config.validate();
  return config;
}
}  // namespace

ReplayBuffer::ReplayBuffer(const ReplayConfig& config, std::size_t state_dim,
                           std::size_t action_dim)
    : config_(validated(config)), store_(config.capacity, state_dim, action_dim) {
  if (prioritized()) {
    sum_ = SumTree(config.capacity);
    min_ = MinTree(config.capacity);
  }
}

std::size_t ReplayBuffer::bytes_for(const ReplayConfig& config, std::size_t state_dim,
                                    std::size_t action_dim) {
  const std::size_t m = config.capacity;
  const std::size_t row_floats = 2 * state_dim + action_dim + 2;  // TransitionStore's row
  std::size_t bytes = m * (row_floats * sizeof(float) + sizeof(std::uint32_t));
  if (config.kind != ReplayKind::kUniform) {
    bytes += SumTree::bytes_for(m) + MinTree::bytes_for(m);
  }
  return bytes;
}

void ReplayBuffer::set_priority(std::size_t slot, double priority) {
  const double leaf = sampling_weight(priority, config_.priority_exponent);
  sum_.set(slot, leaf);
  min_.set(slot, leaf);
  max_priority_ = std::max(max_priority_, priority);
}

std::size_t ReplayBuffer::add(std::span<const float> state, std::span<const float> action,
                              float reward, std::span<const float> next_state, bool terminated) {
  const std::size_t slot = store_.write(state, action, reward, next_state, terminated);
  // The max priority makes every new transition likely to be replayed at
  // least once before its TD error is known (Schaul et al.).
  if (prioritized()) set_priority(slot, max_priority_);
  return slot;
}

double ReplayBuffer::sampling_weight_at(std::size_t slot) const {
  if (slot >= size()) throw std::out_of_range("ReplayBuffer::sampling_weight_at: slot not stored");
  return prioritized() ? sum_.get(slot) : 1.0;
}

void ReplayBuffer::sample(std::size_t batch_size, Rng& rng, SampleBatch& out) {
  const std::size_t n = size();
  if (n == 0) throw std::logic_error("ReplayBuffer::sample: the buffer is empty");
  if (batch_size == 0) throw std::invalid_argument("ReplayBuffer::sample: batch_size must be >= 1");
  const std::size_t s_dim = store_.state_dim();
  const std::size_t a_dim = store_.action_dim();
  if (out.batch_size != batch_size || out.state_dim != s_dim || out.action_dim != a_dim)
    out.resize(batch_size, s_dim, a_dim);
  const double beta2 = current_importance_exponent();
  ++sample_calls_;

  if (!prioritized()) {
    for (std::size_t b = 0; b < batch_size; ++b) {
      out.indices[b] = static_cast<std::uint32_t>(rng.uniform_index(n));
      out.weights[b] = 1.0f;
    }
  } else {
    const double total = sum_.total();
    const double m = static_cast<double>(n);
    // The largest weight belongs to the smallest P(m); dividing by it keeps
    // every weight in (0, 1] so that it only ever scales updates down.
    const double max_weight = importance_weight(min_.min() / total, m, beta2);
    const double segment = total / static_cast<double>(batch_size);
    if (queries_.size() < batch_size) {  // grows once (first sample of this size)
      queries_.resize(batch_size);
      slots_.resize(batch_size);
    }
    const std::span<double> u(queries_.data(), batch_size);
    const std::span<std::size_t> slots(slots_.data(), batch_size);
    for (std::size_t b = 0; b < batch_size; ++b) {
      u[b] = config_.stratified ? (static_cast<double>(b) + rng.uniform01()) * segment
                                : rng.uniform01() * total;
    }
    sum_.find_prefixes(u, slots);  // all descents at once: their cache misses overlap
    for (std::size_t b = 0; b < batch_size; ++b) {
      out.indices[b] = static_cast<std::uint32_t>(slots[b]);
      out.weights[b] =
          static_cast<float>(importance_weight(sum_.get(slots[b]) / total, m, beta2) / max_weight);
    }
  }

  // Rows are gathered with the rows kGatherAhead draws later already
  // requested from memory: in a large buffer every row is a cache miss, and
  // this keeps several in flight instead of waiting for each in turn.
  constexpr std::size_t kGatherAhead = 8;
  const std::size_t row_bytes = store_.row_width() * sizeof(float);
  const auto prefetch_row = [&](std::size_t slot) {
    const char* p = reinterpret_cast<const char*>(store_.row(slot).data());
    for (std::size_t off = 0; off < row_bytes; off += 64) __builtin_prefetch(p + off);
  };
  for (std::size_t b = 0; b < std::min(kGatherAhead, batch_size); ++b) prefetch_row(out.indices[b]);
  for (std::size_t b = 0; b < batch_size; ++b) {
    if (b + kGatherAhead < batch_size) prefetch_row(out.indices[b + kGatherAhead]);
    const std::size_t slot = out.indices[b];
    const auto state = store_.state(slot);
    const auto action = store_.action(slot);
    const auto next_state = store_.next_state(slot);
    std::copy(state.begin(), state.end(), out.states.begin() + static_cast<std::ptrdiff_t>(b * s_dim));
    std::copy(action.begin(), action.end(),
              out.actions.begin() + static_cast<std::ptrdiff_t>(b * a_dim));
    std::copy(next_state.begin(), next_state.end(),
              out.next_states.begin() + static_cast<std::ptrdiff_t>(b * s_dim));
    out.rewards[b] = store_.reward(slot);
    out.terminated[b] = store_.terminated(slot);
    // Counted for every kind (branch-free, and n(m) is informative); only
    // kFreshness reads it. Once per appearance: a slot drawn twice counts 2.
    store_.count_replay(slot);
  }
}

void ReplayBuffer::update_priorities(std::span<const std::uint32_t> indices,
                                     std::span<const float> td_errors) {
  if (indices.size() != td_errors.size())
    throw std::invalid_argument("ReplayBuffer::update_priorities: " +
                                std::to_string(indices.size()) + " indices but " +
                                std::to_string(td_errors.size()) + " TD errors");
  // Check everything before changing anything, so a bad entry leaves the
  // priorities as they were. Done for every kind so the same input fails the
  // same way whichever replay is configured.
  const std::size_t n = size();
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] >= n)
      throw std::out_of_range("ReplayBuffer::update_priorities: indices[" + std::to_string(k) +
                              "] = " + std::to_string(indices[k]) + " is not a stored slot (size " +
                              std::to_string(n) + ")");
    if (!std::isfinite(td_errors[k]))
      throw std::domain_error("ReplayBuffer::update_priorities: td_errors[" + std::to_string(k) +
                              "] (slot " + std::to_string(indices[k]) + ") is " +
                              std::to_string(td_errors[k]) +
                              "; the critic has diverged");
  }
  if (!prioritized()) return;
  if (config_.kind == ReplayKind::kFreshness) {
    for (std::size_t k = 0; k < indices.size(); ++k)
      set_priority(indices[k], freshness_priority(td_errors[k], store_.replay_count(indices[k]),
                                                  config_.mu, config_.freshness_epsilon));
  } else {
    for (std::size_t k = 0; k < indices.size(); ++k)
      set_priority(indices[k], per_priority(td_errors[k], config_.priority_epsilon));
  }
}

template <class A, class Self>
void ReplayBuffer::visit_state(A& a, Self& self) {
  a.expect("magic", kMagic, [](const auto&) { return std::string("not a replay buffer section"); });
  a.expect("layout version", kLayoutVersion);
  const auto kind = static_cast<std::uint8_t>(self.config_.kind);
  a.expect("replay kind", kind, [&](std::uint8_t got) {
    return "written by replay kind " + std::to_string(got) + ", this buffer is " +
           std::string(to_string(self.config_.kind));
  });
  // The leaves hold p^β1: with another β1 they would be wrong.
  a.expect("priority exponent", self.config_.priority_exponent, [&](double got) {
    return "written with priority exponent beta_1 = " + std::to_string(got) +
           ", this buffer has " + std::to_string(self.config_.priority_exponent);
  });
  a.field("max priority", self.max_priority_);
  if constexpr (A::kReading) {
    if (!(self.max_priority_ > 0.0) || !std::isfinite(self.max_priority_))
      a.fail("max priority is not finite and positive");
  }
  a.field("sample count", self.sample_calls_);
  TransitionStore::visit_state(a, self.store_);
  if (!self.prioritized()) return;

  const std::size_t n = self.size();
  if constexpr (A::kReading) {
    std::vector<double> leaves(self.capacity(), 0.0);
    a.items("priorities", std::span<double>(leaves).first(n));
    for (std::size_t i = 0; i < n; ++i)
      if (!(leaves[i] > 0.0) || !std::isfinite(leaves[i]))
        a.fail("priority of slot " + std::to_string(i) + " is not finite and positive");
    self.sum_.assign(leaves);
    // Unused slots must not win the minimum.
    std::fill(leaves.begin() + static_cast<std::ptrdiff_t>(n), leaves.end(),
              std::numeric_limits<double>::infinity());
    self.min_.assign(leaves);
  } else {
    a.items("priorities", self.sum_.leaves().first(n));
  }
}

template void ReplayBuffer::visit_state(bin::ArchiveWriter&, const ReplayBuffer&);
template void ReplayBuffer::visit_state(bin::ArchiveReader&, ReplayBuffer&);

void ReplayBuffer::save(std::ostream& os) const {
  bin::ArchiveWriter archive(os, kContext);
  visit_state(archive, *this);
}

void ReplayBuffer::load(std::istream& is) {
  // Load into a fresh buffer and move it in: all or nothing.
  ReplayBuffer fresh(config_, store_.state_dim(), store_.action_dim());
  bin::ArchiveReader archive(is, kContext);
  visit_state(archive, fresh);
  *this = std::move(fresh);
}

}  // namespace dtec::replay
