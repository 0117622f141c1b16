#include "dtec/model/delivery_ledger.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dtec::model {

DeliveryLedger::DeliveryLedger(int users, double delivery_floor)
    : floor_(delivery_floor),
      age_slots_(static_cast<std::size_t>(users), 0),
      deficit_(static_cast<std::size_t>(users), 0.0) {}

void DeliveryLedger::reset() {
  std::fill(age_slots_.begin(), age_slots_.end(), 0);
  std::fill(deficit_.begin(), deficit_.end(), 0.0);
}

void DeliveryLedger::update(const SlotOutcome& outcome) {
  const std::size_t n = age_slots_.size();
  if (outcome.users.size() != n) {
    throw std::invalid_argument("DeliveryLedger::update: wrong number of users");
  }
  int delivered = 0;
  for (const UserOutcome& u : outcome.users) delivered += u.delivered ? 1 : 0;
  const double arrival = floor_ * delivered / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const bool d = outcome.users[k].delivered;
    age_slots_[k] = d ? 0 : age_slots_[k] + 1;
    deficit_[k] = std::max(0.0, deficit_[k] + arrival - (d ? 1.0 : 0.0));
  }
}

void DeliveryLedger::set_state(const State& s) {
  if (s.age_slots.size() != age_slots_.size() || s.deficit.size() != deficit_.size()) {
    throw std::invalid_argument("DeliveryLedger::set_state: wrong number of users");
  }
  for (int a : s.age_slots) {
    if (a < 0) throw std::invalid_argument("DeliveryLedger::set_state: negative age");
  }
  for (double q : s.deficit) {
    if (!(std::isfinite(q) && q >= 0)) {
      throw std::invalid_argument("DeliveryLedger::set_state: deficit not finite and >= 0");
    }
  }
  age_slots_ = s.age_slots;
  deficit_ = s.deficit;
}

}  // namespace dtec::model
