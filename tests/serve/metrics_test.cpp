// The service's metrics registry: the exact exposition text, the histogram's
// buckets, the checkpoint age, and exact totals under concurrent updates.
#include "dtec/serve/metrics.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "exposition.hpp"

namespace dtec::serve {
namespace {

using namespace std::chrono_literals;
using test::sample_count;
using test::sample_value;

/// A clock the test moves by hand, so that the checkpoint age is exact.
struct FakeClock {
  Metrics::Clock::time_point now{std::chrono::seconds(1'700'000'000)};
  Metrics::Now fn() {
    return [this] { return now; };
  }
};

TEST(Metrics, RendersTheExpositionFormatExactly) {
  FakeClock clock;
  Metrics m("0.1.0", clock.fn());
  // Dyadic latencies, so that the sum is exact: 2^-15 s, 2^-9 s, 2 s.
  m.record_decision(0x1p-15, false);  // 30.5 us: le 5e-05
  m.record_decision(0x1p-9, true);    // 1.95 ms: le 0.0025, a fallback
  m.record_decision(2.0, false);      // past 1 s: +Inf only
  m.session_opened();
  m.session_opened();
  m.session_opened();
  m.session_closed();
  m.refused(RefusalReason::resource_exhausted);
  m.refused(RefusalReason::resource_exhausted);
  m.refused(RefusalReason::permission_denied);
  m.set_learner_lag_source([] { return 3.5; });
  m.auth_failure();
  for (int i = 0; i < 4; ++i) m.invalid_message();
  m.checkpoint_written(clock.now + 60s);
  clock.now += 90s;

  const std::string expected =
      "# HELP dtec_decisions_total Decisions served.\n"
      "# TYPE dtec_decisions_total counter\n"
      "dtec_decisions_total 3\n"
      "# HELP dtec_decision_latency_seconds Time from a decision request's arrival to its "
      "answer, in seconds.\n"
      "# TYPE dtec_decision_latency_seconds histogram\n"
      "dtec_decision_latency_seconds_bucket{le=\"1e-05\"} 0\n"
      "dtec_decision_latency_seconds_bucket{le=\"2.5e-05\"} 0\n"
      "dtec_decision_latency_seconds_bucket{le=\"5e-05\"} 1\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.0001\"} 1\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.00025\"} 1\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.0005\"} 1\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.001\"} 1\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.0025\"} 2\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.005\"} 2\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.01\"} 2\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.025\"} 2\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.05\"} 2\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.1\"} 2\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.25\"} 2\n"
      "dtec_decision_latency_seconds_bucket{le=\"0.5\"} 2\n"
      "dtec_decision_latency_seconds_bucket{le=\"1\"} 2\n"
      "dtec_decision_latency_seconds_bucket{le=\"+Inf\"} 3\n"
      "dtec_decision_latency_seconds_sum 2.001983642578125\n"
      "dtec_decision_latency_seconds_count 3\n"
      "# HELP dtec_fallbacks_total Decisions that missed the slot deadline and were answered "
      "with the 2K fallback.\n"
      "# TYPE dtec_fallbacks_total counter\n"
      "dtec_fallbacks_total 1\n"
      "# HELP dtec_sessions Sessions open now.\n"
      "# TYPE dtec_sessions gauge\n"
      "dtec_sessions 2\n"
      "# HELP dtec_sessions_refused_total Session requests refused, by the gRPC status they "
      "were refused with.\n"
      "# TYPE dtec_sessions_refused_total counter\n"
      "dtec_sessions_refused_total{reason=\"resource_exhausted\"} 2\n"
      "dtec_sessions_refused_total{reason=\"invalid_argument\"} 0\n"
      "dtec_sessions_refused_total{reason=\"failed_precondition\"} 0\n"
      "dtec_sessions_refused_total{reason=\"permission_denied\"} 1\n"
      "# HELP dtec_learner_lag_rounds The largest learner lag over the open sessions, in "
      "rounds.\n"
      "# TYPE dtec_learner_lag_rounds gauge\n"
      "dtec_learner_lag_rounds 3.5\n"
      "# HELP dtec_auth_failures_total Requests whose credentials failed authentication.\n"
      "# TYPE dtec_auth_failures_total counter\n"
      "dtec_auth_failures_total 1\n"
      "# HELP dtec_checkpoint_age_seconds Seconds since the last complete checkpoint; since "
      "the start while there has been none.\n"
      "# TYPE dtec_checkpoint_age_seconds gauge\n"
      "dtec_checkpoint_age_seconds 30\n"
      "# HELP dtec_invalid_messages_total Messages rejected as malformed or out of protocol.\n"
      "# TYPE dtec_invalid_messages_total counter\n"
      "dtec_invalid_messages_total 4\n"
      "# HELP dtec_build_info The dtec build serving: always 1, its labels say which.\n"
      "# TYPE dtec_build_info gauge\n"
      "dtec_build_info{version=\"0.1.0\"} 1\n";
  EXPECT_EQ(m.render(), expected);
}

TEST(Metrics, StartsAtZeroWithEveryRefusalReasonListed) {
  FakeClock clock;
  const Metrics m("0.1.0", clock.fn());
  const std::string text = m.render();
  EXPECT_EQ(sample_count(text, "dtec_decisions_total"), 0);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"+Inf\"}"), 0);
  EXPECT_EQ(sample_value(text, "dtec_decision_latency_seconds_sum"), "0");
  EXPECT_EQ(sample_count(text, "dtec_sessions"), 0);
  for (const char* reason :
       {"resource_exhausted", "invalid_argument", "failed_precondition", "permission_denied"})
    EXPECT_EQ(sample_count(text, std::string("dtec_sessions_refused_total{reason=\"") + reason +
                                     "\"}"),
              0)
        << reason;
  EXPECT_EQ(sample_value(text, "dtec_checkpoint_age_seconds"), "0");
}

TEST(Metrics, HistogramBucketsAreCumulativeWithInclusiveBounds) {
  FakeClock clock;
  Metrics m("0.1.0", clock.fn());
  // Every bound itself (le is "less than or equal"), a value just above
  // each, and values past the last bound.
  std::vector<double> values;
  for (const double b : Metrics::kLatencyBounds) {
    values.push_back(b);
    values.push_back(std::nextafter(b, 10.0));
  }
  values.push_back(5.0);
  values.push_back(0.0);
  double sum = 0;
  for (const double v : values) {
    m.record_decision(v, false);
    sum += v;
  }
  const std::string text = m.render();

  long long previous = 0;
  for (std::size_t i = 0; i < Metrics::kLatencyBounds.size(); ++i) {
    const double bound = Metrics::kLatencyBounds[i];
    const std::string series =
        "dtec_decision_latency_seconds_bucket{le=\"" + format_value(bound) + "\"}";
    long long expected = 0;
    for (const double v : values) expected += v <= bound ? 1 : 0;
    const long long got = sample_count(text, series);
    EXPECT_EQ(got, expected) << series;
    EXPECT_GE(got, previous) << series << " is below the bucket before it";
    previous = got;
  }
  const auto n = static_cast<long long>(values.size());
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"+Inf\"}"), n);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_count"), n);
  EXPECT_EQ(sample_count(text, "dtec_decisions_total"), n);
  const auto rendered_sum = sample_value(text, "dtec_decision_latency_seconds_sum");
  ASSERT_TRUE(rendered_sum);
  EXPECT_DOUBLE_EQ(std::stod(*rendered_sum), sum);
}

