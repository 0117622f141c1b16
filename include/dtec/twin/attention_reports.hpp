#pragma once
/// Which slot of the users' attention data a round's report stands for:
/// DigitalTwin::round_reports' rule, apart so that a served headset sends
/// the gaze samples of the same slot as the counts it would send.
#include "dtec/config/config.hpp"

namespace dtec::twin {

/// The slot of attention data `slots` slots long whose N_{k,a} the users'
/// DTs receive for slot `i` of round `round`: perfect, or lagged by
/// `[twin] attention_lag_slots`, clamped to the data's slots.
int attention_report_slot(const TwinConfig& config, int slots_per_round, int round, int i,
                          int slots);

}  // namespace dtec::twin
