// The report's verdicts: they follow the paired differences' intervals, not
// the bare means; statements about later rounds than a profile runs are
// "not testable"; the header's departures from the paper.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../../src/reproduce/claims_detail.hpp"
#include "dtec/config/config.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/claims.hpp"
#include "dtec/reproduce/departures.hpp"
#include "dtec/reproduce/plots.hpp"
#include "dtec/reproduce/verdict.hpp"

namespace dtec::reproduce {
namespace {

MeanCi of(std::vector<double> x) { return mean_ci95(x); }

/// A plan of nothing, its algorithms the built-in rows.
Plan builtin_plan() {
  Plan plan;
  plan.policies = registry::builtin();
  return plan;
}

TEST(Verdict, FollowsTheIntervalNotTheMean) {
  // Mean +0.5 but the interval straddles zero: the order of the means says nothing.
  EXPECT_EQ(exceeds(of({1.5, -0.6, 0.6})), Verdict::kInconclusive);
  EXPECT_EQ(exceeds(of({0.9, 1.0, 1.1})), Verdict::kAgrees);
  EXPECT_EQ(exceeds(of({-0.9, -1.0, -1.1})), Verdict::kDiffers);
  EXPECT_EQ(exceeds(of({0.0, 0.0, 0.0})), Verdict::kDiffers);  // exactly flat is not "more"
  EXPECT_EQ(exceeds(of({3.0})), Verdict::kInconclusive);       // one seed: no interval
  EXPECT_EQ(at_least(of({0.97, 0.97}), 0.97), Verdict::kAgrees);
  EXPECT_EQ(at_least(of({0.90, 0.91}), 0.97), Verdict::kDiffers);
  EXPECT_EQ(within(of({54.3, 54.4, 54.4}), 53.0, 1.06), Verdict::kDiffers);
  EXPECT_EQ(within(of({53.1, 53.0, 52.9}), 53.0, 1.06), Verdict::kAgrees);
  EXPECT_EQ(within(of({53.0, 55.0, 54.0}), 53.0, 1.06), Verdict::kInconclusive);
  EXPECT_EQ(all_of({Verdict::kAgrees, Verdict::kInconclusive}), Verdict::kInconclusive);
  EXPECT_EQ(all_of({Verdict::kAgrees, Verdict::kDiffers}), Verdict::kDiffers);
  EXPECT_EQ(all_of({Verdict::kAgrees, Verdict::kAgrees}), Verdict::kAgrees);
}

TEST(Verdict, PairsBySeed) {
  // Seed effects dominate each interval, but every seed orders a above b.
  const MeanCi a = of({50.2, 55.2, 60.2}), b = of({50.0, 55.0, 60.0});
  EXPECT_GT(a.ci95, a.mean - b.mean);  // the separate intervals overlap
  EXPECT_EQ(exceeds(paired_difference(a, b)), Verdict::kAgrees);
  EXPECT_NEAR(paired_relative_difference(of({2.0, 4.0}), of({1.0, 2.0})).mean, 1.0, 1e-12);
  EXPECT_THROW(paired_difference(of({1.0, 2.0}), of({1.0})), std::invalid_argument);
}

/// Figs. 4 and 5 with the three continual learners, whose rewards order
/// CDDPG < PER < FPER by their means.
Aggregates three_learners(int rounds, const std::vector<std::vector<double>>& rewards) {
  Aggregates a;
  a.curve_rounds = rounds;
  a.curve_tail_rounds = 100;
  a.curve_algorithms = {policy::kCddpg, policy::kPerCddpg, policy::kFperCddpg};
  for (const auto& r : rewards) {
    Tail t;
    t.reward = mean_ci95(r);
    a.fig5.push_back(t);
  }
  return a;
}

const Claim& find(const std::vector<Claim>& claims, const std::string& start) {
  for (const Claim& c : claims) {
    if (c.statement.starts_with(start)) return c;
  }
  throw std::logic_error("no claim starting with " + start);
}

constexpr const char* kOrdering = "After long runs, CDDPG < PER-CDDPG < FPER-CDDPG";

TEST(Claims, OrderedMeansWithOverlappingIntervalsAreInconclusive) {
  const Plan plan = builtin_plan();
  // Means 55.0 < 55.1 < 55.2, but the seeds disagree on the order.
  const Aggregates a =
      three_learners(kLongRunRounds, {{55.0, 54.6, 55.4}, {55.5, 54.5, 55.3}, {55.1, 55.4, 55.1}});
  EXPECT_LT(a.fig5[0].reward.mean, a.fig5[1].reward.mean);
  EXPECT_LT(a.fig5[1].reward.mean, a.fig5[2].reward.mean);
  EXPECT_EQ(find(check_claims(a, plan), kOrdering).verdict, Verdict::kInconclusive);
  // The same order on every seed, by a clear step: agrees.
  const Aggregates clear =
      three_learners(kLongRunRounds, {{55.0, 54.6, 55.4}, {55.5, 55.1, 55.9}, {56.0, 55.6, 56.4}});
  EXPECT_EQ(find(check_claims(clear, plan), kOrdering).verdict, Verdict::kAgrees);
  // The contrary on every seed: differs.
  const Aggregates reversed =
      three_learners(kLongRunRounds, {{56.0, 55.6, 56.4}, {55.5, 55.1, 55.9}, {55.0, 54.6, 55.4}});
  EXPECT_EQ(find(check_claims(reversed, plan), kOrdering).verdict, Verdict::kDiffers);
}

TEST(Claims, LongRunStatementsAreNotTestableOnShortRuns) {
  const Aggregates a = three_learners(200, {{55.0, 54.6, 55.4}, {55.5, 55.1, 55.9}, {56.0, 55.6, 56.4}});
  EXPECT_EQ(find(check_claims(a, builtin_plan()), kOrdering).verdict, Verdict::kNotTestable);
}

TEST(Claims, AFlatSweepAgreesWithNeitherDirection) {
  Aggregates a;
  for (SweepParameter p : {SweepParameter::kDeadline, SweepParameter::kHfqoeThreshold}) {
    SweepResult r;
    r.parameter = p;
    r.values = {1, 2, 3};
    r.algorithms = {policy::kFperCddpg};
    r.tail.assign(1, std::vector<Tail>(3));
    // Noise around one level, a different wiggle per seed.
    const std::vector<std::vector<double>> seeds = {{55.0, 55.3, 54.8}, {55.2, 54.9, 55.1}, {54.9, 55.1, 55.2}};
    for (std::size_t v = 0; v < 3; ++v) r.tail[0][v].reward = mean_ci95(seeds[v]);
    a.sweeps.push_back(r);
  }
  const std::vector<Claim> claims = check_claims(a, builtin_plan());
  EXPECT_EQ(find(claims, "A lower T_th").verdict, Verdict::kInconclusive);       // "rises"
  EXPECT_EQ(find(claims, "A higher hfQoE_th").verdict, Verdict::kInconclusive);  // "falls"
}

/// Fig. 5 of 200 rounds with `tails[i]` the tail of `algorithms[i]`.
Aggregates fig5_of(std::vector<std::string> algorithms, std::vector<Tail> tails) {
  Aggregates a;
  a.curve_rounds = 200;
  a.curve_tail_rounds = 100;
  a.curve_algorithms = std::move(algorithms);
  a.fig5 = std::move(tails);
  return a;
}

TEST(Claims, HfqoeThresholdCountsThePapersAlgorithmsOnly) {
  Tail meets, misses;
  meets.hfqoe = mean_ci95(std::vector<double>{0.99, 0.995, 0.99});
  misses.hfqoe = mean_ci95(std::vector<double>{0.90, 0.91, 0.90});  // the oracle: not counted
  const Aggregates a = fig5_of({policy::kAvg2k, policy::kOracle}, {meets, misses});
  EXPECT_EQ(find(check_claims(a, builtin_plan()), "Every algorithm of the paper meets").verdict,
            Verdict::kAgrees);
}

TEST(Claims, ALowerIsBetterDifferenceIsShownWithItsOwnSign) {
  // 2K's latency is 2 ms above Average's on every seed: "2K has the lowest
  // latency" differs, and the text shows 2K − Average = +2, not −2.
  Tail two_k, average;
  two_k.latency_ms = mean_ci95(std::vector<double>{136.0, 137.0, 138.0});
  average.latency_ms = mean_ci95(std::vector<double>{134.0, 135.0, 136.0});
  const Aggregates a = fig5_of({policy::kAvg2k, policy::kAvg}, {two_k, average});
  const std::vector<Claim> claims = check_claims(a, builtin_plan());
  const Claim& c = find(claims, "The 2K baseline has the lowest latency");
  EXPECT_EQ(c.verdict, Verdict::kDiffers);
  EXPECT_NE(c.by.find(display_name(registry::builtin(), policy::kAvg2k) + " − " +
                      display_name(registry::builtin(), policy::kAvg) + " = +2"),
            std::string::npos)
      << c.by;
}

TEST(Departures, ListTheAgentProfileAgainstTableIIAndTheOverrides) {
  Profile p;
  p.config = default_config();
  p.agent_profile = "tuned";
  p.config.system.users = 8;
  std::vector<Departure> d = profile_departures(p);
  auto has = [&](const std::string& key) {
    for (const Departure& x : d) {
      if (x.key == key) return &x;
    }
    return static_cast<const Departure*>(nullptr);
  };
  ASSERT_NE(has("agent.tuned.gamma"), nullptr);
  EXPECT_EQ(has("agent.tuned.gamma")->paper, "0.99");
  ASSERT_NE(has("system.users"), nullptr);
  EXPECT_EQ(has("system.users")->ours, "8");
  EXPECT_NE(has("system.noise_mode"), nullptr);  // a decision the paper leaves open: always listed
  EXPECT_EQ(has("agent.tuned.batch_size"), nullptr);  // equal to Table II's
  p.agent_profile = "paper";
  d = profile_departures(p);
  EXPECT_EQ(has("agent.paper.gamma"), nullptr);
}

// The sweeps compare against Table II's settings: the paper profile's
// configuration defaults.
TEST(Claims, TheTableIiSettingsAreTheConfigurationsDefaults) {
  const Config c = default_config();
  EXPECT_EQ(claims_detail::kTableIiCpuMaxHz, c.system.cpu_max_hz);
  EXPECT_EQ(claims_detail::kTableIiBandwidthMaxHz, c.system.bandwidth_max_hz);
  EXPECT_EQ(claims_detail::kTableIiMu, c.agent.paper.replay.mu);
}

// A statement's number and its test's are one constant: the text shows it.
TEST(Claims, StatementsShowTheNumbersTheirTestsUse) {
  Tail t;
  t.reward = mean_ci95(std::vector<double>{53.0, 53.1, 52.9});
  const Aggregates a = fig5_of({policy::kAvg2k, policy::kAvg, policy::kOfflineDdpg}, {t, t, t});
  const std::vector<Claim> claims = check_claims(a, builtin_plan());
  const std::string level = fmt::format("{:g}", claims_detail::kFig4Level);
  EXPECT_NE(find(claims, "The 2K baseline's reward stays steady").statement.find(level),
            std::string::npos);
  const Claim& avg = find(claims, "Average Allocation (attention-based");
  EXPECT_NE(avg.statement.find(std::to_string(claims_detail::kAvgBeats2kRound)), std::string::npos);
  EXPECT_EQ(avg.verdict, Verdict::kNotTestable);  // 200 rounds
  EXPECT_EQ(avg.by, "needs means over rounds after round " +
                        std::to_string(claims_detail::kAvgBeats2kRound));
  const Claim& ddpg = find(claims, "After " + std::to_string(claims_detail::kDdpgBeatsAvgRound));
  EXPECT_EQ(ddpg.verdict, Verdict::kNotTestable);
  EXPECT_EQ(ddpg.by, "needs means over rounds after round " +
                         std::to_string(claims_detail::kDdpgBeatsAvgRound));
}

}  // namespace
}  // namespace dtec::reproduce