TEST(Metrics, BadLatenciesCannotPoisonTheSum) {
  FakeClock clock;
  Metrics m("0.1.0", clock.fn());
  m.record_decision(std::numeric_limits<double>::quiet_NaN(), false);
  m.record_decision(-1.0, false);
  m.record_decision(std::numeric_limits<double>::infinity(), false);
  m.record_decision(0.5, false);
  const std::string text = m.render();
  EXPECT_EQ(sample_value(text, "dtec_decision_latency_seconds_sum"), "0.5");
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"1e-05\"}"), 2);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"1\"}"), 3);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"+Inf\"}"), 4);
}

TEST(Metrics, CheckpointAgeCountsFromTheStartThenFromTheLastCheckpoint) {
  FakeClock clock;
  const auto start = clock.now;
  Metrics m("0.1.0", clock.fn());
  clock.now += 12s;
  EXPECT_EQ(sample_value(m.render(), "dtec_checkpoint_age_seconds"), "12");
  m.checkpoint_written(start + 10s);
  clock.now = start + 10s + 1500ms;
  EXPECT_EQ(sample_value(m.render(), "dtec_checkpoint_age_seconds"), "1.5");
  // A checkpoint stamped after now (the clock stepped back) reads 0.
  m.checkpoint_written(clock.now + 1h);
  EXPECT_EQ(sample_value(m.render(), "dtec_checkpoint_age_seconds"), "0");
}

TEST(Metrics, EscapesLabelValuesAndHelp) {
  EXPECT_EQ(escape_label_value("plain"), "plain");
  EXPECT_EQ(escape_label_value("a\"b\\c\nd"), "a\\\"b\\\\c\\nd");
  EXPECT_EQ(escape_help("x\\y\nz \"q\""), "x\\\\y\\nz \"q\"");  // quotes stay in help
  FakeClock clock;
  const Metrics m("1.0-\"rc\"\\\n", clock.fn());
  EXPECT_EQ(sample_value(m.render(), "dtec_build_info{version=\"1.0-\\\"rc\\\"\\\\\\n\"}"), "1");
}

