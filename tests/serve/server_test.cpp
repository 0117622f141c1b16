// dtec::serve::Server in process, over loopback sockets with local
// credentials: bearer-token authentication and its reload, tenants, the
// session and message limits, grpc.health.v1 and /readyz, and a restart
// that resumes a session from its final checkpoint.
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "health.grpc.pb.h"
#include "server_fixture.hpp"

namespace dtec::serve::test {
namespace {

using grpc::StatusCode;

// ---------------------------------------------------------------- auth

TEST_F(ServerTest, NoTokenIsUnauthenticatedAndOpensNoSession) {
  start();
  const Opened o = open_session(stub(), "", config());
  EXPECT_FALSE(o.welcome);
  EXPECT_EQ(o.status.error_code(), StatusCode::UNAUTHENTICATED) << o.status.error_message();
  EXPECT_EQ(metric(server(), "dtec_sessions"), 0);
  EXPECT_GE(metric(server(), "dtec_auth_failures_total"), 1);
  EXPECT_TRUE(std::filesystem::is_empty(dir_ / "state" / "sessions"));
}

TEST_F(ServerTest, WrongTokenIsUnauthenticatedAndTheRightOneStillWorks) {
  start();
  const Opened wrong = open_session(stub(), "not-a-token-of-this-server", config());
  EXPECT_FALSE(wrong.welcome);
  EXPECT_EQ(wrong.status.error_code(), StatusCode::UNAUTHENTICATED)
      << wrong.status.error_message();
  EXPECT_EQ(metric(server(), "dtec_sessions"), 0);
  EXPECT_GE(metric(server(), "dtec_auth_failures_total"), 1);

  Opened right = open_session(stub(), kTokenA, config());
  ASSERT_TRUE(right.welcome) << right.status.error_message();
  EXPECT_EQ(right.welcome->next_slot(), 0);
  EXPECT_FALSE(right.welcome->has_last_decision());
  EXPECT_TRUE(decide_slots(*right.call, config(), 0, 3));
  EXPECT_EQ(metric(server(), "dtec_sessions"), 1);
}

// Both tenants' calls share one channel, so one connection: the tenant is
// each call's own, not the connection's (whose AuthContext every call on it
// shares, grpc/grpc#28809).
TEST_F(ServerTest, AnotherTenantCannotResumeASession) {
  start();
  Opened a = open_session(stub(), kTokenA, config());
  ASSERT_TRUE(a.welcome) << a.status.error_message();
  const std::string id = a.welcome->session_id();
  ASSERT_FALSE(id.empty());
  ASSERT_TRUE(decide_slots(*a.call, config(), 0, 3));

  const Opened b = open_session(stub(), kTokenB, config(), id);
  EXPECT_FALSE(b.welcome);
  EXPECT_EQ(b.status.error_code(), StatusCode::PERMISSION_DENIED) << b.status.error_message();
  EXPECT_NE(b.status.error_message().find(id), std::string::npos) << b.status.error_message();
  EXPECT_EQ(metric(server(), "dtec_sessions_refused_total{reason=\"permission_denied\"}"), 1);
  // A session nobody has is NOT_FOUND, whoever asks.
  const Opened unknown = open_session(stub(), kTokenB, config(), "0123456789abcdef");
  EXPECT_EQ(unknown.status.error_code(), StatusCode::NOT_FOUND) << unknown.status.error_message();

  // A's stream was not disturbed, and A itself may resume its session.
  EXPECT_TRUE(decide_slots(*a.call, config(), 3, 5));
  EXPECT_TRUE(a.call->finish().ok());
  Opened again = open_session(stub(), kTokenA, config(), id);
  ASSERT_TRUE(again.welcome) << again.status.error_message();
  EXPECT_EQ(again.welcome->session_id(), id);
  EXPECT_EQ(again.welcome->next_slot(), 5);
  EXPECT_TRUE(decide_slots(*again.call, config(), 5, 6));
  EXPECT_EQ(metric(server(), "dtec_sessions"), 1);
}

TEST_F(ServerTest, AResumeOnAnotherStreamAbortsTheOldOne) {
  start();
  Opened first = open_session(stub(), kTokenA, config());
  ASSERT_TRUE(first.welcome) << first.status.error_message();
  const std::string id = first.welcome->session_id();
  v1::Decision last;
  ASSERT_TRUE(decide_slots(*first.call, config(), 0, 3, &last));

  Opened second = open_session(stub(), kTokenA, config(), id);
  ASSERT_TRUE(second.welcome) << second.status.error_message();
  EXPECT_EQ(second.welcome->next_slot(), 3);
  ASSERT_TRUE(second.welcome->has_last_decision());
  EXPECT_EQ(second.welcome->last_decision().SerializeAsString(), last.SerializeAsString());
  // The first stream was ended by the resume; the session goes on on the second.
  EXPECT_FALSE(first.call->read());
  const grpc::Status s = first.call->finish();
  EXPECT_EQ(s.error_code(), StatusCode::ABORTED) << s.error_message();
  EXPECT_TRUE(decide_slots(*second.call, config(), 3, 5));
  EXPECT_EQ(metric(server(), "dtec_sessions"), 1);
}

TEST_F(ServerTest, RotatedTokensApplyOnReloadWithoutARestart) {
  start();
  Opened before = open_session(stub(), kTokenA, config());
  ASSERT_TRUE(before.welcome) << before.status.error_message();
  const std::string id = before.welcome->session_id();
  ASSERT_TRUE(decide_slots(*before.call, config(), 0, 2));
  ASSERT_TRUE(before.call->finish().ok());

  const std::string rotated = "rotated-token-of-tenant-a-42";
  write_text(dir_ / "tokens", "tenant-a " + rotated + "\ntenant-b " + kTokenB + "\n");
  // Not yet reloaded: the file alone changes nothing.
  const Opened stale = open_session(stub(), rotated, config());
  EXPECT_EQ(stale.status.error_code(), StatusCode::UNAUTHENTICATED);
  server().reload_tokens();

  const Opened old = open_session(stub(), kTokenA, config());
  EXPECT_FALSE(old.welcome);
  EXPECT_EQ(old.status.error_code(), StatusCode::UNAUTHENTICATED) << old.status.error_message();
  // The new token is the same tenant's: it resumes the session opened with the old one.
  Opened resumed = open_session(stub(), rotated, config(), id);
  ASSERT_TRUE(resumed.welcome) << resumed.status.error_message();
  EXPECT_EQ(resumed.welcome->next_slot(), 2);
  EXPECT_TRUE(decide_slots(*resumed.call, config(), 2, 4));
  Opened b = open_session(stub(), kTokenB, config());
  EXPECT_TRUE(b.welcome) << b.status.error_message();
}

TEST_F(ServerTest, AMalformedTokensFileOnReloadKeepsTheOldTokens) {
  start();
  const std::string next = "next-token-of-tenant-a-0042";
  for (const std::string& bad : {
           "tenant-a " + next + "\nthis line has three fields\n",    // not two fields
           "tenant-a " + next + "\ntenant-b short\n",                // a token under 16 chars
           "tenant-a " + next + "\ntenant-b " + next + "\n",         // a token given twice
           std::string("# nothing but a comment\n"),                 // an empty table
       }) {
    SCOPED_TRACE(bad);
    write_text(dir_ / "tokens", bad);
    server().reload_tokens();
    Opened old = open_session(stub(), kTokenA, config());
    EXPECT_TRUE(old.welcome) << old.status.error_message();
    const Opened fresh = open_session(stub(), next, config());
    EXPECT_FALSE(fresh.welcome);
    EXPECT_EQ(fresh.status.error_code(), StatusCode::UNAUTHENTICATED);
  }
  std::filesystem::remove(dir_ / "tokens");  // a file that is gone: also kept
  server().reload_tokens();
  Opened b = open_session(stub(), kTokenB, config());
  EXPECT_TRUE(b.welcome) << b.status.error_message();
}

// ---------------------------------------------------------------- limits

TEST_F(ServerTest, MaxSessionsRefusesANewSessionAndTheAdmittedOnesCarryOn) {
  start([](ServerOptions& o) { o.max_sessions = 2; });
  Opened first = open_session(stub(), kTokenA, config());
  Opened second = open_session(stub(), kTokenB, config());
  ASSERT_TRUE(first.welcome) << first.status.error_message();
  ASSERT_TRUE(second.welcome) << second.status.error_message();
  ASSERT_TRUE(decide_slots(*first.call, config(), 0, 2));
  ASSERT_TRUE(decide_slots(*second.call, config(), 0, 2));

  const Opened third = open_session(stub(), kTokenA, config());
  EXPECT_FALSE(third.welcome);
  EXPECT_EQ(third.status.error_code(), StatusCode::RESOURCE_EXHAUSTED)
      << third.status.error_message();
  EXPECT_NE(third.status.error_message().find("maximum of 2 sessions"), std::string::npos)
      << third.status.error_message();
  EXPECT_EQ(metric(server(), "dtec_sessions_refused_total{reason=\"resource_exhausted\"}"), 1);
  EXPECT_EQ(metric(server(), "dtec_sessions"), 2);

  EXPECT_TRUE(decide_slots(*first.call, config(), 2, 5));
  EXPECT_TRUE(decide_slots(*second.call, config(), 2, 5));
  // A resume is not a new session: it is admitted at the limit.
  const std::string id = first.welcome->session_id();
  ASSERT_TRUE(first.call->finish().ok());
  Opened resumed = open_session(stub(), kTokenA, config(), id);
  ASSERT_TRUE(resumed.welcome) << resumed.status.error_message();
  EXPECT_EQ(resumed.welcome->next_slot(), 5);
  EXPECT_TRUE(decide_slots(*resumed.call, config(), 5, 6));
}

TEST_F(ServerTest, AMessageOverTheSizeLimitIsResourceExhaustedAndTheServerCarriesOn) {
  start([](ServerOptions& o) { o.max_message_bytes = 16 * 1024; });
  // A Hello over the limit: refused before any session exists.
  {
    Call call(stub(), kTokenA);
    v1::ClientMessage big = hello(config());
    big.mutable_hello()->set_config_hash(std::string(20 * 1024, 'x'));
    EXPECT_FALSE(call.exchange(big));
    const grpc::Status s = call.finish();
    EXPECT_EQ(s.error_code(), StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  }
  EXPECT_EQ(metric(server(), "dtec_sessions"), 0);

  // A report over the limit on an open session: that stream ends, the
  // session waits for the same slot.
  Opened a = open_session(stub(), kTokenA, config());
  ASSERT_TRUE(a.welcome) << a.status.error_message();
  ASSERT_TRUE(decide_slots(*a.call, config(), 0, 2));
  v1::SlotReport huge = valid_report(config(), 2);
  while (huge.ByteSizeLong() < 20 * 1024) *huge.add_feedback() = huge.feedback(0);
  EXPECT_FALSE(a.call->exchange(report_message(huge)));
  const grpc::Status s = a.call->finish();
  EXPECT_EQ(s.error_code(), StatusCode::RESOURCE_EXHAUSTED) << s.error_message();

  Opened b = open_session(stub(), kTokenB, config());
  ASSERT_TRUE(b.welcome) << b.status.error_message();
  EXPECT_TRUE(decide_slots(*b.call, config(), 0, 3));
  Opened resumed = open_session(stub(), kTokenA, config(), a.welcome->session_id());
  ASSERT_TRUE(resumed.welcome) << resumed.status.error_message();
  EXPECT_EQ(resumed.welcome->next_slot(), 2);
  EXPECT_TRUE(decide_slots(*resumed.call, config(), 2, 4));
}

// ---------------------------------------------------------------- health

using grpc::health::v1::Health;
using grpc::health::v1::HealthCheckRequest;
using grpc::health::v1::HealthCheckResponse;

int readyz(int port) {
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(5);
  c.set_read_timeout(10);
  const auto r = c.Get("/readyz");
  return r ? r->status : -1;
}

TEST_F(ServerTest, HealthIsServingThenNotServingOnceShutdownBegins) {
  start([](ServerOptions& o) { o.metrics_listen = "127.0.0.1:0"; });
  ASSERT_NE(server().metrics_port(), 0);
  EXPECT_EQ(readyz(server().metrics_port()), 200);
  auto health = Health::NewStub(channel_);
  {
    // The token check covers every service of the port, the health service's too.
    grpc::ClientContext context;
    context.AddMetadata("authorization", std::string("Bearer ") + kTokenA);
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(kCallDeadlineS));
    HealthCheckResponse response;
    const grpc::Status s = health->Check(&context, HealthCheckRequest(), &response);
    ASSERT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(response.status(), HealthCheckResponse::SERVING);
  }
  // A session open across the shutdown: drained with a final checkpoint.
  Opened a = open_session(stub(), kTokenA, config());
  ASSERT_TRUE(a.welcome) << a.status.error_message();
  ASSERT_TRUE(decide_slots(*a.call, config(), 0, 2));

  grpc::ClientContext watch_context;
  watch_context.AddMetadata("authorization", std::string("Bearer ") + kTokenA);
  watch_context.set_deadline(std::chrono::system_clock::now() +
                             std::chrono::seconds(kCallDeadlineS));
  auto watch = health->Watch(&watch_context, HealthCheckRequest());
  HealthCheckResponse seen;
  ASSERT_TRUE(watch->Read(&seen));
  EXPECT_EQ(seen.status(), HealthCheckResponse::SERVING);

  std::thread stopper([this] { server().shutdown(); });
  const bool updated = watch->Read(&seen);
  EXPECT_TRUE(updated);
  if (updated) {
    EXPECT_EQ(seen.status(), HealthCheckResponse::NOT_SERVING);
  }
  // Draining (shutdown began): the side port says so while the server drains.
  EXPECT_EQ(readyz(server().metrics_port()), 503);
  watch_context.TryCancel();
  watch->Finish();
  stopper.join();
  EXPECT_EQ(readyz(server().metrics_port()), 503);
  EXPECT_EQ(metric(server(), "dtec_sessions"), 0);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "state" / "sessions" /
                                      (a.welcome->session_id() + ".ckpt")));
  // The session's stream ended with the server.
  EXPECT_FALSE(a.call->exchange(report_message(valid_report(config(), 2))));
  EXPECT_FALSE(a.call->finish().ok());
  // New sessions are refused: the server no longer listens.
  const Opened late = open_session(stub(), kTokenA, config());
  EXPECT_FALSE(late.welcome);
  server().shutdown();  // idempotent
}

