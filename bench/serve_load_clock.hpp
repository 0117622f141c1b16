#pragma once
// dtec-serve-load's clock: when each session's slot is due (open loop), and
// a wait that wakes on time.
#include <sys/prctl.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <thread>

namespace dtec::serve_load {

using Clock = std::chrono::steady_clock;

inline Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

/// Session s sends slot i at t0 + s / (sessions · rate) + i / rate: the
/// sessions' sends spread evenly over each period.
struct Schedule {
  Clock::time_point t0;
  double rate_hz;
  int sessions;
  Schedule(Clock::time_point start, double rate, int n) : t0(start), rate_hz(rate), sessions(n) {}
  Clock::time_point due(std::size_t s, std::int64_t slot) const {
    if (rate_hz <= 0) return t0;
    return t0 + seconds((static_cast<double>(s) / sessions + static_cast<double>(slot)) / rate_hz);
  }
};

/// How long wait_until spins before each send: 100 µs, less where the sends
/// of all sessions come so often that it would take more than 5% of a core.
inline Clock::duration spin_for(bool spin, double sends_per_s) {
  if (!spin || sends_per_s <= 0) return Clock::duration::zero();
  return std::min<Clock::duration>(std::chrono::microseconds(100), seconds(0.05 / sends_per_s));
}

/// Sleeps until `t`: with a timer slack of 1 ns (the default 50 µs would
/// be added to every latency measured from `t`), the last `spin` of it
/// spinning.
inline void wait_until(Clock::time_point t, Clock::duration spin) {
  thread_local const bool slack = [] { return ::prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0) == 0; }();
  (void)slack;
  if (Clock::now() < t - spin) std::this_thread::sleep_until(t - spin);
  while (Clock::now() < t) {
  }
}

}  // namespace dtec::serve_load
