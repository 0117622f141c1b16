#pragma once
// What the claim checks share (private to src/reproduce): the per-run means
// of Figs. 4 and 5 as one view, paired comparisons against a direction, and
// the fixed tolerances of docs/reproduce.md.
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/claims.hpp"
#include "dtec/reproduce/plots.hpp"
#include "number_text.hpp"

namespace dtec::reproduce::claims_detail {

using policy::kFperCddpg;

// The numbers a statement names and its test uses, each written once so
// that the text cannot disagree with the test.
inline constexpr double kFig4Level = 53.0;       ///< the 2K reward "fluctuating around 53"
inline constexpr int kAvgBeats2kRound = 500;     ///< Average beats 2K "after about 500 rounds"
inline constexpr int kDdpgBeatsAvgRound = 2000;  ///< DDPG beats Average "after 2000 DT update rounds"
/// "Prioritised replay makes an update much dearer": PER-CDDPG's update
/// costs more than this many times CDDPG's.
inline constexpr double kPerCostFactor = 2.0;
/// "grows only slightly with the users": under this factor from the fewest
/// to the most users.
inline constexpr double kUsersCostFactor = 2.0;

// Table II's settings, which the sweeps of μ, f_max and B_max compare
// against (the configuration's defaults; tests/reproduce checks they agree).
inline constexpr double kTableIiMu = 0.95;
inline constexpr double kTableIiCpuMaxHz = 15e9;
inline constexpr double kTableIiBandwidthMaxHz = 10e6;
/// "values of μ close to 1": those at or above this.
inline constexpr double kMuCloseToOne = 0.9;

// Fixed tolerances of the statements that say "about" or "the same level"
// (docs/reproduce.md): set by what the statement means, never by the data.
inline constexpr double kFig4LevelTolerance = 0.02;    ///< "fluctuating around 53": ±2% of kFig4Level
inline constexpr double kDeliveryLevelTolerance = 0.01;  ///< "the same level of delivery rate"
inline constexpr double kMuRewardTolerance = 0.01;     ///< "not significant" between μ: ±1% of the reward
inline constexpr double kQoeLevelTolerance = 0.05;     ///< "keeps its QoE level": ±5% of the QoE


inline MeanCi negated(MeanCi m) {
  m.mean = -m.mean;
  for (double& x : m.samples) x = -x;
  return m;
}

/// "+0.02 ± 0.06" (a paired difference).
inline std::string signed_pm(const MeanCi& d, int digits) {
  if (std::isnan(d.ci95)) return fmt::format("{:+.{}f}", d.mean, digits);
  return fmt::format("{:+.{}f} ± {:.{}f}", d.mean, digits, d.ci95, digits);
}

/// Statements about the per-run means of Figs. 4 and 5 (the curves' last
/// rounds), their algorithms known by their rows in `table`.
class CurveView {
public:
  CurveView(const Aggregates& a, const registry::Registry& table) : a_(a), table_(table) {}
  bool has(const std::string& alg) const { return a_.curve_index(alg) >= 0; }
  const Tail& of(const std::string& alg) const {
    return a_.fig5[static_cast<std::size_t>(a_.curve_index(alg))];
  }
  /// The paper's algorithms that ran, `except` left out (the oracle, the
  /// causal bound and dt-opt are ours, and no statement of the paper is
  /// about them).
  std::vector<std::string> paper_algorithms(const std::string& except = "") const {
    std::vector<std::string> out;
    for (const auto& alg : a_.curve_algorithms) {
      if (table_.at(alg).in_paper && alg != except) out.push_back(alg);
    }
    return out;
  }
  /// How the report names an algorithm.
  std::string name(const std::string& alg) const { return display_name(table_, alg); }
  /// The first round of the window the per-run means cover, counted from 0.
  int window_start() const { return a_.curve_rounds - a_.curve_tail_rounds; }
  int rounds() const { return a_.curve_rounds; }

private:
  const Aggregates& a_;
  const registry::Registry& table_;
};

/// "`subject` is better than every other of `others` in `metric`" (higher
/// if `higher`), paired by seed: agrees only if every paired difference's
/// interval excludes zero in the stated direction.
struct Dominance {
  Verdict verdict;
  std::string by;  ///< the closest competitor's paired difference
};
inline Dominance dominates(const CurveView& v, const std::string& subject,
                    const std::vector<std::string>& others, MeanCi Tail::*metric, bool higher,
                    int digits, const std::string& unit) {
  std::vector<Verdict> parts;
  std::string closest;
  MeanCi closest_d;
  for (const std::string& o : others) {
    if (o == subject) continue;
    MeanCi d = paired_difference(v.of(subject).*metric, v.of(o).*metric);
    if (!higher) d = negated(d);
    parts.push_back(exceeds(d));
    if (closest.empty() || d.mean < closest_d.mean) closest = o, closest_d = d;
  }
  if (closest.empty()) return {Verdict::kInconclusive, "nothing to compare with"};
  return {all_of(parts),
          // closest_d is the difference in the claim's favour (closest −
          // subject where lower is better); shown as subject − closest.
          fmt::format("closest: {} − {} = {}{} ({}; paired by seed)", v.name(subject),
                      v.name(closest),
                      signed_pm(higher ? closest_d : negated(closest_d), digits), unit,
                      higher ? "must exceed 0" : "must be below 0")};
}

/// The values of every algorithm of `algs`: "A 1.00 ± 0.10, B ...".
inline std::string values_of(const CurveView& v, const std::vector<std::string>& algs,
                      MeanCi Tail::*metric, int digits, const std::string& unit = "") {
  std::string s;
  for (const std::string& alg : algs) {
    s += fmt::format("{}{} {}{}", s.empty() ? "" : ", ", v.name(alg),
                     pm(v.of(alg).*metric, digits), unit);
  }
  return s;
}

/// A statement about a later stage of a run than the profile reaches.
inline Claim not_testable(const std::string& figure, const std::string& statement, const CurveView& v,
                   const std::string& needs) {
  return {figure, statement,
          fmt::format("{} rounds, means over rounds {}-{}", v.rounds(), v.window_start() + 1,
                      v.rounds()),
          Verdict::kNotTestable, needs};
}

/// Figs. 6-10: the sweeps' statements (claims_sweeps.cpp).
void sweep_claims(std::vector<Claim>& out, const Aggregates& a, double hfqoe_th);

}  // namespace dtec::reproduce::claims_detail