// ---------------------------------------------------------------- restart

/// `d` without its durable slot, which a checkpoint advances.
v1::Decision without_durable_slot(v1::Decision d) {
  d.clear_durable_slot();
  return d;
}

TEST_F(ServerTest, ARestartedServerResumesASessionAfterItsLastDecision) {
  algorithm_ = "dt-opt";
  start();
  Opened a = open_session(stub(), kTokenA, config());
  ASSERT_TRUE(a.welcome) << a.status.error_message();
  const std::string id = a.welcome->session_id();
  constexpr int kDecided = 7;
  v1::Decision last;
  ASSERT_TRUE(decide_slots(*a.call, config(), 0, kDecided, &last));
  ASSERT_EQ(last.slot(), kDecided - 1);
  // The stream stays open: the drain ends it and writes the final checkpoint.
  server_.reset();
  EXPECT_FALSE(a.call->exchange(report_message(valid_report(config(), kDecided))));
  a.call.reset();
  ASSERT_TRUE(std::filesystem::exists(dir_ / "state" / "sessions" / (id + ".ckpt")));

  start();
  EXPECT_EQ(metric(server(), "dtec_sessions"), 1);  // restored before serving
  Opened resumed = open_session(stub(), kTokenA, config(), id);
  ASSERT_TRUE(resumed.welcome) << resumed.status.error_message();
  EXPECT_EQ(resumed.welcome->session_id(), id);
  EXPECT_EQ(resumed.welcome->next_slot(), kDecided);
  EXPECT_EQ(resumed.welcome->algorithm(), "dt-opt");
  ASSERT_TRUE(resumed.welcome->has_last_decision());
  const v1::Decision& again = resumed.welcome->last_decision();
  EXPECT_EQ(without_durable_slot(again).SerializeAsString(),
            without_durable_slot(last).SerializeAsString())
      << "before: " << last.DebugString() << "after: " << again.DebugString();
  EXPECT_EQ(again.durable_slot(), kDecided);  // the checkpoint waits for this report
  const auto next = decide(*resumed.call, config(), kDecided);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->slot(), kDecided);

  // The restored session decides as one that never stopped: a fresh session
  // given the same reports gives the same decisions.
  Opened fresh = open_session(stub(), kTokenB, config());
  ASSERT_TRUE(fresh.welcome) << fresh.status.error_message();
  v1::Decision fresh_last;
  ASSERT_TRUE(decide_slots(*fresh.call, config(), 0, kDecided, &fresh_last));
  EXPECT_EQ(without_durable_slot(fresh_last).SerializeAsString(),
            without_durable_slot(last).SerializeAsString());
  const auto fresh_next = decide(*fresh.call, config(), kDecided);
  ASSERT_TRUE(fresh_next);
  EXPECT_EQ(without_durable_slot(*fresh_next).SerializeAsString(),
            without_durable_slot(*next).SerializeAsString())
      << "restored: " << next->DebugString() << "fresh: " << fresh_next->DebugString();
}

TEST_F(ServerTest, ANewSessionHasNoCheckpointUntilItsFirstReport) {
  start();
  Opened a = open_session(stub(), kTokenA, config());
  ASSERT_TRUE(a.welcome) << a.status.error_message();
  const std::string id = a.welcome->session_id();
  server_.reset();
  a.call.reset();
  // Nothing learned before slot 0: a restart does not know the session.
  EXPECT_FALSE(std::filesystem::exists(dir_ / "state" / "sessions" / (id + ".ckpt")));
  start();
  EXPECT_EQ(metric(server(), "dtec_sessions"), 0);
  const Opened resumed = open_session(stub(), kTokenA, config(), id);
  EXPECT_EQ(resumed.status.error_code(), StatusCode::NOT_FOUND) << resumed.status.error_message();
}

}  // namespace
}  // namespace dtec::serve::test
