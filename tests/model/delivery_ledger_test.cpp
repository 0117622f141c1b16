#include "dtec/model/delivery_ledger.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace dtec::model {
namespace {

SlotOutcome slot_of(const std::vector<bool>& delivered) {
  SlotOutcome s(static_cast<int>(delivered.size()));
  for (std::size_t k = 0; k < delivered.size(); ++k) s.users[k].delivered = delivered[k];
  return s;
}

TEST(DeliveryLedger, AgesCountSlotsWithoutADeliveryAndResetOnOne) {
  DeliveryLedger l(3, 0.9);
  l.update(slot_of({true, false, false}));
  l.update(slot_of({false, false, true}));
  EXPECT_EQ(l.age_slots(0), 1);
  EXPECT_EQ(l.age_slots(1), 2);
  EXPECT_EQ(l.age_slots(2), 0);
  l.reset();
  EXPECT_EQ(l.age_slots(1), 0);
  EXPECT_EQ(l.deficit(1), 0.0);
}

TEST(DeliveryLedger, TheQueueGrowsByTheFloorOfTheCellsMeanWhileAUserFallsBehind) {
  // Two of four delivered: the floor asks 0.9 * 2/4 = 0.45 of each user.
  DeliveryLedger l(4, 0.9);
  l.update(slot_of({true, true, false, false}));
  EXPECT_DOUBLE_EQ(l.deficit(0), 0.0);  // max(0, 0.45 - 1)
  EXPECT_DOUBLE_EQ(l.deficit(2), 0.45);
  l.update(slot_of({true, true, false, false}));
  EXPECT_DOUBLE_EQ(l.deficit(2), 0.9);
  l.update(slot_of({false, false, true, false}));  // floor 0.9 / 4
  EXPECT_DOUBLE_EQ(l.deficit(2), 0.9 + 0.225 - 1.0);
  EXPECT_DOUBLE_EQ(l.deficit(3), 0.9 + 0.225);
  // Nobody delivered: the floor asks nothing, the queues stay.
  l.update(slot_of({false, false, false, false}));
  EXPECT_DOUBLE_EQ(l.deficit(3), 0.9 + 0.225);
}

TEST(DeliveryLedger, AUserServedAsOftenAsTheOthersNeverAccumulates) {
  // Round robin over 4 users, one per slot: everyone gets the mean, and the
  // relative floor (rho < 1) keeps every queue below one FoV.
  DeliveryLedger l(4, 0.9);
  for (int t = 0; t < 400; ++t) {
    std::vector<bool> d(4, false);
    d[static_cast<std::size_t>(t % 4)] = true;
    l.update(slot_of(d));
    for (int k = 0; k < 4; ++k) EXPECT_LT(l.deficit(k), 1.0);
  }
}

TEST(DeliveryLedger, StateRoundTripsAndRejectsCorruptValues) {
  DeliveryLedger a(2, 0.5), b(2, 0.5);
  a.update(slot_of({false, true}));
  b.set_state(a.state());
  EXPECT_EQ(b.age_slots(0), 1);
  EXPECT_DOUBLE_EQ(b.deficit(0), a.deficit(0));
  EXPECT_THROW(b.set_state({{1}, {0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(b.set_state({{-1, 0}, {0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(b.set_state({{0, 0}, {-0.5, 0.0}}), std::invalid_argument);
  EXPECT_THROW(a.update(slot_of({true})), std::invalid_argument);
}

}  // namespace
}  // namespace dtec::model
