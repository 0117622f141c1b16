#pragma once
/// The service's metrics (docs/serve.md "Metrics and health"): counters,
/// gauges and one latency histogram that the decision RPCs update from many
/// threads, rendered on demand in Prometheus' text exposition format 0.0.4.
///
/// Updates are relaxed atomic operations and take no lock, since they sit
/// on the decision path; a render reads each value once, so a render taken
/// while decisions are recorded may see a histogram sum a few decisions
/// ahead of or behind its buckets (Prometheus tolerates that), while its
/// buckets, `_count` and `dtec_decisions_total` always agree.
#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "dtec/util/version.hpp"

namespace dtec::serve {

/// Why a session was refused: the gRPC status it was refused with, which is
/// also the value of `dtec_sessions_refused_total`'s `reason` label.
enum class RefusalReason : std::uint8_t {
  resource_exhausted,
  invalid_argument,
  failed_precondition,
  permission_denied,
};
inline constexpr std::size_t kRefusalReasons = 4;

/// The label value of a reason ("resource_exhausted", ...).
std::string_view refusal_label(RefusalReason reason);

class Metrics {
public:
  using Clock = std::chrono::system_clock;
  /// The clock the checkpoint age is measured with; tests pass their own.
  using Now = std::function<Clock::time_point()>;

  /// Upper bounds (seconds) of `dtec_decision_latency_seconds`' buckets,
  /// ascending; the `+Inf` bucket follows them. 10 µs … 1 s: a decision
  /// takes tens of microseconds and a slot lasts about a millisecond, so
  /// the interesting part is dense and a stuck call still lands below +Inf.
  static constexpr std::array<double, 16> kLatencyBounds = {
      1e-5, 2.5e-5, 5e-5, 1e-4, 2.5e-4, 5e-4, 1e-3, 2.5e-3,
      5e-3, 1e-2, 2.5e-2, 5e-2, 0.1,    0.25, 0.5,  1.0};

  /// `version` is the `version` label of `dtec_build_info`. The checkpoint
  /// age is counted from construction until the first checkpoint.
  explicit Metrics(std::string version = kDtecVersion, Now now = Clock::now);

  Metrics(const Metrics&) = delete;
  Metrics& operator=(const Metrics&) = delete;

  /// One decision served in `latency_s` seconds; `fallback`: it missed the
  /// slot deadline and the client got the 2K fallback. A latency that is
  /// negative or NaN counts as 0, and an infinite one in the +Inf bucket
  /// but not in the sum, so that one bad clock reading cannot turn the
  /// histogram's sum into NaN or +Inf for the rest of the process.
  void record_decision(double latency_s, bool fallback) noexcept;

  void session_opened() noexcept;
  void session_closed() noexcept;
  void refused(RefusalReason reason) noexcept;
  void auth_failure() noexcept;
  void invalid_message() noexcept;
  /// The largest learner lag over open sessions, in rounds: render() asks
  /// `source` for it (the server's maximum over its sessions, read when
  /// scraped; 0 without one). Set before render() may run.
  void set_learner_lag_source(std::function<double()> source) {
    learner_lag_source_ = std::move(source);
  }
  /// The last complete checkpoint was written at `when`.
  void checkpoint_written(Clock::time_point when) noexcept;

  /// Every metric in the text exposition format 0.0.4, one family after the
  /// other in a fixed order, ending with a newline.
  std::string render() const;

  /// Prometheus' content type of render()'s text.
  static constexpr std::string_view kContentType = "text/plain; version=0.0.4; charset=utf-8";

private:
  // The decision path's counters share one cache line of their own, away
  // from the session gauges that other RPCs write.
  struct alignas(64) DecisionCounters {
    std::array<std::atomic<std::uint64_t>, kLatencyBounds.size() + 1> buckets{};  // not cumulative
    std::atomic<double> latency_sum{0.0};
    std::atomic<std::uint64_t> fallbacks{0};
  };
  DecisionCounters decisions_;

  alignas(64) std::atomic<std::int64_t> sessions_{0};
  std::array<std::atomic<std::uint64_t>, kRefusalReasons> refused_{};
  std::atomic<std::uint64_t> auth_failures_{0};
  std::atomic<std::uint64_t> invalid_messages_{0};
  std::function<double()> learner_lag_source_;
  // Nanoseconds since the clock's epoch of the last checkpoint, or of the
  // construction while there has been none: an integer, so it is lock-free.
  std::atomic<std::int64_t> checkpoint_ns_{0};

  std::string version_;
  Now now_;
};

/// `value` as the exposition format writes a sample value: the shortest
/// text that reads back as the same double ("30", "0.0001", "1e-05"),
/// "NaN", "+Inf" or "-Inf".
std::string format_value(double value);
/// A label value escaped for `name="..."`: backslash, double quote, newline.
std::string escape_label_value(std::string_view value);
/// A # HELP text escaped: backslash and newline.
std::string escape_help(std::string_view text);

}  // namespace dtec::serve
