// Per-user fairness: Jain's index, the per-round accumulation on a
// hand-built sequence of deliveries, users.csv.
#include "dtec/experiment/user_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

TEST(JainIndex, KnownValues) {
  const std::vector<double> equal = {0.4, 0.4, 0.4, 0.4};
  EXPECT_DOUBLE_EQ(jain_index(equal), 1.0);
  const std::vector<double> one_has_all = {0, 0, 3, 0};
  EXPECT_DOUBLE_EQ(jain_index(one_has_all), 0.25);  // 1/K
  const std::vector<double> ramp = {1, 2, 3};
  EXPECT_DOUBLE_EQ(jain_index(ramp), 36.0 / 42.0);  // (Σx)² / (K·Σx²)
  // Scale-free: the same shares in other units.
  const std::vector<double> ramp_ms = {1e3, 2e3, 3e3};
  EXPECT_NEAR(jain_index(ramp_ms), 36.0 / 42.0, 1e-15);
}

TEST(JainIndex, AllZeroAndEmptyAreOne) {
  const std::vector<double> zeros = {0, 0, 0};
  EXPECT_EQ(jain_index(zeros), 1.0);
  EXPECT_EQ(jain_index({}), 1.0);
}

TEST(JainIndex, RefusesNegativeAndNonFiniteShares) {
  const std::vector<double> negative = {1, -0.5};
  EXPECT_THROW(jain_index(negative), std::invalid_argument);
  const std::vector<double> nan = {1, std::nan("")};
  EXPECT_THROW(jain_index(nan), std::invalid_argument);
  const std::vector<double> inf = {1, std::numeric_limits<double>::infinity()};
  EXPECT_THROW(jain_index(inf), std::invalid_argument);
  EXPECT_EQ(jain_qoe_share(-2.0), 0.0);
  EXPECT_EQ(jain_qoe_share(2.5), 2.5);
}

/// One slot of K = 3 users: who received their FoV, and each one's QoE_k.
model::SlotOutcome slot(bool d0, bool d1, bool d2, double q0, double q1, double q2) {
  model::SlotOutcome o(3);
  const bool d[3] = {d0, d1, d2};
  const double q[3] = {q0, q1, q2};
  for (int k = 0; k < 3; ++k) {
    o.users[static_cast<std::size_t>(k)].delivered = d[k];
    o.users[static_cast<std::size_t>(k)].qoe = q[k];
  }
  return o;
}

