#pragma once
/// The slot JSON of `dtec eval` (docs/eval.md): one slot's inputs per user.
/// Read strictly: every field is validated against the configuration and a
/// bad one is an InputError naming the file and the JSON path (or line).
#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/tile_counts.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"

namespace dtec::cli {

/// One slot of `dtec eval`: what the model needs besides the parameters.
struct SlotInput {
  /// N_{k,1..3} summing to N; channel_gain > 0; the biases in absolute units
  /// (rate_bias_bps, cpu_bias_hz: finite), BiasUnit::kAbsolute.
  model::SlotConditions conditions;
  /// r_{k,1..3} > 0, taken as given; bandwidth_hz, cpu_hz ≥ 0, Σ ≤ B_max and f_max.
  model::Allocation allocation;
};

/// Parses slot JSON already in memory; `name` is used in messages.
SlotInput parse_slot(std::string_view text, std::string_view name, const SystemConfig& system);

/// Reads and parses a slot file (missing, directory, unreadable: InputError).
SlotInput read_slot(const std::filesystem::path& path, const SystemConfig& system);

/// The model's outcome of a slot read by parse_slot (model::evaluate_slot:
/// eqs. 2-8 per user, 14).
model::SlotOutcome evaluate_slot(const model::SystemParams& params, const SlotInput& slot);

}  // namespace dtec::cli
