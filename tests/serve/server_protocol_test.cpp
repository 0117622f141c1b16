// The protocol as dtec::serve::Server enforces it, in process over
// loopback: the handshake's refusals, messages out of order, and malformed
// reports, each refused with INVALID_ARGUMENT naming the field while the
// server and the other sessions carry on, and the refused session resumes
// where it was.
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "server_fixture.hpp"

namespace dtec::serve::test {
namespace {

using grpc::StatusCode;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---------------------------------------------------------------- handshake

TEST_F(ServerTest, AHandshakeMismatchIsFailedPreconditionNamingBothSides) {
  start();
  struct Case {
    std::string name;
    std::function<void(v1::Hello&)> edit;
    std::vector<std::string> says;
  };
  const std::string ours = config_hash(config());
  const std::vector<Case> cases = {
      {"protocol_version", [](v1::Hello& h) { h.set_protocol_version(2); },
       {"protocol_version", "version 2", "version 1"}},
      {"config_hash", [](v1::Hello& h) { h.set_config_hash("00000000deadbeef"); },
       {"config_hash", "'00000000deadbeef'", "'" + ours + "'"}},
      {"users", [](v1::Hello& h) { h.set_users(3); }, {"users", "K = 3", "K = 4"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Call call(stub(), kTokenA);
    v1::ClientMessage m = hello(config());
    c.edit(*m.mutable_hello());
    EXPECT_FALSE(call.exchange(m));
    const grpc::Status s = call.finish();
    EXPECT_EQ(s.error_code(), StatusCode::FAILED_PRECONDITION) << s.error_message();
    for (const std::string& part : c.says) {
      EXPECT_TRUE(contains(s.error_message(), part)) << "'" << part << "' in: " << s.error_message();
    }
  }
  EXPECT_EQ(metric(server(), "dtec_sessions"), 0);
  EXPECT_EQ(metric(server(), "dtec_sessions_refused_total{reason=\"failed_precondition\"}"), 3);
  Opened fine = open_session(stub(), kTokenA, config());
  EXPECT_TRUE(fine.welcome) << fine.status.error_message();
}

TEST_F(ServerTest, AReportBeforeTheHelloIsInvalidArgument) {
  start();
  Call call(stub(), kTokenA);
  EXPECT_FALSE(call.exchange(report_message(valid_report(config(), 0))));
  const grpc::Status s = call.finish();
  EXPECT_EQ(s.error_code(), StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_TRUE(contains(s.error_message(), "Hello")) << s.error_message();
  EXPECT_EQ(metric(server(), "dtec_sessions"), 0);
  // A message with neither body, as the first one.
  Call empty(stub(), kTokenA);
  EXPECT_FALSE(empty.exchange(v1::ClientMessage()));
  const grpc::Status e = empty.finish();
  EXPECT_EQ(e.error_code(), StatusCode::INVALID_ARGUMENT) << e.error_message();
  EXPECT_TRUE(contains(e.error_message(), "body")) << e.error_message();
  EXPECT_EQ(metric(server(), "dtec_invalid_messages_total"), 2);
}

TEST_F(ServerTest, ASecondHelloIsInvalidArgumentAndTheSessionResumes) {
  start();
  Opened a = open_session(stub(), kTokenA, config());
  ASSERT_TRUE(a.welcome) << a.status.error_message();
  ASSERT_TRUE(decide_slots(*a.call, config(), 0, 2));
  EXPECT_FALSE(a.call->exchange(hello(config(), a.welcome->session_id())));
  const grpc::Status s = a.call->finish();
  EXPECT_EQ(s.error_code(), StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_TRUE(contains(s.error_message(), "hello")) << s.error_message();
  Opened resumed = open_session(stub(), kTokenA, config(), a.welcome->session_id());
  ASSERT_TRUE(resumed.welcome) << resumed.status.error_message();
  EXPECT_EQ(resumed.welcome->next_slot(), 2);
  EXPECT_TRUE(decide_slots(*resumed.call, config(), 2, 4));
}

// ---------------------------------------------------------------- malformed reports

/// A server running dt-opt (whose decisions depend on the reports), a
/// healthy session beside the ones that misbehave, and the decisions a
/// session given only valid reports gets, slot by slot: every session is
/// given the same reports, so every session must get these decisions.
class MalformedReportTest : public ServerTest {
protected:
  void SetUp() override {
    ServerTest::SetUp();
    algorithm_ = "dt-opt";
    start();
    healthy_ = open_session(stub(), kTokenB, config());
    ASSERT_TRUE(healthy_.welcome) << healthy_.status.error_message();
  }

  /// The healthy session decides its next slot.
  void healthy_decides() {
    const auto d = decide(*healthy_.call, config(), healthy_slot_);
    ASSERT_TRUE(d) << "the healthy session got no decision for slot " << healthy_slot_;
    EXPECT_EQ(d->slot(), healthy_slot_);
    expect_reference(*d);
    ++healthy_slot_;
  }

  /// `d` is the decision every session gets for its slot.
  void expect_reference(const v1::Decision& d) {
    v1::Decision plain = d;
    plain.clear_durable_slot();
    const auto [it, first] = reference_.emplace(d.slot(), plain.SerializeAsString());
    if (!first) {
      EXPECT_EQ(it->second, plain.SerializeAsString()) << "slot " << d.slot();
    }
  }

  /// Opens a session and decides slots [0, slot) on it.
  Opened session_at(std::int64_t slot) {
    Opened o = open_session(stub(), kTokenA, config());
    EXPECT_TRUE(o.welcome) << o.status.error_message();
    if (!o.welcome) return o;
    for (std::int64_t s = 0; s < slot; ++s) {
      const auto d = decide(*o.call, config(), s);
      EXPECT_TRUE(d && d->slot() == s) << "slot " << s;
      if (d) expect_reference(*d);
    }
    return o;
  }

  /// The stream of `o` ended with INVALID_ARGUMENT naming `field`; the
  /// session then resumes at `slot` and decides it as every session does.
  void expect_refused_then_resumes(Opened& o, std::int64_t slot, const std::string& field) {
    const grpc::Status s = o.call->finish();
    EXPECT_EQ(s.error_code(), StatusCode::INVALID_ARGUMENT) << s.error_message();
    EXPECT_TRUE(contains(s.error_message(), field)) << "'" << field << "' in: " << s.error_message();
    healthy_decides();

    Opened resumed = open_session(stub(), kTokenA, config(), o.welcome->session_id());
    ASSERT_TRUE(resumed.welcome) << resumed.status.error_message();
    EXPECT_EQ(resumed.welcome->next_slot(), slot);
    EXPECT_EQ(resumed.welcome->has_last_decision(), slot > 0);
    if (slot > 0) {
      EXPECT_EQ(resumed.welcome->last_decision().slot(), slot - 1);
    }
    const auto d = decide(*resumed.call, config(), slot);
    ASSERT_TRUE(d) << "no decision after the resume";
    EXPECT_EQ(d->slot(), slot);
    expect_reference(*d);
    healthy_decides();
  }

  Opened healthy_;
  std::int64_t healthy_slot_ = 0;
  std::map<std::int64_t, std::string> reference_;
};

struct Malformed {
  std::string name;
  std::int64_t slot;  ///< the slot the session expects
  std::function<void(v1::SlotReport&)> edit;  ///< of that slot's valid report
  std::string field;  ///< what the refusal must name
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<Malformed> malformed_reports(const Config& config) {
  const int tiles = config.system.tiles();
  return {
      {"NaN channel gain", 1, [](v1::SlotReport& r) { r.mutable_feedback(2)->set_channel_gain(kNaN); },
       "feedback[2].channel_gain"},
      {"zero channel gain", 1, [](v1::SlotReport& r) { r.mutable_feedback(0)->set_channel_gain(0); },
       "feedback[0].channel_gain"},
      {"feedback of K - 1 users", 1, [](v1::SlotReport& r) { r.mutable_feedback()->RemoveLast(); },
       "feedback: expected 4 entries"},
      {"feedback at slot 0", 0,
       [&config](v1::SlotReport& r) { *r.add_feedback() = valid_report(config, 1).feedback(0); },
       "feedback: expected 0 entries"},
      {"round attention not summing to N", 0,
       [](v1::SlotReport& r) {
         auto* t = r.mutable_round_attention(5);
         t->set_sd(t->sd() + 1);
       },
       "round_attention[5]"},
      {"round attention over N", 0,
       [tiles](v1::SlotReport& r) { r.mutable_round_attention(0)->set_uhd(tiles + 1); },
       "round_attention[0]"},
      {"round attention of one slot too few", 0,
       [](v1::SlotReport& r) {
         for (int k = 0; k < 4; ++k) r.mutable_round_attention()->RemoveLast();
       },
       "round_attention: slot 0 starts a round"},
      {"shown tiles not summing to N", 1,
       [](v1::SlotReport& r) {
         auto* t = r.mutable_feedback(1)->mutable_shown();
         t->set_uhd(t->uhd() + 1);
       },
       "feedback[1].shown"},
      {"shown tiles missing", 1, [](v1::SlotReport& r) { r.mutable_feedback(3)->clear_shown(); },
       "feedback[3].shown: missing"},
      {"round attention off a round's start", 1,
       [&config](v1::SlotReport& r) {
         *r.mutable_round_attention() = valid_report(config, 0).round_attention();
       },
       "round_attention: slot 1 does not start a round"},
      {"stale slot", 2, [&config](v1::SlotReport& r) { r = valid_report(config, 1); },
       "slot: expected slot 2, got 1 (stale or duplicate)"},
      {"slot ahead", 1, [&config](v1::SlotReport& r) { r = valid_report(config, 5); },
       "slot: expected slot 1, got 5 (ahead"},
      {"rate shortfall over 1", 1,
       [](v1::SlotReport& r) { r.mutable_feedback(3)->set_rate_shortfall(1.5); },
       "feedback[3].rate_shortfall"},
      {"cpu shortfall under 0", 1,
       [](v1::SlotReport& r) { r.mutable_feedback(0)->set_cpu_shortfall(-0.1); },
       "feedback[0].cpu_shortfall"},
      {"NaN rate shortfall", 1,
       [](v1::SlotReport& r) { r.mutable_feedback(1)->set_rate_shortfall(kNaN); },
       "feedback[1].rate_shortfall"},
      {"negative rate", 1, [](v1::SlotReport& r) { r.mutable_feedback(0)->set_rate_bps(-1); },
       "feedback[0].rate_bps"},
      {"infinite rate", 1,
       [](v1::SlotReport& r) {
         r.mutable_feedback(2)->set_rate_bps(std::numeric_limits<double>::infinity());
       },
       "feedback[2].rate_bps"},
      {"negative latency", 1, [](v1::SlotReport& r) { r.mutable_feedback(1)->set_latency_s(-0.5); },
       "feedback[1].latency_s"},
  };
}

TEST_F(MalformedReportTest, EachIsInvalidArgumentNamingTheFieldAndTheSessionResumes) {
  healthy_decides();
  const auto cases = malformed_reports(config());
  for (const Malformed& c : cases) {
    SCOPED_TRACE(c.name);
    Opened o = session_at(c.slot);
    ASSERT_TRUE(o.welcome);
    v1::SlotReport report = valid_report(config(), c.slot);
    c.edit(report);
    EXPECT_FALSE(o.call->exchange(report_message(report)));
    expect_refused_then_resumes(o, c.slot, c.field);
  }
  EXPECT_EQ(metric(server(), "dtec_invalid_messages_total"), static_cast<long long>(cases.size()));
  // The healthy session went on through all of it, with the same decisions.
  EXPECT_EQ(healthy_slot_, 1 + 2 * static_cast<std::int64_t>(cases.size()));
  EXPECT_EQ(metric(server(), "dtec_sessions"), 1 + static_cast<long long>(cases.size()));
}

TEST_F(MalformedReportTest, ADuplicateReportIsRefusedAfterTheFirstIsDecided) {
  healthy_decides();
  Opened o = session_at(2);
  ASSERT_TRUE(o.welcome);
  // The same report twice without waiting: the first is decided, the
  // second is then a report of a slot already decided.
  const v1::ClientMessage twice = report_message(valid_report(config(), 2));
  ASSERT_TRUE(o.call->write(twice));
  o.call->write(twice);
  const auto first = o.call->read();
  ASSERT_TRUE(first && first->has_decision());
  EXPECT_EQ(first->decision().slot(), 2);
  expect_reference(first->decision());
  EXPECT_FALSE(o.call->read());
  expect_refused_then_resumes(o, 3, "slot: expected slot 3, got 2 (stale or duplicate)");
}

}  // namespace
}  // namespace dtec::serve::test
