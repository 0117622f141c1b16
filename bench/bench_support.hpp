#pragma once
// Shared set-up of the benchmarks: the paper's configuration at K users
// (extra users placed on a line beyond the paper's four) and attention data
// like Table III (1–3 level-3 tiles, 4–13 level-2 tiles).
#include <memory>

#include "dtec/config/config.hpp"
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::bench {

inline Config config_for(int users) {
  Config c = default_config();
  c.system.users = users;
  while (static_cast<int>(c.system.user_positions_m.size()) < users) {
    const double i = static_cast<double>(c.system.user_positions_m.size());
    c.system.user_positions_m.push_back({5.0 + i, 2.0 + 0.5 * i});
  }
  return c;
}

inline std::shared_ptr<const gaze::AttentionTrace> trace_for(int users, int slots) {
  auto t = std::make_shared<gaze::AttentionTrace>();
  t->users = users;
  t->slots = slots;
  Rng rng(1);
  for (int i = 0; i < users * slots; ++i) {
    const auto n3 = static_cast<std::uint16_t>(1 + rng.uniform_index(3));
    const auto n2 = static_cast<std::uint16_t>(4 + rng.uniform_index(10));
    t->counts.push_back({static_cast<std::uint16_t>(16 - n2 - n3), n2, n3});
  }
  return t;
}

}  // namespace dtec::bench
