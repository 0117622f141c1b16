// The protocol's translation (serve/protocol.hpp): a valid report and a valid
// decision decode without allocating (the server's hot path), and a bad field
// is named as the .proto spells it, with its index. Attention sent as gaze
// samples decodes into the counts the gaze module tiles from them.
#include "dtec/serve/protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../support/allocation_counter.hpp"
#include "dtec/config/config.hpp"
#include "dtec/gaze/tile_counter.hpp"
#include "dtec/gaze/trace_assembly.hpp"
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
  const SessionShape shape(paper());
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

/// The first round of a synthetic run of configs/paper.toml (seed 3), as
/// counts and as the gaze samples they were tiled from.
struct GazeRound {
  gaze::GazeTrace samples;
  gaze::AttentionTrace counts;
  GazeRound() {
    const Config& c = paper();
    counts = gaze::build_synthetic_trace(c, c.system.users, c.system.slots_per_round,
                                         c.gaze.synthetic_seed, 3, &samples);
  }
};

const GazeRound& gaze_round() {
  static const GazeRound r;
  return r;
}

/// report(slot) with the round's attention as gaze samples: every entry, or
/// (`mixed`) the even ones only.
v1::SlotReport gaze_report(std::int64_t slot, bool mixed = false) {
  const SessionShape shape(paper());
  SlotReport r(shape);
  r.slot = slot;
  const GazeRound& g = gaze_round();
  for (int t = 0; t < shape.slots_per_round; ++t) {
    for (int k = 0; k < shape.users; ++k) r.round_gaze.push_back(g.samples.at(t, k));
  }
  v1::SlotReport m;
  encode_report(r, m);
  if (mixed) {
    for (int i = 1; i < m.round_attention_size(); i += 2) {
      const gaze::TileCounts& t = g.counts.counts[static_cast<std::size_t>(i)];
      v1::UserAttention* a = m.mutable_round_attention(i);
      a->Clear();
      a->set_sd(t[0]);
      a->set_hd(t[1]);
      a->set_uhd(t[2]);
    }
  }
  const v1::SlotReport counts = report(slot);
  m.mutable_feedback()->CopyFrom(counts.feedback());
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
  const SessionShape shape(paper());
  SlotReport out(shape);
  const auto e = decode_report(m, shape, expected, out);
  return e ? e->field : "";
}

TEST(Protocol, ValidReportsAndDecisionsDecodeWithoutAllocating) {
  const SessionShape shape(paper());
  SlotReport out(shape);
  model::Allocation allocation(paper().system.users), greedy(paper().system.users);
  bool has_greedy = false;
  policy::RoundStats stats;
  const v1::SlotReport first = report(0), round = report(100), slot = report(101);
  const v1::SlotReport gaze = gaze_report(100), mixed = gaze_report(100, true);
  const v1::Decision d = decision(101);
  test::CountAllocations counter;
  EXPECT_FALSE(decode_report(first, shape, 0, out));
  EXPECT_FALSE(decode_report(round, shape, 100, out));
  EXPECT_FALSE(decode_report(gaze, shape, 100, out));
  EXPECT_FALSE(decode_report(mixed, shape, 100, out));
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

TEST(Protocol, GazeDecodesIntoTheCountsOfTheProjectsTiling) {
  const SessionShape shape(paper());
  const GazeRound& g = gaze_round();
  for (const bool mixed : {false, true}) {
    SlotReport out(shape);
    ASSERT_FALSE(decode_report(gaze_report(100, mixed), shape, 100, out));
    ASSERT_EQ(out.round_attention.size(), g.counts.counts.size());
    gaze::TileCounter counter(shape.tiling);
    for (int t = 0; t < shape.slots_per_round; ++t) {
      for (int k = 0; k < shape.users; ++k) {
        const auto i = static_cast<std::size_t>(t * shape.users + k);
        // The assembled trace's counts, and the GoP counting of the same samples.
        EXPECT_EQ(out.round_attention[i], g.counts.at(t, k)) << "slot " << t << " user " << k;
        EXPECT_EQ(out.round_attention[i], gaze::gop_tile_counts(g.samples.at(t, k), counter));
      }
    }
  }
}

TEST(Protocol, AGazeEntryTakesFThirtyTwoByteFrames) {
  // What docs/serve.md states of the message sizes (F = 16, ΔT = 100, K = 4).
  const v1::SlotReport gaze = gaze_report(0), counts = report(0);
  EXPECT_EQ(gaze.round_attention(0).ByteSizeLong(), 527u);
  EXPECT_LT(gaze.ByteSizeLong(), 213u * 1024);
  EXPECT_LT(counts.ByteSizeLong(), 4u * 1024);
}

TEST(Protocol, ARefusedGazeEntryNamesItsField) {
  const auto mutated = [](auto&& change) {
    v1::SlotReport m = gaze_report(100);
    change(*m.mutable_round_attention(12)->mutable_gaze());
    return refusal(m, 100);
  };
  EXPECT_EQ(refusal(gaze_report(100), 100), "");
  EXPECT_EQ(mutated([](v1::GazeSamples& g) { g.set_gaze_x(3, std::nan("")); }),
            "round_attention[12].gaze.gaze_x[3]");
  EXPECT_EQ(mutated([](v1::GazeSamples& g) { g.set_head_x(0, 1.5); }),
            "round_attention[12].gaze.head_x[0]");
  EXPECT_EQ(mutated([](v1::GazeSamples& g) { g.set_gaze_y(15, -0.01); }),
            "round_attention[12].gaze.gaze_y[15]");
  EXPECT_EQ(mutated([](v1::GazeSamples& g) {
              g.set_head_y(7, std::numeric_limits<double>::infinity());
            }),
            "round_attention[12].gaze.head_y[7]");
  EXPECT_EQ(mutated([](v1::GazeSamples& g) { g.mutable_head_y()->RemoveLast(); }),
            "round_attention[12].gaze.head_y");
  EXPECT_EQ(mutated([](v1::GazeSamples& g) { g.add_gaze_y(0.5); }),
            "round_attention[12].gaze.gaze_y");
  EXPECT_EQ(mutated([](v1::GazeSamples& g) { g.Clear(); }), "round_attention[12].gaze.head_x");
  v1::SlotReport m = gaze_report(100);
  m.mutable_round_attention(12)->set_uhd(1);
  EXPECT_EQ(refusal(m, 100), "round_attention[12]") << "counts beside gaze";
  // The message says what was expected.
  m = gaze_report(100);
  m.mutable_round_attention(12)->mutable_gaze()->mutable_head_x()->RemoveLast();
  const SessionShape shape(paper());
  SlotReport out(shape);
  const auto e = decode_report(m, shape, 100, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->text(),
            "round_attention[12].gaze.head_x: expected 16 samples (one per frame: "
            "frames_per_gop F), got 15");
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
