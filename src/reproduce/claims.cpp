#include "dtec/reproduce/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "claims_detail.hpp"
#include "dtec/experiment/table_iv.hpp"

namespace dtec::reproduce {
using namespace claims_detail;
namespace {

using experiment::kTableIv;
using experiment::TableIvRow;
using policy::kAvg;
using policy::kAvg2k;
using policy::kCddpg;
using policy::kFperCddpg;
using policy::kOfflineDdpg;
using policy::kPerCddpg;

/// Table IV's rows of `algorithm`, by users ascending.
std::vector<const TableIvRow*> rows_by_users(const char* algorithm) {
  std::vector<const TableIvRow*> rows;
  for (const TableIvRow& r : kTableIv) {
    if (std::string_view(r.algorithm) == algorithm) rows.push_back(&r);
  }
  std::sort(rows.begin(), rows.end(), [](auto* x, auto* y) { return x->users < y->users; });
  return rows;
}

/// The paper's two statements on Table IV: the algorithms at K = 4 against
/// the first (uniform replay), and FPER-CDDPG over the users. Medians of
/// many timed updates on one machine, one measurement per row: no interval.
void table_iv_claims(std::vector<Claim>& out, const registry::Registry& table,
                     const nlohmann::json& timing) {
  std::vector<const TableIvRow*> at_k;
  for (const TableIvRow& r : kTableIv) {
    if (r.users == experiment::kTableIvUsers) at_k.push_back(&r);
  }
  std::string paper, ours;
  for (std::size_t i = 0; i < at_k.size(); ++i) {
    const std::string name = display_name(table, at_k[i]->algorithm);
    const double p = at_k[i]->paper_ms, o = experiment::measured_ms(timing, *at_k[i]);
    const double p0 = at_k[0]->paper_ms, o0 = experiment::measured_ms(timing, *at_k[0]);
    paper += fmt::format("{}{} {:.2f} ms{}", i ? ", " : "", name, p,
                         i ? fmt::format(" ({:.1f}×)", p / p0) : "");
    ours += fmt::format("{}{} {:.3f} ms{}", i ? ", " : "", name, o,
                        i ? fmt::format(" ({:.2f}×)", o / o0) : "");
  }
  const double c = experiment::measured_ms(timing, experiment::table_iv_row(kCddpg, experiment::kTableIvUsers));
  const double p = experiment::measured_ms(timing, experiment::table_iv_row(kPerCddpg, experiment::kTableIvUsers));
  const double f = experiment::measured_ms(timing, experiment::table_iv_row(kFperCddpg, experiment::kTableIvUsers));
  out.push_back({"Table IV",
                 "Prioritised replay makes an update much dearer: " + paper +
                     ", on an RTX 3060 laptop GPU.",
                 ours + ", one CPU core",
                 (p > kPerCostFactor * c && f > p) ? Verdict::kAgrees : Verdict::kDiffers,
                 fmt::format("our prioritised updates cost {} and {} over uniform (rule: PER-CDDPG "
                             "over {:g}× CDDPG, FPER-CDDPG above PER-CDDPG)",
                             percent(p - c, c), percent(f - c, c), kPerCostFactor)});
  const std::vector<const TableIvRow*> by_k = rows_by_users(kFperCddpg);
  std::string paper_ms, users, ours_ms;
  std::vector<double> ms;
  for (std::size_t i = 0; i < by_k.size(); ++i) {
    const char* sep = i ? " / " : "";
    paper_ms += fmt::format("{}{:.2f}", sep, by_k[i]->paper_ms);
    users += fmt::format("{}{}", sep, by_k[i]->users);
    ms.push_back(experiment::measured_ms(timing, *by_k[i]));
    ours_ms += fmt::format("{}{:.3f}", sep, ms.back());
  }
  const TableIvRow& lo = *by_k.front();
  const TableIvRow& hi = *by_k.back();
  const bool grows = std::is_sorted(ms.begin(), ms.end());
  out.push_back({"Table IV",
                 fmt::format("{}'s update time grows only slightly with the users: {} ms at K = "
                             "{} ({:+.0f}% from {} to {}).",
                             display_name(table, kFperCddpg), paper_ms, users,
                             100.0 * (hi.paper_ms - lo.paper_ms) / lo.paper_ms, lo.users,
                             hi.users),
                 ours_ms + " ms",
                 grows && ms.back() / ms.front() < kUsersCostFactor ? Verdict::kAgrees
                                                                    : Verdict::kDiffers,
                 fmt::format("{} from {} to {} users (rule: never falling, under {:g}× from the "
                             "fewest to the most users)",
                             percent(ms.back() - ms.front(), ms.front()), lo.users, hi.users,
                             kUsersCostFactor)});
}

void headline_claims(std::vector<Claim>& out, const CurveView& v) {
  if (v.has(kFperCddpg)) {
    const std::vector<std::string> bench = v.paper_algorithms(kFperCddpg);
    const std::string statement =
        "FPER-CDDPG outperforms all benchmarks after longer rounds of DT updates (reward).";
    if (v.rounds() < kLongRunRounds) {
      out.push_back(not_testable("Headline", statement, v,
                                 fmt::format("needs runs of at least {} rounds", kLongRunRounds)));
    } else {
      const Dominance d = dominates(v, kFperCddpg, bench, &Tail::reward, true, 2, "");
      out.push_back({"Headline", statement, values_of(v, {kFperCddpg}, &Tail::reward, 2) +
                                                "; " + values_of(v, bench, &Tail::reward, 2),
                     d.verdict, d.by});
    }
    const Dominance lat = dominates(v, kFperCddpg, bench, &Tail::latency_ms, false, 1, " ms");
    const Dominance del = dominates(v, kFperCddpg, bench, &Tail::delivery_rate, true, 4, "");
    const Dominance qoe = dominates(v, kFperCddpg, bench, &Tail::qoe, true, 3, "");
    out.push_back({"Headline",
                   "FPER-CDDPG outperforms the benchmarks in average latency, QoE and successful "
                   "delivery rate (the abstract).",
                   fmt::format("FPER-CDDPG latency {} ms, QoE {}, delivery rate {}",
                               pm(v.of(kFperCddpg).latency_ms, 1), pm(v.of(kFperCddpg).qoe, 3),
                               pm(v.of(kFperCddpg).delivery_rate, 4)),
                   all_of({lat.verdict, qoe.verdict, del.verdict}),
                   fmt::format("latency: {} ({}); QoE: {} ({}); delivery rate: {} ({})", lat.by,
                               verdict_word(lat.verdict), qoe.by, verdict_word(qoe.verdict),
                               del.by, verdict_word(del.verdict))});
  }
  if (v.has(kOfflineDdpg)) {
    std::vector<Verdict> parts;
    std::string ours, by;
    for (const char* alg : {kCddpg, kPerCddpg, kFperCddpg}) {
      if (!v.has(alg)) continue;
      const MeanCi d = paired_difference(v.of(alg).reward, v.of(kOfflineDdpg).reward);
      parts.push_back(exceeds(d));
      by += fmt::format("{}{} − offline DDPG = {}", by.empty() ? "" : ", ", v.name(alg),
                        signed_pm(d, 2));
    }
    if (!parts.empty()) {
      out.push_back({"Headline",
                     "CDDPG, PER-CDDPG and FPER-CDDPG outperform (offline) DDPG significantly.",
                     values_of(v, {kCddpg, kPerCddpg, kFperCddpg, kOfflineDdpg}, &Tail::reward, 2),
                     all_of(parts), by + " (paired by seed; each must exceed 0)"});
    }
  }
  if (v.has(kOfflineDdpg) && v.has(kAvg)) {
    const std::string statement = fmt::format(
        "After {} DT update rounds, DDPG mostly outperforms Average Allocation.",
        kDdpgBeatsAvgRound);
    if (v.window_start() < kDdpgBeatsAvgRound) {
      out.push_back(not_testable(
          "Headline", statement, v,
          fmt::format("needs means over rounds after round {}", kDdpgBeatsAvgRound)));
    } else {
      const MeanCi d = paired_difference(v.of(kOfflineDdpg).reward, v.of(kAvg).reward);
      out.push_back({"Headline", statement, values_of(v, {kOfflineDdpg, kAvg}, &Tail::reward, 2),
                     exceeds(d),
                     "offline DDPG − Average = " + signed_pm(d, 2) + " (paired by seed)"});
    }
  }
}

void fig4_claims(std::vector<Claim>& out, const CurveView& v) {
  if (v.has(kAvg2k)) {
    const MeanCi& m = v.of(kAvg2k).reward;
    out.push_back(
        {"Fig. 4",
         fmt::format("The 2K baseline's reward stays steady, fluctuating around {:g}.", kFig4Level),
         "2K + Average Allocation: " + pm(m),
         within(m, kFig4Level, kFig4LevelTolerance * kFig4Level),
         fmt::format("{:+.2f} ({}) from {:g}; the interval must lie within ±{:g}% ({:.2f} to "
                     "{:.2f})",
                     m.mean - kFig4Level, percent(m.mean - kFig4Level, kFig4Level), kFig4Level,
                     100 * kFig4LevelTolerance, kFig4Level * (1 - kFig4LevelTolerance),
                     kFig4Level * (1 + kFig4LevelTolerance))});
  }
  if (v.has(kAvg) && v.has(kAvg2k)) {
    const std::string statement = fmt::format(
        "Average Allocation (attention-based adaptive resolution) beats the 2K baseline after "
        "about {} rounds.",
        kAvgBeats2kRound);
    if (v.window_start() < kAvgBeats2kRound) {
      out.push_back(not_testable(
          "Fig. 4", statement, v,
          fmt::format("needs means over rounds after round {}", kAvgBeats2kRound)));
    } else {
      const MeanCi d = paired_difference(v.of(kAvg).reward, v.of(kAvg2k).reward);
      out.push_back({"Fig. 4", statement, values_of(v, {kAvg, kAvg2k}, &Tail::reward, 2),
                     exceeds(d), "Average − 2K = " + signed_pm(d, 2) + " (paired by seed)"});
    }
  }
  if (v.has(kCddpg) && v.has(kPerCddpg) && v.has(kFperCddpg)) {
    const std::string statement = "After long runs, CDDPG < PER-CDDPG < FPER-CDDPG in reward.";
    if (v.rounds() < kLongRunRounds) {
      out.push_back(not_testable("Fig. 4", statement, v,
                                 fmt::format("needs runs of at least {} rounds", kLongRunRounds)));
    } else {
      const MeanCi pc = paired_difference(v.of(kPerCddpg).reward, v.of(kCddpg).reward);
      const MeanCi fp = paired_difference(v.of(kFperCddpg).reward, v.of(kPerCddpg).reward);
      out.push_back({"Fig. 4", statement,
                     values_of(v, {kCddpg, kPerCddpg, kFperCddpg}, &Tail::reward, 2),
                     all_of({exceeds(pc), exceeds(fp)}),
                     fmt::format("PER − CDDPG = {}, FPER − PER = {} (paired by seed; both must "
                                 "exceed 0)",
                                 signed_pm(pc, 2), signed_pm(fp, 2))});
    }
  }
}

void fig5_claims(std::vector<Claim>& out, const CurveView& v, double hfqoe_th) {
  const std::vector<std::string> paper = v.paper_algorithms();
  if (v.has(kOfflineDdpg)) {
    const Dominance lat = dominates(v, kOfflineDdpg, paper, &Tail::latency_ms, true, 1, " ms");
    out.push_back({"Fig. 5a", "Offline DDPG has the highest latency.",
                   values_of(v, paper, &Tail::latency_ms, 1, " ms"), lat.verdict, lat.by});
    const Dominance del = dominates(v, kOfflineDdpg, paper, &Tail::delivery_rate, false, 4, "");
    out.push_back({"Fig. 5a", "Offline DDPG has the lowest successful delivery rate.",
                   values_of(v, paper, &Tail::delivery_rate, 4), del.verdict, del.by});
    const std::vector<std::string> others = v.paper_algorithms(kOfflineDdpg);
    std::vector<Verdict> parts;
    std::string widest;
    double widest_gap = -1;
    for (std::size_t i = 0; i < others.size(); ++i) {
      for (std::size_t j = i + 1; j < others.size(); ++j) {
        const MeanCi d =
            paired_difference(v.of(others[i]).delivery_rate, v.of(others[j]).delivery_rate);
        parts.push_back(within(d, 0.0, kDeliveryLevelTolerance));
        const double reach = std::max(std::abs(d.lo()), std::abs(d.hi()));
        if (reach > widest_gap || std::isnan(reach)) {
          widest_gap = reach;
          widest = fmt::format("{} − {} = {}", v.name(others[i]), v.name(others[j]),
                               signed_pm(d, 4));
        }
      }
    }
    if (!parts.empty()) {
      out.push_back({"Fig. 5a", "The other algorithms have the same level of delivery rate.",
                     values_of(v, others, &Tail::delivery_rate, 4), all_of(parts),
                     fmt::format("widest pair: {}; every paired difference's interval must lie "
                                 "within ±{}",
                                 widest, kDeliveryLevelTolerance)});
    }
  }
  if (v.has(kAvg2k)) {
    const Dominance lat = dominates(v, kAvg2k, paper, &Tail::latency_ms, false, 1, " ms");
    out.push_back({"Fig. 5a", "The 2K baseline has the lowest latency of all.",
                   values_of(v, paper, &Tail::latency_ms, 1, " ms"), lat.verdict, lat.by});
  }
  if (v.has(kFperCddpg)) {
    const Dominance q = dominates(v, kFperCddpg, paper, &Tail::qoe, true, 3, "");
    out.push_back({"Fig. 5b", "FPER-CDDPG achieves the highest QoE of all.",
                   values_of(v, paper, &Tail::qoe, 3), q.verdict, q.by});
  }
  if (!paper.empty()) {
    std::vector<Verdict> parts;
    std::string below;
    for (const std::string& alg : paper) {
      parts.push_back(at_least(v.of(alg).hfqoe, hfqoe_th));
      if (parts.back() != Verdict::kAgrees) {
        below += fmt::format("{}{} {} ({})", below.empty() ? "" : ", ", v.name(alg),
                             pm(v.of(alg).hfqoe, 4), verdict_word(parts.back()));
      }
    }
    out.push_back({"Fig. 5b",
                   fmt::format("Every algorithm of the paper meets hfQoE_th = {}.", hfqoe_th),
                   values_of(v, paper, &Tail::hfqoe, 4), all_of(parts),
                   fmt::format("each interval must lie at or above {} (the oracle, the causal "
                               "bound and dt-opt are ours and not counted){}",
                               hfqoe_th, below.empty() ? "" : "; not shown to be met: " + below)});
  }
}

}  // namespace

std::vector<Claim> check_claims(const Aggregates& a, const Plan& plan) {
  std::vector<Claim> out;
  const SystemConfig& sys = plan.profile.config.system;
  const CurveView v(a, plan.policies);
  headline_claims(out, v);
  fig4_claims(out, v);
  fig5_claims(out, v, sys.hfqoe_th);
  sweep_claims(out, a, sys.hfqoe_th);
  if (a.timing) table_iv_claims(out, plan.policies, *a.timing);
  return out;
}

}  // namespace dtec::reproduce