TEST(UserRoundAccumulator, HandBuiltRoundsCountStreaksAcrossTheBoundaryWhole) {
  constexpr int kStarvation = 2;
  model::DeliveryLedger ledger(3, 0.5);
  UserRoundAccumulator acc(3, kStarvation);
  auto play = [&](const model::SlotOutcome& o) {
    ledger.update(o);  // as the environment does, before the slot is recorded
    acc.add(o, ledger);
  };
  // Round 1, four slots: user 1 always served; user 2 served twice, then
  // not (a streak of 2 at the round's end); user 3 never.
  play(slot(true, true, false, 2, -1, 0));
  play(slot(true, true, false, 2, -1, 0));
  play(slot(true, false, false, 2, -1, 0));
  play(slot(true, false, false, 2, -1, 0));
  RoundMetrics r1;
  acc.finish(r1);
  ASSERT_EQ(acc.rows().size(), 3u);
  EXPECT_DOUBLE_EQ(acc.rows()[0].delivered_fraction, 1.0);
  EXPECT_DOUBLE_EQ(acc.rows()[1].delivered_fraction, 0.5);
  EXPECT_DOUBLE_EQ(acc.rows()[2].delivered_fraction, 0.0);
  EXPECT_DOUBLE_EQ(acc.rows()[1].qoe, -1.0);  // the row keeps the true mean
  EXPECT_EQ(acc.rows()[0].longest_starvation_slots, 0);
  EXPECT_EQ(acc.rows()[1].longest_starvation_slots, 2);
  EXPECT_EQ(acc.rows()[2].longest_starvation_slots, 4);
  EXPECT_DOUBLE_EQ(r1.jain_delivered, 1.5 * 1.5 / (3 * 1.25));  // of {1, 0.5, 0}
  EXPECT_DOUBLE_EQ(r1.jain_qoe, 1.0 / 3.0);  // of {2, 0 (for the mean −1), 0}
  EXPECT_EQ(r1.starved_users, 2);            // users 2 and 3
  EXPECT_EQ(r1.longest_starvation_slots, 4);

  // Round 2, three slots: user 2 misses one more slot, then is served;
  // user 1 misses all three; user 3 is served from now on.
  play(slot(false, false, true, 1, 1, 1));
  play(slot(false, true, true, 1, 1, 1));
  play(slot(false, true, true, 1, 1, 1));
  RoundMetrics r2;
  acc.finish(r2);
  // User 2's streak began in round 1: 2 + 1 slots, although round 2 alone
  // has one slot without its FoV (too short to be starved by itself).
  EXPECT_EQ(acc.rows()[1].longest_starvation_slots, 3);
  EXPECT_EQ(acc.rows()[0].longest_starvation_slots, 3);
  // User 3's streak of round 1 ended with round 2's first slot: 4 + 0,
  // it is not carried on.
  EXPECT_EQ(acc.rows()[2].longest_starvation_slots, 0);
  EXPECT_EQ(r2.starved_users, 2);  // users 1 and 2
  EXPECT_EQ(r2.longest_starvation_slots, 3);
  EXPECT_DOUBLE_EQ(acc.rows()[0].delivered_fraction, 0.0);
  EXPECT_DOUBLE_EQ(acc.rows()[1].delivered_fraction, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(acc.rows()[2].delivered_fraction, 1.0);
  EXPECT_DOUBLE_EQ(r2.jain_qoe, 1.0);  // every user's mean QoE is 1

  // A round in which nobody is served: every share 0, the index 1.
  for (int i = 0; i < 2; ++i) play(slot(false, false, false, 0, 0, 0));
  RoundMetrics r3;
  acc.finish(r3);
  EXPECT_EQ(r3.jain_delivered, 1.0);
  EXPECT_EQ(r3.jain_qoe, 1.0);
  EXPECT_EQ(r3.starved_users, 3);
  EXPECT_EQ(r3.longest_starvation_slots, 5);  // user 1: 3 slots in round 2, 2 here

  // Another number of users is a bug.
  model::DeliveryLedger four(4, 0.5);
  EXPECT_THROW(acc.add(model::SlotOutcome(4), four), std::logic_error);
}

TEST(UsersCsv, WritesFixedFormatAndReadsItBack) {
  const std::vector<UserRoundMetrics> rows = {
      {1.0, 2.5, 0}, {0.25, -1.125, 7}, {0.0, 0.0, 104}, {1.0 / 3.0, 4.0, 1}};
  const std::string text = users_csv(rows, 2);
  EXPECT_EQ(text,
            "round,user,delivered_fraction,qoe,longest_starvation_slots\n"
            "1,1,1.000000,2.500000,0\n"
            "1,2,0.250000,-1.125000,7\n"
            "2,1,0.000000,0.000000,104\n"
            "2,2,0.333333,4.000000,1\n");
  const auto back = parse_users_csv(text, "users.csv", 2);
  ASSERT_EQ(back.size(), rows.size());
  EXPECT_EQ(users_csv(back, 2), text);
  EXPECT_EQ(back[2].longest_starvation_slots, 104);
  EXPECT_THROW(users_csv(rows, 3), std::logic_error);  // not whole rounds
}

TEST(UsersCsv, RefusesAnotherFileNamingTheLine) {
  const std::string header = "round,user,delivered_fraction,qoe,longest_starvation_slots\n";
  auto message = [](const std::string& text, int users) {
    try {
      (void)parse_users_csv(text, "u.csv", users);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("", 2).find("u.csv: empty file"), std::string::npos);
  EXPECT_NE(message("round,user,x,qoe,longest_starvation_slots\n", 2).find("u.csv:1: not a dtec"),
            std::string::npos);
  EXPECT_NE(message(header + "1,2,0.5,1,0\n", 2).find("u.csv:2: expected round 1 user 1"),
            std::string::npos);
  EXPECT_NE(message(header + "1,1,0.5,nan,0\n", 1).find("u.csv:2: column qoe"),
            std::string::npos);
  EXPECT_NE(message(header + "1,1,0.5,1\n", 1).find("u.csv:2: expected 5 columns"),
            std::string::npos);
  EXPECT_NE(message(header + "1,1,0.5,1,0", 1).find("truncated"), std::string::npos);
  EXPECT_NE(message(header + "1,1,0.5,1,0\n", 2).find("not whole rounds"), std::string::npos);
}

}  // namespace
}  // namespace dtec::experiment
