// The protocol's translation (serve/protocol.hpp): a valid report and a valid
// decision decode without allocating (the server's hot path), and a bad field
// is named as the .proto spells it, with its index.
#include "dtec/serve/protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../support/allocation_counter.hpp"
#include "dtec/config/config.hpp"
#include "dtec/model/system.hpp"
#include "dtec/v1/edge.pb.h"

namespace dtec::serve {
namespace {

const Config& paper();

std::optional<ProtocolError> decode(const v1::Decision& d, std::int64_t expected,
                                   model::Allocation& out) {
  model::Allocation greedy(out.users());
  bool has_greedy = false;
  policy::RoundStats stats;
  return decode_decision(d, paper().system, expected, out, greedy, &has_greedy, stats);
}

const Config& paper() {
  static const Config c = load_config(DTEC_SOURCE_DIR "/configs/paper.toml");
  return c;
}

v1::SlotReport report(std::int64_t slot) {
  const SessionShape shape(paper().system);
  SlotReport r(shape);
  r.slot = slot;
  if (slot % shape.slots_per_round == 0) {
    r.round_attention.assign(static_cast<std::size_t>(shape.slots_per_round * shape.users),
                             {11, 4, 1});
  }
  r.has_feedback = slot > 0;
  for (int k = 0; k < shape.users; ++k) {
    r.shown[k] = {10, 5, 1};
    r.measured[k] = {true, 0.1, 2e7};
    r.feedback.channel_gain[k] = 1e-6;
    r.feedback.rate_bias_fraction[k] = 0.1;
    r.feedback.cpu_bias_fraction[k] = 0.05;
  }
  v1::SlotReport m;
  encode_report(r, m);
  return m;
}

v1::Decision decision(std::int64_t slot) {
  const SystemConfig& s = paper().system;
  model::Allocation a(s.users);
  for (int k = 0; k < s.users; ++k) {
    a.resolution[k] = {0.2, 0.4, 1.0};
    a.bandwidth_hz[k] = s.bandwidth_budget_hz() / s.users;
    a.cpu_hz[k] = s.cpu_budget_hz() / s.users;
  }
  v1::Decision d;
  encode_decision(slot, a, false, 0, {}, d);
  return d;
}

std::string refusal(const v1::SlotReport& m, std::int64_t expected) {
  const SessionShape shape(paper().system);
  SlotReport out(shape);
  const auto e = decode_report(m, shape, expected, out);
  return e ? e->field : "";
}

TEST(Protocol, ValidReportsAndDecisionsDecodeWithoutAllocating) {
  const SessionShape shape(paper().system);
  SlotReport out(shape);
  model::Allocation allocation(paper().system.users), greedy(paper().system.users);
  bool has_greedy = false;
  policy::RoundStats stats;
  const v1::SlotReport first = report(0), round = report(100), slot = report(101);
  const v1::Decision d = decision(101);
  test::CountAllocations counter;
  EXPECT_FALSE(decode_report(first, shape, 0, out));
  EXPECT_FALSE(decode_report(round, shape, 100, out));
  EXPECT_FALSE(decode_report(slot, shape, 101, out));
  EXPECT_FALSE(
      decode_decision(d, paper().system, 101, allocation, greedy, &has_greedy, stats));
  EXPECT_EQ(counter.count(), 0) << "allocations decoding valid messages";
}

TEST(Protocol, ARefusedReportNamesItsField) {
  EXPECT_EQ(refusal(report(5), 6), "slot");
  v1::SlotReport m = report(100);
  m.mutable_round_attention(5)->set_sd(12);
  EXPECT_EQ(refusal(m, 100), "round_attention[5]");
  m = report(7);
  m.mutable_feedback(2)->set_channel_gain(0);
  EXPECT_EQ(refusal(m, 7), "feedback[2].channel_gain");
  m = report(7);
  m.mutable_feedback(1)->set_latency_s(std::nan(""));
  EXPECT_EQ(refusal(m, 7), "feedback[1].latency_s");
  m = report(7);
  m.mutable_feedback(3)->set_cpu_shortfall(1.5);
  EXPECT_EQ(refusal(m, 7), "feedback[3].cpu_shortfall");
  m = report(7);
  m.mutable_feedback(0)->clear_shown();
  EXPECT_EQ(refusal(m, 7), "feedback[0].shown");
  m = report(7);
  m.mutable_feedback(0)->mutable_shown()->set_uhd(2);
  EXPECT_EQ(refusal(m, 7), "feedback[0].shown");
  m = report(7);
  m.mutable_feedback(0)->set_latency_s(std::numeric_limits<double>::infinity());
  EXPECT_EQ(refusal(m, 7), "") << "a latency of +inf (never arrived) is valid";
}

TEST(Protocol, ARefusedDecisionNamesItsField) {
  const SystemConfig& s = paper().system;
  model::Allocation out(s.users);
  v1::Decision d = decision(3);
  d.mutable_users(1)->set_resolution_hd(0);
  auto e = decode(d, 3, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "users[1].resolution_hd");
  d = decision(3);
  d.mutable_users(0)->set_bandwidth_hz(s.bandwidth_budget_hz());
  e = decode(d, 3, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "users[].bandwidth_hz");
}

}  // namespace
}  // namespace dtec::serve
