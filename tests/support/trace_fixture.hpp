#pragma once
// Hand-built attention traces for tests that must not depend on the gaze
// pipeline.
#include "dtec/gaze/gaze.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::test {

/// `slots` slots of `users` users; tiles cycle through Table III's first slot
/// ((0,13,3), (4,11,1), (7,8,1), (11,4,1)) shifted by the slot index.
inline std::shared_ptr<const gaze::AttentionTrace> table3_trace(int users, int slots) {
  static const gaze::TileCounts kTable3[4] = {{0, 13, 3}, {4, 11, 1}, {7, 8, 1}, {11, 4, 1}};
  auto t = std::make_shared<gaze::AttentionTrace>();
  t->users = users;
  t->slots = slots;
  for (int s = 0; s < slots; ++s) {
    for (int k = 0; k < users; ++k) t->counts.push_back(kTable3[(k + s / 7) % 4]);
  }
  return t;
}

}  // namespace dtec::test