TEST(Metrics, FormatsValuesAsTheTextFormatReadsThem) {
  EXPECT_EQ(format_value(0.0), "0");
  EXPECT_EQ(format_value(30.0), "30");
  EXPECT_EQ(format_value(1234567.0), "1234567");
  EXPECT_EQ(format_value(0.1), "0.1");
  EXPECT_EQ(format_value(1e-4), "0.0001");
  EXPECT_EQ(format_value(2.5e-5), "2.5e-05");
  EXPECT_EQ(format_value(1e22), "1e+22");
  EXPECT_EQ(format_value(-0.25), "-0.25");
  EXPECT_EQ(format_value(std::numeric_limits<double>::quiet_NaN()), "NaN");
  EXPECT_EQ(format_value(std::numeric_limits<double>::infinity()), "+Inf");
  EXPECT_EQ(format_value(-std::numeric_limits<double>::infinity()), "-Inf");
  // Round trip: the text reads back as the same double (strtod: stod
  // throws on the subnormal).
  for (const double v : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, 4.9e-324})
    EXPECT_EQ(std::strtod(format_value(v).c_str(), nullptr), v) << format_value(v);
}

// Dyadic latencies: every partial sum is exact, whatever the order.
constexpr double kLatencies[] = {0x1p-16, 0x1p-12, 0x1p-8, 0x1p-4, 0x1p1};

TEST(Metrics, ConcurrentUpdatesAddUpExactly) {
  FakeClock clock;
  Metrics m("0.1.0", clock.fn());
  constexpr int kThreads = 4;
  constexpr int kPerThread = 50'000;
  std::atomic<bool> done{false};
  std::atomic<int> renders{0};
  std::atomic<int> inconsistent{0};
  // A scraper during the updates: each render's buckets, _count and
  // dtec_decisions_total must agree, whatever it catches.
  std::thread scraper([&] {
    do {
      const std::string text = m.render();
      const auto count = sample_count(text, "dtec_decision_latency_seconds_count");
      if (count != sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"+Inf\"}") ||
          count != sample_count(text, "dtec_decisions_total"))
        inconsistent.fetch_add(1);
      renders.fetch_add(1);
    } while (!done.load());
  });
  std::vector<std::thread> workers;
  for (int t = 0; t < kThreads; ++t) {
    workers.emplace_back([&m] {
      for (int i = 0; i < kPerThread; ++i) {
        m.record_decision(kLatencies[i % 5], i % 10 == 0);
        m.session_opened();
        if (i % 2 == 0) m.session_closed();
        m.refused(static_cast<RefusalReason>(i % kRefusalReasons));
        if (i % 3 == 0) m.auth_failure();
        m.invalid_message();
      }
    });
  }
  for (auto& w : workers) w.join();
  done.store(true);
  scraper.join();

  const std::string text = m.render();
  constexpr long long n = static_cast<long long>(kThreads) * kPerThread;
  EXPECT_EQ(sample_count(text, "dtec_decisions_total"), n);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_count"), n);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"+Inf\"}"), n);
  EXPECT_EQ(sample_count(text, "dtec_fallbacks_total"), n / 10);
  EXPECT_EQ(sample_count(text, "dtec_sessions"), n / 2);
  EXPECT_EQ(sample_count(text, "dtec_auth_failures_total"), kThreads * ((kPerThread + 2) / 3));
  EXPECT_EQ(sample_count(text, "dtec_invalid_messages_total"), n);
  for (std::size_t r = 0; r < kRefusalReasons; ++r) {
    const std::string series = "dtec_sessions_refused_total{reason=\"" +
                               std::string(refusal_label(static_cast<RefusalReason>(r))) + "\"}";
    EXPECT_EQ(sample_count(text, series), n / 4) << series;
  }
  double sum = 0;
  for (const double l : kLatencies) sum += l;
  sum *= static_cast<double>(n / 5);
  const auto rendered_sum = sample_value(text, "dtec_decision_latency_seconds_sum");
  ASSERT_TRUE(rendered_sum);
  EXPECT_EQ(std::stod(*rendered_sum), sum);  // exact: dyadic values
  // Each latency's bucket holds exactly its share.
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"2.5e-05\"}"), n / 5);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"0.00025\"}"), 2 * n / 5);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"0.005\"}"), 3 * n / 5);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"0.1\"}"), 4 * n / 5);
  EXPECT_EQ(sample_count(text, "dtec_decision_latency_seconds_bucket{le=\"1\"}"), 4 * n / 5);
  EXPECT_GT(renders.load(), 0);
  EXPECT_EQ(inconsistent.load(), 0);
}

}  // namespace
}  // namespace dtec::serve
