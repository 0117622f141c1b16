#include <fmt/format.h>

#include <cmath>

#include "claims_detail.hpp"

namespace dtec::reproduce::claims_detail {
namespace {

std::size_t index_of(const SweepResult& r, const std::string& alg) {
  for (std::size_t i = 0; i < r.algorithms.size(); ++i) {
    if (r.algorithms[i] == alg) return i;
  }
  return r.algorithms.size();
}

/// "v1: m1, v2: m2, ..." of one algorithm over a sweep.
std::string sweep_values(const SweepResult& r, std::size_t alg, MeanCi Tail::*metric, int digits) {
  std::string s;
  for (std::size_t v = 0; v < r.values.size(); ++v) {
    s += fmt::format("{}{:g}: {}", v ? ", " : "", sweep_display_value(r.parameter, r.values[v]),
                     pm(r.tail[alg][v].*metric, digits));
  }
  return s;
}

/// The sweep value nearest `value` (the paper's setting of the parameter).
std::size_t nearest_value(const SweepResult& r, double value) {
  std::size_t best = 0;
  for (std::size_t v = 1; v < r.values.size(); ++v) {
    if (std::abs(r.values[v] - value) < std::abs(r.values[best] - value)) best = v;
  }
  return best;
}

/// "`metric` rises (falls) with the swept parameter", paired by seed: agrees
/// if the first-to-last difference excludes zero in the stated direction
/// and no step between neighbouring values goes the other way beyond its
/// interval; differs if the first-to-last interval lies on the other side
/// of zero (a flat sequence included) or a step goes significantly the
/// other way; inconclusive otherwise.
Dominance trend(const SweepResult& r, std::size_t alg, MeanCi Tail::*metric, bool rising,
                int digits) {
  if (r.values.size() < 2) return {Verdict::kInconclusive, "a single value"};
  auto along = [&](std::size_t to, std::size_t from) {
    const MeanCi d = paired_difference(r.tail[alg][to].*metric, r.tail[alg][from].*metric);
    return rising ? d : negated(d);
  };
  std::string against;
  for (std::size_t i = 0; i + 1 < r.values.size(); ++i) {
    const MeanCi step = along(i + 1, i);
    if (exceeds(negated(step)) == Verdict::kAgrees) {
      against += fmt::format("{}{:g} → {:g}: {}", against.empty() ? "" : ", ",
                             sweep_display_value(r.parameter, r.values[i]),
                             sweep_display_value(r.parameter, r.values[i + 1]),
                             signed_pm(rising ? step : negated(step), digits));
    }
  }
  const MeanCi total = along(r.values.size() - 1, 0);
  const Verdict v = against.empty() ? exceeds(total) : Verdict::kDiffers;
  return {v, fmt::format("first to last value {} (paired by seed; must be {} 0){}",
                         signed_pm(rising ? total : negated(total), digits),
                         rising ? "above" : "below",
                         against.empty() ? "" : "; steps the other way: " + against)};
}

void trend_claim(std::vector<Claim>& out, const Aggregates& a, SweepParameter p,
                 const std::string& figure, const std::string& statement, MeanCi Tail::*metric,
                 bool rising, int digits = 2) {
  const SweepResult* r = a.sweep(p);
  if (!r) return;
  const std::size_t i = index_of(*r, kProposedAlgorithm);
  if (i == r->algorithms.size()) return;
  const Dominance t = trend(*r, i, metric, rising, digits);
  out.push_back({figure, statement,
                 "FPER-CDDPG, " + sweep_label(p) + " → " + sweep_values(*r, i, metric, digits),
                 t.verdict, t.by});
}

void fig6_claims(std::vector<Claim>& out, const Aggregates& a) {
  for (SweepParameter p : {SweepParameter::kAlpha, SweepParameter::kBeta}) {
    const SweepResult* r = a.sweep(p);
    if (!r) continue;
    out.push_back({"Fig. 6",
                   fmt::format("{} changes the reward (the text states no numbers or direction).",
                               sweep_label(p)),
                   "FPER-CDDPG, " + sweep_label(p) + " → " + sweep_values(*r, 0, &Tail::reward, 2),
                   Verdict::kNoClaim, ""});
  }
  const SweepResult* r = a.sweep(SweepParameter::kMu);
  if (!r) return;
  const std::size_t ref = nearest_value(*r, kTableIiMu);
  std::vector<Verdict> parts;
  std::string diffs;
  for (std::size_t v = 0; v < r->values.size(); ++v) {
    if (v == ref || r->values[v] < kMuCloseToOne) continue;
    const MeanCi d = paired_relative_difference(r->tail[0][v].reward, r->tail[0][ref].reward);
    parts.push_back(within(d, 0.0, kMuRewardTolerance));
    diffs += fmt::format("{}μ = {:g}: {:+.2f}% ± {:.2f}%", diffs.empty() ? "" : ", ", r->values[v],
                         100 * d.mean, 100 * d.ci95);
  }
  if (parts.empty()) return;
  out.push_back({"Fig. 6c", "The reward differs little between values of μ close to 1.",
                 "FPER-CDDPG, μ → " + sweep_values(*r, 0, &Tail::reward, 2), all_of(parts),
                 fmt::format("against μ = {:g}, paired by seed: {}; each interval must lie within "
                             "±{:g}% of the reward",
                             r->values[ref], diffs, 100 * kMuRewardTolerance)});
}

/// Figs. 9b and 10b: FPER-CDDPG's QoE stays within kQoeLevelTolerance of its
/// QoE at the paper's setting, and hfQoE meets its threshold, at every value.
void qoe_level_claim(std::vector<Claim>& out, const Aggregates& a, SweepParameter p,
                     double paper_value, double hfqoe_th) {
  const SweepResult* r = a.sweep(p);
  if (!r) return;
  const std::size_t i = index_of(*r, kProposedAlgorithm);
  if (i == r->algorithms.size()) return;
  const std::size_t ref = nearest_value(*r, paper_value);
  std::vector<Verdict> parts;
  std::string qoe, low;
  for (std::size_t v = 0; v < r->values.size(); ++v) {
    parts.push_back(at_least(r->tail[i][v].hfqoe, hfqoe_th));
    if (parts.back() != Verdict::kAgrees) {
      low += fmt::format("{}{:g}: {}", low.empty() ? "" : ", ",
                         sweep_display_value(p, r->values[v]), pm(r->tail[i][v].hfqoe, 4));
    }
    if (v == ref) continue;
    const MeanCi d = paired_relative_difference(r->tail[i][v].qoe, r->tail[i][ref].qoe);
    parts.push_back(within(d, 0.0, kQoeLevelTolerance));
    qoe += fmt::format("{}{:g}: {:+.1f}% ± {:.1f}%", qoe.empty() ? "" : ", ",
                       sweep_display_value(p, r->values[v]), 100 * d.mean, 100 * d.ci95);
  }
  const bool cpu = p == SweepParameter::kCpuMax;
  out.push_back({cpu ? "Fig. 9b" : "Fig. 10b",
                 fmt::format("FPER-CDDPG keeps its QoE level and meets hfQoE_th = {} at every {}.",
                             hfqoe_th, cpu ? "f_max" : "B_max"),
                 fmt::format("QoE {}; hfQoE {}", sweep_values(*r, i, &Tail::qoe, 3),
                             sweep_values(*r, i, &Tail::hfqoe, 4)),
                 all_of(parts),
                 fmt::format("QoE against {:g}, paired by seed: {} (each interval within ±{:g}%); "
                             "hfQoE's interval at or above {} at every value{}",
                             sweep_display_value(p, r->values[ref]), qoe, 100 * kQoeLevelTolerance,
                             hfqoe_th, low.empty() ? "" : "; not shown to be met: " + low)});
}

}  // namespace

void sweep_claims(std::vector<Claim>& out, const Aggregates& a, double hfqoe_th) {
  fig6_claims(out, a);
  trend_claim(out, a, SweepParameter::kDeadline, "Fig. 7a",
              "A lower T_th makes the deadline harder to meet: the reward rises with T_th.",
              &Tail::reward, true);
  trend_claim(out, a, SweepParameter::kHfqoeThreshold, "Fig. 7b",
              "A higher hfQoE_th lowers the reward.", &Tail::reward, false);
  trend_claim(out, a, SweepParameter::kCompressionRatio, "Fig. 7c",
              "A higher compression ratio ω downloads faster: the reward rises with ω.",
              &Tail::reward, true);
  trend_claim(out, a, SweepParameter::kUsers, "Fig. 8a",
              "The average latency rises with the number of users.", &Tail::latency_ms, true, 1);
  trend_claim(out, a, SweepParameter::kUsers, "Fig. 8a",
              "The successful delivery rate falls with the number of users.",
              &Tail::delivery_rate, false, 4);
  trend_claim(out, a, SweepParameter::kUsers, "Fig. 8b",
              "The average QoE per user falls with the number of users.", &Tail::qoe, false, 3);
  trend_claim(out, a, SweepParameter::kUsers, "Fig. 8b",
              "More users make hfQoE_th harder to meet (hfQoE falls).", &Tail::hfqoe, false, 4);
  trend_claim(out, a, SweepParameter::kCpuMax, "Fig. 9a",
              "A higher f_max lowers the average latency.", &Tail::latency_ms, false, 1);
  trend_claim(out, a, SweepParameter::kBandwidthMax, "Fig. 10a",
              "A higher B_max lowers the average latency.", &Tail::latency_ms, false, 1);
  qoe_level_claim(out, a, SweepParameter::kCpuMax, kTableIiCpuMaxHz, hfqoe_th);
  qoe_level_claim(out, a, SweepParameter::kBandwidthMax, kTableIiBandwidthMaxHz, hfqoe_th);
}

}  // namespace dtec::reproduce::claims_detail
