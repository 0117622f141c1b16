#pragma once
/// The fairness guarantee's admission rule (docs/fairness.md): which users
/// a slot must serve, and in which order they are admitted when the cell
/// cannot serve them all at their lowest resolutions.
///
/// With `[fairness] mode = "guarantee"` a user is required in slot t when
///   - it has gone max_starvation_slots slots in a row without a delivery
///     (the starvation bound), or
///   - its delivery-floor queue Q_k has reached one FoV (the floor:
///     model::DeliveryLedger).
/// Priority: the longest without a delivery first, then the largest
/// deficit, then a rotation by slot ((k − t) mod K, so that no user wins
/// every tie). The solver admits them in that order while they fit and
/// refuses the rest (oracle::Admission); users not required are served as
/// the reward decides. With mode = "none" nobody is required.
#include "dtec/config/config.hpp"
#include "dtec/model/delivery_ledger.hpp"
#include "dtec/oracle/oracle.hpp"

namespace dtec::oracle {

class FairAdmission {
public:
  explicit FairAdmission(const Config& config);

  /// Whether the guarantee is on (mode = "guarantee").
  bool active() const { return active_; }
  /// The admission of slot `slot` from the delivery history up to the slot
  /// before, or nullptr when the guarantee is off. Allocates nothing.
  const Admission* for_slot(const model::DeliveryLedger& deliveries, int slot);

private:
  bool active_;
  int max_starvation_slots_;
  Admission admission_;
};

}  // namespace dtec::oracle
