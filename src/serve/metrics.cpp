#include "dtec/serve/metrics.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>
#include <utility>

namespace dtec::serve {
namespace {

// A lock on the decision path is what the atomics are there to avoid; a
// platform where these fall back to one would quietly bring it back.
static_assert(std::atomic<double>::is_always_lock_free);
static_assert(std::atomic<std::uint64_t>::is_always_lock_free);
static_assert(std::atomic<std::int64_t>::is_always_lock_free);

constexpr auto kRelaxed = std::memory_order_relaxed;

std::int64_t ns_since_epoch(Metrics::Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

/// Appends one family's # HELP and # TYPE lines.
void family(std::string& out, std::string_view name, std::string_view type,
            std::string_view help) {
  out.append("# HELP ").append(name).append(" ").append(escape_help(help)).append("\n");
  out.append("# TYPE ").append(name).append(" ").append(type).append("\n");
}

/// Appends one sample line: `name{labels} value`; `labels` is already
/// escaped ("" for none).
void sample(std::string& out, std::string_view name, std::string_view labels,
            std::string_view value) {
  out.append(name);
  if (!labels.empty()) out.append("{").append(labels).append("}");
  out.append(" ").append(value).append("\n");
}

void counter(std::string& out, std::string_view name, std::string_view help,
             std::uint64_t value) {
  family(out, name, "counter", help);
  sample(out, name, "", std::to_string(value));
}

}  // namespace

std::string_view refusal_label(RefusalReason reason) {
  switch (reason) {
    case RefusalReason::resource_exhausted: return "resource_exhausted";
    case RefusalReason::invalid_argument: return "invalid_argument";
    case RefusalReason::failed_precondition: return "failed_precondition";
    case RefusalReason::permission_denied: return "permission_denied";
  }
  return "unknown";
}

std::string format_value(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "+Inf" : "-Inf";
  // The shortest digits that read back as this double; the exponent form
  // below 1e-4, as Go's client libraries switch, so that the le labels read
  // "1e-05", "0.0001", "0.25", "1" as other exporters' do; fixed up to
  // 1e21, so that an age of 1234567 s reads as that.
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific);
  if (r.ec != std::errc{}) return "NaN";  // cannot happen: 64 chars hold any double
  const std::string_view sci(buf, static_cast<std::size_t>(r.ptr - buf));
  int exponent = 0;
  const auto e = sci.find('e') + 1;
  const char* first = sci.data() + e + (sci[e] == '+' ? 1 : 0);  // from_chars takes no '+'
  std::from_chars(first, sci.data() + sci.size(), exponent);
  if (exponent < -4 || exponent >= 21) return std::string(sci);
  r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed);
  if (r.ec != std::errc{}) return std::string(sci);
  return std::string(buf, r.ptr);
}

