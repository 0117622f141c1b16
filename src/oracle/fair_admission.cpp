#include "dtec/oracle/fair_admission.hpp"

#include <algorithm>
#include <stdexcept>

namespace dtec::oracle {

FairAdmission::FairAdmission(const Config& config)
    : active_(config.fairness.mode == FairnessMode::kGuarantee),
      max_starvation_slots_(config.fairness.max_starvation_slots),
      admission_(config.system.users) {
  admission_.overdue_miss_risk = config.fairness.overdue_miss_risk;
  // Overloaded: no riskier than dt-opt plans everyone (a guided learner's
  // actor may ask for more).
  admission_.overloaded_miss_risk =
      std::max(config.fairness.overdue_miss_risk, config.baseline.dt_opt_miss_risk);
}

const Admission* FairAdmission::for_slot(const model::DeliveryLedger& deliveries, int slot) {
  if (!active_) return nullptr;
  const int users = static_cast<int>(admission_.required.size());
  if (deliveries.users() != users) {
    throw std::invalid_argument("FairAdmission::for_slot: ledger of another K");
  }
  // Required: overdue (age >= L) or behind the floor by a whole FoV. Due
  // (age = L - 1): neither list, so the room left goes to them before the
  // users served more recently, who are deferred (docs/fairness.md).
  int n = 0, d = 0;
  for (int k = 0; k < users; ++k) {
    const int age = deliveries.age_slots(k);
    if (age >= max_starvation_slots_ || deliveries.deficit(k) >= 1.0) {
      admission_.required[static_cast<std::size_t>(n++)] = k;
    } else if (age < max_starvation_slots_ - 1) {
      admission_.deferred[static_cast<std::size_t>(d++)] = k;
    }
  }
  admission_.count = n;
  admission_.deferred_count = d;
  // Tiers: the longest without a delivery first; then, at equal waits,
  // the larger deficit. The solver orders a tier cheapest first.
  const int rotation = slot % users;
  auto turn = [&](int k) { return (k - rotation + users) % users; };
  std::sort(admission_.required.begin(), admission_.required.begin() + n, [&](int a, int b) {
    if (deliveries.age_slots(a) != deliveries.age_slots(b)) {
      return deliveries.age_slots(a) > deliveries.age_slots(b);
    }
    if (deliveries.deficit(a) != deliveries.deficit(b)) {
      return deliveries.deficit(a) > deliveries.deficit(b);
    }
    return turn(a) < turn(b);
  });
  for (int i = 0; i < n; ++i) {
    const int k = admission_.required[static_cast<std::size_t>(i)];
    // Overdue users by their wait; the floor's (not overdue) after them all.
    const int age = deliveries.age_slots(k);
    admission_.tier[static_cast<std::size_t>(i)] = age >= max_starvation_slots_ ? -age : 0;
  }
  return &admission_;
}

}  // namespace dtec::oracle
