#include "dtec/replay/replay_config.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace dtec::replay {

std::string_view to_string(ReplayKind kind) {
  switch (kind) {
    case ReplayKind::kUniform: return "uniform";
    case ReplayKind::kPrioritized: return "per";
    case ReplayKind::kFreshness: return "fper";
  }
  return "unknown";
}

namespace {
[[noreturn]] void reject(const char* field, double value, const char* expected) {
  throw std::invalid_argument(std::string("ReplayConfig.") + field + " = " +
                              std::to_string(value) + ": expected " + expected);
}

void check_unit_interval(const char* field, double value) {
  if (!(value >= 0.0 && value <= 1.0)) reject(field, value, "a value in [0, 1]");
}

void check_epsilon(const char* field, double value) {
  // Below ~1e-260 the smallest P(m) underflows and the largest importance
  // weight becomes infinite; 1e-12 keeps far away from that.
  if (!(value >= 1e-12) || !std::isfinite(value)) reject(field, value, "a finite value >= 1e-12");
}
}  // namespace

void ReplayConfig::validate() const {
  // Sampled slots are returned as uint32 indices.
  if (capacity == 0 || capacity > UINT32_MAX)
    reject("capacity", static_cast<double>(capacity), "an integer in [1, 2^32 - 1]");
  if (kind != ReplayKind::kUniform && kind != ReplayKind::kPrioritized &&
      kind != ReplayKind::kFreshness)
    reject("kind", static_cast<double>(kind), "uniform, per or fper");
  // β1 ≤ 1 (Schaul et al.'s α ∈ [0, 1]) also keeps p^β1 ≤ FLT_MAX, so the sum
  // of up to 2^32 leaves stays finite in double.
  check_unit_interval("priority_exponent", priority_exponent);
  check_unit_interval("importance_exponent", importance_exponent);
  check_unit_interval("importance_exponent_final", importance_exponent_final);
  check_epsilon("priority_epsilon", priority_epsilon);
  check_epsilon("freshness_epsilon", freshness_epsilon);
  if (!(mu > 0.0 && mu <= 1.0)) reject("mu", mu, "a value in (0, 1]");
}

double ReplayConfig::importance_exponent_at(std::uint64_t sample_calls) const {
  if (importance_anneal_steps == 0) return importance_exponent;
  // The cap: past the schedule β2 stays at importance_exponent_final
  // (mlpack's annealing had none and grew β past 1).
  if (sample_calls >= importance_anneal_steps) return importance_exponent_final;
  const double fraction =
      static_cast<double>(sample_calls) / static_cast<double>(importance_anneal_steps);
  return importance_exponent + (importance_exponent_final - importance_exponent) * fraction;
}

}  // namespace dtec::replay