std::string escape_label_value(std::string_view value) {
  std::string out;
  out.reserve(value.size());
  for (const char c : value) {
    if (c == '\\') out += "\\\\";
    else if (c == '"') out += "\\\"";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out;
}

std::string escape_help(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out;
}

Metrics::Metrics(std::string version, Now now) : version_(std::move(version)), now_(std::move(now)) {
  checkpoint_ns_.store(ns_since_epoch(now_()), kRelaxed);
}

void Metrics::record_decision(double latency_s, bool fallback) noexcept {
  if (!(latency_s >= 0.0)) latency_s = 0.0;  // NaN and negative
  // le is inclusive: the first bound not below the latency is its bucket;
  // past the last bound, the +Inf bucket.
  const auto it = std::lower_bound(kLatencyBounds.begin(), kLatencyBounds.end(), latency_s);
  const auto bucket = static_cast<std::size_t>(it - kLatencyBounds.begin());
  decisions_.buckets[bucket].fetch_add(1, kRelaxed);
  // An infinite latency would make the sum +Inf for good; it still counts
  // in the +Inf bucket.
  if (std::isfinite(latency_s)) decisions_.latency_sum.fetch_add(latency_s, kRelaxed);
  if (fallback) decisions_.fallbacks.fetch_add(1, kRelaxed);
}

void Metrics::session_opened() noexcept { sessions_.fetch_add(1, kRelaxed); }
void Metrics::session_closed() noexcept { sessions_.fetch_sub(1, kRelaxed); }

void Metrics::refused(RefusalReason reason) noexcept {
  const auto i = static_cast<std::size_t>(reason);
  if (i < refused_.size()) refused_[i].fetch_add(1, kRelaxed);
}

void Metrics::auth_failure() noexcept { auth_failures_.fetch_add(1, kRelaxed); }
void Metrics::invalid_message() noexcept { invalid_messages_.fetch_add(1, kRelaxed); }

void Metrics::checkpoint_written(Clock::time_point when) noexcept {
  checkpoint_ns_.store(ns_since_epoch(when), kRelaxed);
}

std::string Metrics::render() const {
  std::string out;
  out.reserve(4096);

  // One read per bucket: the cumulative counts, _count and
  // dtec_decisions_total all come from these same values.
  std::array<std::uint64_t, kLatencyBounds.size() + 1> buckets{};
  for (std::size_t i = 0; i < buckets.size(); ++i) buckets[i] = decisions_.buckets[i].load(kRelaxed);
  std::uint64_t decisions = 0;
  for (const auto n : buckets) decisions += n;

  counter(out, "dtec_decisions_total", "Decisions served.", decisions);

  constexpr std::string_view hist = "dtec_decision_latency_seconds";
  family(out, hist, "histogram",
         "Time from a decision request's arrival to its answer, in seconds.");
  const std::string bucket_name = std::string(hist) + "_bucket";
  std::uint64_t cumulative = 0;
  for (std::size_t i = 0; i < buckets.size(); ++i) {
    cumulative += buckets[i];
    const std::string le = i < kLatencyBounds.size() ? format_value(kLatencyBounds[i]) : "+Inf";
    sample(out, bucket_name, "le=\"" + le + "\"", std::to_string(cumulative));
  }
  sample(out, std::string(hist) + "_sum", "", format_value(decisions_.latency_sum.load(kRelaxed)));
  sample(out, std::string(hist) + "_count", "", std::to_string(decisions));

  counter(out, "dtec_fallbacks_total",
          "Decisions that missed the slot deadline and were answered with the 2K fallback.",
          decisions_.fallbacks.load(kRelaxed));

  family(out, "dtec_sessions", "gauge", "Sessions open now.");
  sample(out, "dtec_sessions", "", std::to_string(sessions_.load(kRelaxed)));

  constexpr std::string_view refused = "dtec_sessions_refused_total";
  family(out, refused, "counter",
         "Session requests refused, by the gRPC status they were refused with.");
  // Every reason, zeros included: a series that appears only at its first
  // refusal hides that first increase from rate().
  for (std::size_t i = 0; i < kRefusalReasons; ++i) {
    const auto label = refusal_label(static_cast<RefusalReason>(i));
    sample(out, refused, "reason=\"" + escape_label_value(label) + "\"",
           std::to_string(refused_[i].load(kRelaxed)));
  }

  family(out, "dtec_learner_lag_rounds", "gauge",
         "The largest learner lag over the open sessions, in rounds.");
  sample(out, "dtec_learner_lag_rounds", "",
         format_value(learner_lag_source_ ? learner_lag_source_() : 0.0));

  counter(out, "dtec_auth_failures_total", "Requests whose credentials failed authentication.",
          auth_failures_.load(kRelaxed));

  // Age at render time: a stored age would be stale between scrapes. A
  // checkpoint stamped in the future (the clock stepped back) reads 0.
  const std::int64_t age_ns = std::max<std::int64_t>(
      0, ns_since_epoch(now_()) - checkpoint_ns_.load(kRelaxed));
  family(out, "dtec_checkpoint_age_seconds", "gauge",
         "Seconds since the last complete checkpoint; since the start while there has been none.");
  sample(out, "dtec_checkpoint_age_seconds", "", format_value(static_cast<double>(age_ns) / 1e9));

  counter(out, "dtec_invalid_messages_total", "Messages rejected as malformed or out of protocol.",
          invalid_messages_.load(kRelaxed));

  family(out, "dtec_build_info", "gauge", "The dtec build serving: always 1, its labels say which.");
  sample(out, "dtec_build_info", "version=\"" + escape_label_value(version_) + "\"", "1");
  return out;
}

}  // namespace dtec::serve
