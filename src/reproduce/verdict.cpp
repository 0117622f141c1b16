#include "dtec/reproduce/verdict.hpp"

#include <cmath>

namespace dtec::reproduce {

std::string_view verdict_word(Verdict v) {
  switch (v) {
    case Verdict::kAgrees: return "agrees";
    case Verdict::kInconclusive: return "inconclusive";
    case Verdict::kDiffers: return "differs";
    case Verdict::kNotTestable: return "not testable at this length";
    case Verdict::kNoClaim: return "no claim to check";
  }
  return "?";
}

namespace {
/// An interval is known with at least two samples (one gives NaN).
bool known(const MeanCi& m) { return m.n >= 2 && std::isfinite(m.mean) && std::isfinite(m.ci95); }
}  // namespace

Verdict exceeds(const MeanCi& m, double threshold) {
  if (!known(m)) return Verdict::kInconclusive;
  if (m.lo() > threshold) return Verdict::kAgrees;
  if (m.hi() <= threshold) return Verdict::kDiffers;
  return Verdict::kInconclusive;
}

Verdict at_least(const MeanCi& m, double threshold) {
  if (!known(m)) return Verdict::kInconclusive;
  if (m.lo() >= threshold) return Verdict::kAgrees;
  if (m.hi() < threshold) return Verdict::kDiffers;
  return Verdict::kInconclusive;
}

Verdict within(const MeanCi& m, double centre, double tolerance) {
  if (!known(m)) return Verdict::kInconclusive;
  if (m.lo() >= centre - tolerance && m.hi() <= centre + tolerance) return Verdict::kAgrees;
  if (m.lo() > centre + tolerance || m.hi() < centre - tolerance) return Verdict::kDiffers;
  return Verdict::kInconclusive;
}

Verdict all_of(std::span<const Verdict> parts) {
  bool all_agree = true;
  for (Verdict v : parts) {
    if (v == Verdict::kDiffers) return Verdict::kDiffers;
    all_agree = all_agree && v == Verdict::kAgrees;
  }
  return all_agree ? Verdict::kAgrees : Verdict::kInconclusive;
}

Verdict all_of(std::initializer_list<Verdict> parts) {
  return all_of(std::span<const Verdict>(parts.begin(), parts.size()));
}

}  // namespace dtec::reproduce
