// docs/extending.md's worked example of a channel model, built and run: a
// block-fading Rayleigh channel whose gain stays for a few slots. It is one
// class of world::ChannelProcess and one model::FadingDistribution; the doc
// shows this code.
#include "dtec/world/channel_process.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "../support/trace_fixture.hpp"
#include "dtec/model/fading.hpp"
#include "dtec/world/physical_world.hpp"

namespace dtec::world {
namespace {

// --- The example: the distribution, given the past ...

/// h_k(t) given the slots before t: known exactly inside a block (the
/// block's gain), Exp(1) at its start.
class BlockFading final : public model::FadingDistribution {
public:
  std::vector<double> known;  ///< the block's gain per user, or NaN at a block's start
  double mean(int k) const override { return at_start(k) ? 1.0 : known[k]; }
  double survival(int k, double gain) const override {
    if (at_start(k)) return std::exp(-gain);
    return known[k] >= gain ? 1.0 : 0.0;
  }
  double quantile(int k, double miss_risk) const override {
    if (!(miss_risk >= 0 && miss_risk < 1)) throw std::invalid_argument("miss_risk");
    return at_start(k) ? -std::log1p(-miss_risk) : known[k];
  }

private:
  bool at_start(int k) const { return std::isnan(known[k]); }
};

// ... and the process: a fresh Rayleigh gain every `block` slots, its own
// stream, its state in checkpoints.
class BlockRayleighChannel final : public ChannelProcess {
public:
  BlockRayleighChannel(int users, int block)
      : block_(block), held_(static_cast<std::size_t>(users), 0.0) {
    fading_.known.assign(held_.size(), kUnknown);
  }
  std::string_view name() const override { return "block-rayleigh"; }
  void reset(std::uint64_t seed) override {
    stream_ = make_rng(seed, RngStream::kFading);
    slot_ = 0;
    std::fill(fading_.known.begin(), fading_.known.end(), kUnknown);
  }
  void draw(std::span<double> gains) override {
    const bool fresh = slot_++ % block_ == 0;
    for (std::size_t k = 0; k < gains.size(); ++k) {
      if (fresh) held_[k] = stream_.exponential();
      // What a causal controller knew of this draw: nothing at a block's start.
      fading_.known[k] = fresh ? kUnknown : held_[k];
      gains[k] = held_[k];
    }
  }
  const model::FadingDistribution& distribution() const override { return fading_; }
  void save_state(bin::ArchiveWriter& a) const override { visit(a, *this); }
  void load_state(bin::ArchiveReader& a) override { visit(a, *this); }

private:
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  template <class A, class Self>
  static void visit(A& a, Self& self) {
    Rng::State s = self.stream_.state();
    std::int64_t slot = self.slot_;
    std::vector<double> held = self.held_, known = self.fading_.known;
    const auto users = static_cast<long long>(held.size());
    a.field("block fading stream", s);
    a.field("block fading slot", slot);
    a.field("block fading gains", held, bin::exactly(users));
    a.field("block fading known", known, bin::exactly(users));
    if constexpr (A::kReading) {
      if (slot < 0) a.fail("block fading: negative slot");
      self.stream_.set_state(s);
      self.slot_ = slot;
      self.held_ = held;
      self.fading_.known = known;
    }
  }

  int block_;
  Rng stream_;
  std::int64_t slot_ = 0;
  std::vector<double> held_;  ///< the block's gains
  BlockFading fading_;
};

// --- What the tests check of it, as of any channel model.

PhysicalWorld block_world(const model::SystemParams& p, const Config& c, std::uint64_t seed) {
  return PhysicalWorld(p, c.world, test::table3_trace(4, 40), seed,
                       std::make_unique<BlockRayleighChannel>(4, 5));
}

TEST(ChannelExample, GainsHoldForABlockAndTheDistributionKnowsIt) {
  const Config c = default_config();
  const model::SystemParams p(c.system);
  PhysicalWorld w = block_world(p, c, 3);
  model::SlotConditions truth;
  for (int t = 0; t < 20; ++t) {
    w.begin_slot(t);
    w.conditions(truth);
    ASSERT_EQ(truth.fading, &w.channel().distribution());
    for (int k = 0; k < 4; ++k) {
      if (t % 5 != 0) {  // inside a block: the gain was known before the slot
        EXPECT_EQ(truth.fading->quantile(k, 0.01), w.channel_gain(k));
        EXPECT_EQ(truth.fading->mean(k), w.channel_gain(k));
      } else {           // a block's start: only its distribution
        EXPECT_EQ(truth.fading->quantile(k, 0.01), -std::log1p(-0.01));
        EXPECT_EQ(truth.fading->mean(k), 1.0);
      }
    }
  }
}

TEST(ChannelExample, DrawsAreItsOwnStreamAndResumeExactly) {
  const Config c = default_config();
  const model::SystemParams p(c.system);
  PhysicalWorld a = block_world(p, c, 9);
  PhysicalWorld rayleigh(p, c.world, test::table3_trace(4, 40), 9);
  std::vector<double> first;
  for (int t = 0; t < 12; ++t) {
    a.begin_slot(t);
    rayleigh.begin_slot(t);
    for (int k = 0; k < 4; ++k) {
      if (t == 0) {  // the same stream as the Rayleigh channel's, drawn once a block
        EXPECT_EQ(a.channel_gain(k), rayleigh.channel_gain(k));
        first.push_back(a.channel_gain(k));
      } else if (t < 5) {
        EXPECT_EQ(a.channel_gain(k), first[static_cast<std::size_t>(k)]);  // held
      }
    }
    // The drift draws from other streams: the same biases as the Rayleigh world's.
    EXPECT_EQ(a.rate_bias_fraction(2), rayleigh.rate_bias_fraction(2));
  }
  std::stringstream bytes;
  bin::ArchiveWriter out(bytes, "test");
  a.save_state(out);
  PhysicalWorld b = block_world(p, c, 1);
  bin::ArchiveReader in(bytes, "test");
  b.load_state(in);
  for (int t = 12; t < 30; ++t) {
    a.begin_slot(t);
    b.begin_slot(t);
    for (int k = 0; k < 4; ++k) ASSERT_EQ(a.channel_gain(k), b.channel_gain(k)) << t;
  }
}

TEST(ChannelExample, PlannersPriceTheDistributionTheWorldReports) {
  // delivery_probability reads the conditions' distribution: inside a block
  // a delivery is certain or impossible, never the Rayleigh exp(-h*).
  const Config c = default_config();
  const model::SystemParams p(c.system);
  PhysicalWorld w = block_world(p, c, 4);
  model::SlotConditions truth;
  w.begin_slot(0);
  w.begin_slot(1);  // inside the first block
  w.conditions(truth);
  model::Allocation a(4);
  for (int k = 0; k < 4; ++k) {
    a.resolution[k] = {0.2, 0.4, 1};
    a.bandwidth_hz[k] = 2.5e6;
    a.cpu_hz[k] = 3.75e9;
  }
  for (int k = 0; k < 4; ++k) {
    const double q = model::delivery_probability(p, truth, k, a);
    EXPECT_TRUE(q == 0.0 || q == 1.0) << q;
    EXPECT_EQ(q == 1.0, w.channel_gain(k) >= model::delivery_gain_threshold(p, truth, k, a));
  }
}

}  // namespace
}  // namespace dtec::world
