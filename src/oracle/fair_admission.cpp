#include "dtec/oracle/fair_admission.hpp"

#include <algorithm>
#include <stdexcept>

namespace dtec::oracle {

FairAdmission::FairAdmission(const Config& config)
    : active_(config.fairness.mode == FairnessMode::kGuarantee),
      max_starvation_slots_(config.fairness.max_starvation_slots),
      admission_(config.system.users) {}

const Admission* FairAdmission::for_slot(const model::DeliveryLedger& deliveries, int slot) {
  if (!active_) return nullptr;
  const int users = static_cast<int>(admission_.required.size());
  if (deliveries.users() != users) {
    throw std::invalid_argument("FairAdmission::for_slot: ledger of another K");
  }
  int n = 0;
  for (int k = 0; k < users; ++k) {
    if (deliveries.age_slots(k) >= max_starvation_slots_ || deliveries.deficit(k) >= 1.0) {
      admission_.required[static_cast<std::size_t>(n++)] = k;
    }
  }
  admission_.count = n;
  const int rotation = slot % users;
  auto turn = [&](int k) { return (k - rotation + users) % users; };
  // std::sort on a fixed-size buffer: no allocation.
  std::sort(admission_.required.begin(), admission_.required.begin() + n, [&](int a, int b) {
    if (deliveries.age_slots(a) != deliveries.age_slots(b)) {
      return deliveries.age_slots(a) > deliveries.age_slots(b);
    }
    if (deliveries.deficit(a) != deliveries.deficit(b)) {
      return deliveries.deficit(a) > deliveries.deficit(b);
    }
    return turn(a) < turn(b);
  });
  return &admission_;
}

}  // namespace dtec::oracle
