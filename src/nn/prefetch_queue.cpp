#include "dtec/nn/prefetch_queue.hpp"

#include <algorithm>

namespace dtec::nn {

void PrefetchQueue::add(const void* p, std::size_t bytes) {
  if (count_ == kMaxRanges || bytes == 0) return;
  const char* begin = static_cast<const char*>(p);
  ranges_[count_++] = {begin, begin + bytes};
}

std::ptrdiff_t PrefetchQueue::lines_left() const {
  std::ptrdiff_t lines = 0;
  for (int r = next_; r < count_; ++r) lines += (ranges_[r].end - ranges_[r].begin + 63) / 64;
  return lines;
}

const char* PrefetchQueue::take(std::ptrdiff_t lines, std::ptrdiff_t* got) {
  while (next_ < count_ && ranges_[next_].begin >= ranges_[next_].end) ++next_;
  if (next_ == count_ || lines <= 0) {
    *got = 0;
    return nullptr;
  }
  Range& r = ranges_[next_];
  const std::ptrdiff_t have = (r.end - r.begin + 63) / 64;
  *got = std::min(lines, have);
  const char* p = r.begin;
  // The last line may be partial: stop at the range's end, not past it.
  r.begin = *got == have ? r.end : r.begin + *got * 64;
  return p;
}

}  // namespace dtec::nn
