// The fairness guarantee's admission (oracle::FairAdmission) and the
// solver's part of it (SlotOracle::solve with an oracle::Admission).
#include "dtec/oracle/fair_admission.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "dtec/model/system.hpp"
#include "oracle_fixture.hpp"

namespace dtec::oracle {
namespace {

model::SlotOutcome slot_of(const std::vector<bool>& delivered) {
  model::SlotOutcome s(static_cast<int>(delivered.size()));
  for (std::size_t k = 0; k < delivered.size(); ++k) s.users[k].delivered = delivered[k];
  return s;
}

Config guarantee_config(int users) {
  Config c = test::oracle_config(users);
  c.fairness.mode = FairnessMode::kGuarantee;
  return c;
}

std::vector<int> required_of(const Admission& a) {
  return {a.required.begin(), a.required.begin() + a.count};
}
std::vector<int> deferred_of(const Admission& a) {
  return {a.deferred.begin(), a.deferred.begin() + a.deferred_count};
}

TEST(FairAdmission, ModeNoneAdmitsNobody) {
  FairAdmission f(test::oracle_config(4));
  model::DeliveryLedger l(4, 0.9);
  for (int t = 0; t < 5; ++t) l.update(slot_of({false, false, false, false}));
  EXPECT_FALSE(f.active());
  EXPECT_EQ(f.for_slot(l, 5), nullptr);
}

TEST(FairAdmission, OverdueUsersAreRequiredLongestWaitFirstAndRecentOnesDeferred) {
  FairAdmission f(guarantee_config(5));  // max_starvation_slots = 2
  model::DeliveryLedger l(5, 0.0);       // floor off: ages only
  l.update(slot_of({false, false, true, true, true}));
  l.update(slot_of({false, true, false, true, true}));
  l.update(slot_of({true, false, false, true, false}));
  // Ages: 0, 1, 2, 0, 1 -> user 2 overdue (required), users 1 and 4 due
  // (neither list), users 0 and 3 served last slot (deferred).
  const Admission* a = f.for_slot(l, 3);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(required_of(*a), std::vector<int>({2}));
  EXPECT_EQ(a->tier[0], -2);
  EXPECT_EQ(deferred_of(*a), std::vector<int>({0, 3}));
  l.update(slot_of({true, false, false, true, false}));  // ages 0, 2, 3, 0, 2
  a = f.for_slot(l, 4);
  // 3 slots before 2; users 1 and 4 tie, and slot 4 rotates user 4 first.
  EXPECT_EQ(required_of(*a), (std::vector<int>{2, 4, 1}));
  EXPECT_LT(a->tier[0], a->tier[1]);
  EXPECT_EQ(a->tier[1], a->tier[2]);
}

TEST(FairAdmission, ADeficitOfAWholeFovMakesAUserRequiredAfterTheOverdue) {
  FairAdmission f(guarantee_config(4));
  model::DeliveryLedger l(4, 1.0);
  // User 3 is delivered every other slot while the others always are: its
  // queue grows by 0.75 - 0 or 1 - 1 per pair of slots, never overdue.
  for (int t = 0; t < 4; ++t) l.update(slot_of({true, true, true, t % 2 == 1}));
  ASSERT_GE(l.deficit(3), 1.0);
  ASSERT_EQ(l.age_slots(3), 0);
  const Admission* a = f.for_slot(l, 4);
  EXPECT_EQ(required_of(*a), std::vector<int>({3}));
  EXPECT_EQ(a->tier[0], 0);
}

TEST(FairAdmission, TiesRotateWithTheSlot) {
  FairAdmission f(guarantee_config(3));
  model::DeliveryLedger l(3, 0.0);
  for (int t = 0; t < 2; ++t) l.update(slot_of({false, false, false}));
  EXPECT_EQ(required_of(*f.for_slot(l, 0)), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(required_of(*f.for_slot(l, 1)), (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(required_of(*f.for_slot(l, 5)), (std::vector<int>{2, 0, 1}));
}

/// K = 16 with the paper's budgets: about 7 users fit.
struct Overloaded : ::testing::Test {
  Config c = test::oracle_config(16);
  model::SystemParams p{c.system};
  SlotOracle oracle{p};
  model::SlotConditions truth{16};
  model::Allocation out{16};
  void SetUp() override {
    Rng rng(7);
    test::random_truth(rng, truth);
  }
  std::vector<int> served() const {
    std::vector<int> s;
    for (int k = 0; k < 16; ++k) {
      if (out.bandwidth_hz[k] > 0) s.push_back(k);
    }
    return s;
  }
};

TEST_F(Overloaded, RequiredUsersTheRewardLeavesOutAreServed) {
  oracle.solve(truth, nullptr, out);
  const std::vector<int> free_choice = served();
  ASSERT_LT(free_choice.size(), 16u);
  std::vector<int> left_out;
  for (int k = 0; k < 16; ++k) {
    if (std::find(free_choice.begin(), free_choice.end(), k) == free_choice.end()) {
      left_out.push_back(k);
    }
  }
  Admission a(16);
  a.count = 2;
  a.required[0] = left_out[0];
  a.required[1] = left_out[1];
  a.tier[0] = a.tier[1] = -2;
  oracle.solve(truth, nullptr, out, &a);
  EXPECT_EQ(oracle.stats().admitted, 2);
  EXPECT_EQ(oracle.stats().refused, 0);
  for (int k : {left_out[0], left_out[1]}) EXPECT_GT(out.bandwidth_hz[k], 0) << k;
  // The world's evaluation delivers them (the oracle sees the truth).
  model::SlotOutcome o(16);
  model::evaluate_slot(p, truth, out, o);
  for (int k : {left_out[0], left_out[1]}) EXPECT_TRUE(o.users[k].delivered) << k;
}

TEST_F(Overloaded, RequiredUsersBeyondTheRoomAreRefusedCheapestKept) {
  Admission a(16);
  a.count = 16;
  for (int k = 0; k < 16; ++k) {
    a.required[k] = k;
    a.tier[k] = -2;
  }
  oracle.solve(truth, nullptr, out, &a);
  const OracleStats& s = oracle.stats();
  EXPECT_EQ(s.admitted + s.refused, 16);
  EXPECT_GT(s.refused, 0);
  EXPECT_EQ(static_cast<int>(served().size()), s.admitted);  // every admitted one, nobody else
  // A lower tier is admitted before a higher one, whatever its cost.
  Admission b(16);
  b.count = 16;
  for (int k = 0; k < 16; ++k) {
    b.required[k] = k;
    b.tier[k] = k == 15 ? -3 : -2;
  }
  oracle.solve(truth, nullptr, out, &b);
  EXPECT_GT(out.bandwidth_hz[15], 0);
}

TEST_F(Overloaded, DeferredUsersAreKeptOutOnlyWhenTheOthersFillTheCell) {
  // Everyone but user 0 deferred: the others (user 0) fit, so the reward decides.
  Admission a(16);
  a.deferred_count = 15;
  for (int k = 1; k < 16; ++k) a.deferred[k - 1] = k;
  oracle.solve(truth, nullptr, out, &a);
  EXPECT_EQ(oracle.stats().deferred, 0);
  EXPECT_GT(served().size(), 1u);
  // Half deferred: the other half does not all fit, so no deferred user is served.
  a.deferred_count = 8;
  for (int k = 0; k < 8; ++k) a.deferred[k] = 2 * k;
  oracle.solve(truth, nullptr, out, &a);
  EXPECT_EQ(oracle.stats().deferred, 8);
  for (int k = 0; k < 16; k += 2) EXPECT_EQ(out.bandwidth_hz[k], 0) << k;
}

TEST_F(Overloaded, AdmissionAllocatesNothing) {
  FairAdmission f(guarantee_config(16));
  model::DeliveryLedger l(16, 0.9);
  std::vector<bool> d(16, false);
  for (int k = 0; k < 16; k += 3) d[k] = true;
  l.update(slot_of(d));
  l.update(slot_of(std::vector<bool>(16, false)));
  oracle.solve(truth, nullptr, out, f.for_slot(l, 2));  // warm-up
  test::CountAllocations count;
  for (int t = 0; t < 5; ++t) oracle.solve(truth, nullptr, out, f.for_slot(l, 3 + t));
  EXPECT_EQ(count.count(), 0);
}

TEST_F(Overloaded, ABadAdmissionIsABug) {
  Admission a(16);
  a.count = 1;
  a.required[0] = 16;
  EXPECT_THROW(oracle.solve(truth, nullptr, out, &a), std::invalid_argument);
  a.required[0] = 0;
  a.count = 17;
  EXPECT_THROW(oracle.solve(truth, nullptr, out, &a), std::invalid_argument);
}

}  // namespace
}  // namespace dtec::oracle
