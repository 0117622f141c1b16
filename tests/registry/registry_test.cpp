// The registry as a value: the built-in rows, what a table accepts and
// refuses, and a table made from another with one more row, the other
// unchanged.
#include "dtec/registry/registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "dtec/baseline/average_shares.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/util/error.hpp"

namespace dtec::registry {
namespace {

using policy::PolicyInfo;
using policy::Training;

/// A rule for the rows these tests add.
class Even final : public policy::Policy {
public:
  explicit Even(const Config&) {}
  std::string_view name() const override { return "even"; }
  void decide(const policy::DecisionContext& context, model::Allocation& out) override {
    baseline::average_shares(context.params(), out);
  }
};

PolicyInfo even_row(std::string name) {
  return {.name = std::move(name), .display_name = "Even", .make = policy::from_config<Even>,
          .round_cost = [](double) { return 0.005; }};
}

TEST(Registry, TheBuiltInRowsSayWhatEachAlgorithmIs) {
  const Registry& t = builtin();
  using replay::ReplayKind;
  EXPECT_EQ(t.at(policy::kFperCddpg).replay, ReplayKind::kFreshness);
  EXPECT_EQ(t.at(policy::kPerCddpg).replay, ReplayKind::kPrioritized);
  EXPECT_EQ(t.at(policy::kCddpg).replay, ReplayKind::kUniform);
  EXPECT_EQ(t.at(policy::kOfflineDdpg).replay, ReplayKind::kUniform);
  EXPECT_EQ(t.at(policy::kOfflineDdpg).training, Training::kOffline);
  EXPECT_EQ(t.at(policy::kCddpg).training, Training::kContinual);
  EXPECT_EQ(t.at(policy::kAvg).training, Training::kNone);  // a baseline, not a learner
  EXPECT_FALSE(t.at(policy::kAvg2k).replay.has_value());
  // Only the bounds read what the DTEC cannot know; they are ours, not the paper's.
  for (const char* name : {policy::kFperCddpg, policy::kPerCddpg, policy::kCddpg,
                           policy::kOfflineDdpg, policy::kAvg, policy::kAvg2k}) {
    EXPECT_TRUE(t.at(name).deployable()) << name;
    EXPECT_TRUE(t.at(name).in_paper) << name;
  }
  EXPECT_FALSE(t.at(policy::kOracle).deployable());
  EXPECT_FALSE(t.at(policy::kCausal).deployable());
  EXPECT_TRUE(t.at(policy::kDtOpt).deployable());
  EXPECT_FALSE(t.at(policy::kOracle).in_paper);
  for (const PolicyInfo& row : t.rows()) {
    EXPECT_FALSE(row.display_name.empty()) << row.name;
    EXPECT_EQ(row.training != Training::kNone, row.replay.has_value()) << row.name;
  }
  EXPECT_EQ(&builtin(), &t);  // one instance
}

TEST(Registry, UnknownNamesAreInputErrorsNamingTheAccepted) {
  const Registry& t = builtin();
  EXPECT_EQ(t.names(), "fper-cddpg, per-cddpg, cddpg, ddpg, avg, avg2k, oracle, causal, dt-opt");
  EXPECT_EQ(t.find("nope"), nullptr);
  EXPECT_EQ(t.find("avg"), &t.rows()[4]);
  try {
    (void)t.at("nope");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--algorithm: unknown algorithm 'nope' (expected one of: " + t.names() + ")");
  }
  const Registry empty;
  EXPECT_TRUE(empty.rows().empty());
  EXPECT_EQ(empty.find("avg"), nullptr);
  EXPECT_THROW((void)empty.at("avg"), InputError);
}

TEST(Registry, WithMakesANewTableAndLeavesTheOldOne) {
  const Registry& base = builtin();
  const std::size_t n = base.rows().size();
  const PolicyInfo* avg = base.find("avg");
  const Registry more = base.with(even_row("even"));
  ASSERT_EQ(more.rows().size(), n + 1);
  EXPECT_EQ(more.rows().back().name, "even");
  EXPECT_EQ(more.at("even").display_name, "Even");
  EXPECT_EQ(more.names(), base.names() + ", even");
  EXPECT_EQ(more.at("avg").display_name, avg->display_name);
  // The table it came from is as it was, its rows where they were.
  EXPECT_EQ(base.rows().size(), n);
  EXPECT_EQ(base.find("even"), nullptr);
  EXPECT_EQ(base.find("avg"), avg);
  // Two tables from one: neither sees the other's row.
  const Registry other = base.with(even_row("other"));
  EXPECT_EQ(other.find("even"), nullptr);
  EXPECT_EQ(more.find("other"), nullptr);
  EXPECT_EQ(more.with(even_row("other")).names(), base.names() + ", even, other");
}

TEST(Registry, RefusesRowsThatWouldBreakIt) {
  const Registry& base = builtin();
  PolicyInfo row = even_row("avg");
  EXPECT_THROW((void)base.with(row), std::logic_error);  // taken
  row.name = "Bad Name";
  EXPECT_THROW((void)base.with(row), std::logic_error);
  row.name = "";
  EXPECT_THROW((void)base.with(row), std::logic_error);
  row.name = "no-display";
  row.display_name = "";
  EXPECT_THROW((void)base.with(row), std::logic_error);
  row = even_row("no-factory");
  row.make = nullptr;
  EXPECT_THROW((void)base.with(row), std::logic_error);
  row = even_row("two-factories");
  row.make_with_truth = [](const PolicyInfo&, const Config& c, const policy::PolicyOptions&,
                           const policy::WorldTruth&) -> std::unique_ptr<policy::Policy> {
    return std::make_unique<Even>(c);
  };
  EXPECT_THROW((void)base.with(row), std::logic_error);
  row = even_row("no-cost");
  row.round_cost = nullptr;
  EXPECT_THROW((void)base.with(row), std::logic_error);
  row = even_row("no-replay");
  row.training = Training::kContinual;  // a learner without a replay
  EXPECT_THROW((void)base.with(row), std::logic_error);
  // The constructor checks the same, duplicates among its own rows too.
  EXPECT_THROW(Registry({even_row("twice"), even_row("twice")}), std::logic_error);
  EXPECT_EQ(Registry({even_row("once")}).names(), "once");
  EXPECT_EQ(base.find("no-factory"), nullptr);
}

}  // namespace
}  // namespace dtec::registry
