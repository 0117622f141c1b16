#pragma once
/// How a statement of the paper is judged against our numbers: from a
/// measured quantity's 95% confidence interval (over seeds, or over the
/// seeds' paired differences), never from bare means. "Agrees" only where
/// the interval excludes the contrary, "differs" only where it excludes the
/// statement, "inconclusive" where it straddles. docs/reproduce.md states
/// every rule.
#include <initializer_list>
#include <span>
#include <string_view>

#include "dtec/reproduce/stats.hpp"

namespace dtec::reproduce {

enum class Verdict {
  kAgrees,
  kInconclusive,
  kDiffers,
  kNotTestable,  ///< the statement is about more rounds than the profile runs
  kNoClaim,      ///< the paper states nothing checkable (no number, no direction)
};

/// "agrees", "inconclusive", "differs", "not testable at this length",
/// "no claim to check".
std::string_view verdict_word(Verdict v);

/// The statement "the quantity exceeds `threshold`": agrees if the interval
/// lies above it, differs if it lies at or below it, else inconclusive (also
/// with a single sample, whose interval is unknown).
Verdict exceeds(const MeanCi& m, double threshold = 0.0);

/// The statement "the quantity is at least `threshold`" (a requirement met,
/// such as hfQoE ≥ hfQoE_th): agrees if the interval lies at or above it,
/// differs if it lies below it.
Verdict at_least(const MeanCi& m, double threshold);

/// The statement "the quantity is within ±tolerance of `centre`": agrees if
/// the whole interval lies inside the band, differs if it lies wholly
/// outside, else inconclusive. The tolerance is fixed by the statement, never
/// taken from the data's spread.
Verdict within(const MeanCi& m, double centre, double tolerance);

/// A statement made of parts that must all hold: differs if any part
/// differs, agrees if every part agrees, else inconclusive.
Verdict all_of(std::span<const Verdict> parts);
Verdict all_of(std::initializer_list<Verdict> parts);

}  // namespace dtec::reproduce
