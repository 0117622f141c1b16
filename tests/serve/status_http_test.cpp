// The status endpoints over real sockets on 127.0.0.1: /metrics, /healthz,
// /readyz, start and stop, clear errors for bad addresses; the exposition
// text passes promtool's checks, and a real Prometheus scrapes it.
#include "dtec/serve/status_http.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "../support/message_of.hpp"
#include "dtec/util/error.hpp"
#include "exposition.hpp"
#include "prometheus_process.hpp"

namespace dtec::serve {
namespace {

using test::sample_count;

/// A client of the server on 127.0.0.1:`port` that gives up quickly.
httplib::Client client(std::uint16_t port) {
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(5);
  c.set_read_timeout(10);
  return c;
}

/// Metrics whose text does not change between two renders (a fixed clock).
struct FixedMetrics {
  Metrics::Clock::time_point now{std::chrono::seconds(1'700'000'000)};
  Metrics metrics{"0.1.0", [this] { return now; }};
};

TEST(StatusServer, ServesMetricsWithThePrometheusContentType) {
  FixedMetrics f;
  f.metrics.record_decision(0.002, true);
  f.metrics.session_opened();
  StatusServer server(f.metrics, "127.0.0.1:0");
  ASSERT_NE(server.port(), 0);
  EXPECT_EQ(server.address(), "127.0.0.1:" + std::to_string(server.port()));

  auto c = client(server.port());
  const auto r = c.Get("/metrics");
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/plain; version=0.0.4; charset=utf-8");
  EXPECT_EQ(r->body, f.metrics.render());
  EXPECT_EQ(sample_count(r->body, "dtec_fallbacks_total"), 1);
  EXPECT_EQ(sample_count(r->body, "dtec_sessions"), 1);
}

TEST(StatusServer, HealthzIsOkAndUnknownPathsAreNotFound) {
  FixedMetrics f;
  StatusServer server(f.metrics, "127.0.0.1:0");
  auto c = client(server.port());
  const auto health = c.Get("/healthz");
  ASSERT_TRUE(health) << httplib::to_string(health.error());
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(health->body, "ok\n");
  const auto missing = c.Get("/nope");
  ASSERT_TRUE(missing) << httplib::to_string(missing.error());
  EXPECT_EQ(missing->status, 404);
}

TEST(StatusServer, ReadyzFollowsReadinessThenDraining) {
  FixedMetrics f;
  StatusServer server(f.metrics, "127.0.0.1:0");
  auto c = client(server.port());
  const auto status_of = [&c] {
    const auto r = c.Get("/readyz");
    return r ? r->status : -1;
  };
  EXPECT_EQ(status_of(), 503);  // state not loaded yet
  EXPECT_FALSE(server.ready());
  server.set_ready(true);
  EXPECT_EQ(status_of(), 200);
  EXPECT_TRUE(server.ready());
  server.set_draining(true);
  EXPECT_EQ(status_of(), 503);
  EXPECT_FALSE(server.ready());
  const auto r = c.Get("/readyz");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->body, "draining\n");
  // Health is not readiness: a draining server is alive.
  const auto health = c.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
}

TEST(StatusServer, StopIsIdempotentAndClosesThePort) {
  FixedMetrics f;
  std::uint16_t port = 0;
  {
    StatusServer server(f.metrics, "127.0.0.1:0");
    port = server.port();
    ASSERT_TRUE(client(port).Get("/healthz"));
    server.stop();
    server.stop();
    const auto r = client(port).Get("/healthz");
    EXPECT_FALSE(r) << "still answering after stop(): " << r->status;
  }  // the destructor after stop(): nothing left to do
  {
    StatusServer server(f.metrics, "127.0.0.1:0");
    port = server.port();
    ASSERT_TRUE(client(port).Get("/healthz"));
  }  // the destructor alone stops it
  EXPECT_FALSE(client(port).Get("/healthz"));
}

TEST(StatusServer, PortInUseIsAnErrorNamingTheAddress) {
  FixedMetrics f;
  StatusServer first(f.metrics, "127.0.0.1:0");
  const std::string address = "127.0.0.1:" + std::to_string(first.port());
  try {
    StatusServer second(f.metrics, address);
    FAIL() << "a second server bound " << address;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(address), std::string::npos) << message;
    EXPECT_NE(message.find("in use"), std::string::npos) << message;
  }
  // The first one still serves.
  EXPECT_TRUE(client(first.port()).Get("/healthz"));
}

TEST(StatusServer, BadAddressesAreErrorsNamingThem) {
  FixedMetrics f;
  for (const char* bad : {"9464", "127.0.0.1", "127.0.0.1:", ":9464", "127.0.0.1:70000",
                          "127.0.0.1:http", "::1:9464", "[::1]9464", "[::1:9464",
                          "127.0.0.1:-1"}) {
    const std::string message = dtec::test::message_of([&] { StatusServer(f.metrics, bad); });
    EXPECT_NE(message.find(std::string("'") + bad + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("HOST:PORT"), std::string::npos) << message;
  }
  const std::string unresolved = dtec::test::message_of(
      [&] { StatusServer(f.metrics, "no-such-host.invalid:9464"); });
  EXPECT_NE(unresolved.find("no-such-host.invalid"), std::string::npos) << unresolved;
  EXPECT_NE(unresolved.find("cannot resolve"), std::string::npos) << unresolved;
}

TEST(ListenAddress, ParsesHostsPortsAndBracketedIPv6) {
  const auto v4 = parse_listen_address("127.0.0.1:9464");
  EXPECT_EQ(v4.host, "127.0.0.1");
  EXPECT_EQ(v4.port, 9464);
  const auto any = parse_listen_address("0.0.0.0:0");
  EXPECT_EQ(any.host, "0.0.0.0");
  EXPECT_EQ(any.port, 0);
  const auto name = parse_listen_address("localhost:65535");
  EXPECT_EQ(name.host, "localhost");
  EXPECT_EQ(name.port, 65535);
  const auto v6 = parse_listen_address("[::1]:9464");
  EXPECT_EQ(v6.host, "::1");
  EXPECT_EQ(v6.port, 9464);
  EXPECT_EQ(format_listen_address(v6), "[::1]:9464");
  EXPECT_EQ(format_listen_address(v4), "127.0.0.1:9464");
}

/// The body of GET /metrics from a server holding a few updates.
std::string scraped_body() {
  FixedMetrics f;
  f.metrics.record_decision(3e-5, false);
  f.metrics.record_decision(0.004, true);
  f.metrics.refused(RefusalReason::invalid_argument);
  f.metrics.set_learner_lag_source([] { return 2.0; });
  StatusServer server(f.metrics, "127.0.0.1:0");
  const auto r = client(server.port()).Get("/metrics");
  if (!r) return "";
  return r->body;
}

TEST(Promtool, ChecksTheMetricsEndpointCleanly) {
  const auto promtool = test::find_tool("promtool");
  ASSERT_TRUE(promtool) << test::kInstallHint;
  const std::string body = scraped_body();
  ASSERT_FALSE(body.empty()) << "GET /metrics failed";
  const auto r = test::promtool_check(*promtool, body);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "") << "promtool reports problems";
}

// The check above could pass with a promtool that accepts anything: this
// one shows it reports a lint problem with a failing exit code.
TEST(Promtool, ReportsACounterWithoutTotal) {
  const auto promtool = test::find_tool("promtool");
  ASSERT_TRUE(promtool) << test::kInstallHint;
  const auto r = test::promtool_check(
      *promtool, "# HELP dtec_decisions Decisions.\n# TYPE dtec_decisions counter\ndtec_decisions 1\n");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("_total"), std::string::npos) << r.output;
}

TEST(Prometheus, ScrapesTheStatusServer) {
  const auto prometheus = test::find_tool("prometheus");
  ASSERT_TRUE(prometheus) << test::kInstallHint;
  FixedMetrics f;
  for (int i = 0; i < 7; ++i) f.metrics.record_decision(1e-4 * (i + 1), i == 3);
  f.metrics.refused(RefusalReason::permission_denied);
  f.metrics.refused(RefusalReason::permission_denied);
  StatusServer server(f.metrics, "127.0.0.1:0");

  // One deadline for the start and the scrape: Prometheus is up in a
  // second or two and scrapes every second.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  test::PrometheusProcess prom(*prometheus, server.address(), deadline);
  ASSERT_TRUE(prom.started()) << prom.failure();
  // Up, and the values of this server's samples: one scrape that parsed.
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"up{job=\"dtec\"}", "1"},
      {"dtec_decisions_total{job=\"dtec\"}", "7"},
      {"dtec_fallbacks_total{job=\"dtec\"}", "1"},
      {"dtec_sessions_refused_total{job=\"dtec\",reason=\"permission_denied\"}", "2"},
      {"dtec_decision_latency_seconds_bucket{job=\"dtec\",le=\"0.0005\"}", "5"},
  };
  const auto missing = prom.wait_for(expected);
  EXPECT_EQ(missing, "") << prom.failure();
}

}  // namespace
}  // namespace dtec::serve
