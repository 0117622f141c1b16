#include "dtec/reproduce/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtec/experiment/policy_registry.hpp"
#include "dtec/experiment/table_iv.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/reproduce/plots.hpp"
#include "number_text.hpp"

namespace dtec::reproduce {
namespace {

using experiment::kTableIv;
using experiment::TableIvRow;
using policy::kAvg;
using policy::kAvg2k;
using policy::kCddpg;
using policy::kFperCddpg;
using policy::kOfflineDdpg;
using policy::kPerCddpg;

/// The algorithms the paper compares (the oracle is ours).
bool in_paper(const std::string& algorithm) { return experiment::policy_info(algorithm).in_paper; }

/// Claims about the ordering of the algorithms in Fig. 5's numbers.
class Fig5View {
public:
  explicit Fig5View(const Aggregates& a) : a_(a) {}
  bool has(const std::string& alg) const { return a_.curve_index(alg) >= 0; }
  const Tail& of(const std::string& alg) const {
    return a_.fig5[static_cast<std::size_t>(a_.curve_index(alg))];
  }
  std::vector<std::string> paper_algorithms() const {
    std::vector<std::string> out;
    for (const auto& alg : a_.curve_algorithms) {
      if (in_paper(alg)) out.push_back(alg);
    }
    return out;
  }
  /// The paper's algorithm that is extreme in a metric (highest if `max`).
  std::string extreme(MeanCi Tail::*metric, bool max) const {
    std::string best;
    for (const auto& alg : paper_algorithms()) {
      const double v = (of(alg).*metric).mean;
      if (best.empty() || (max ? v > (of(best).*metric).mean : v < (of(best).*metric).mean)) {
        best = alg;
      }
    }
    return best;
  }

private:
  const Aggregates& a_;
};

/// "`subject` is the highest (or lowest) of the paper's algorithms in `metric`".
void extreme_claim(std::vector<Claim>& out, const Fig5View& f5, const std::string& figure,
                   const std::string& statement, const std::string& subject,
                   MeanCi Tail::*metric, bool max, int digits, const std::string& unit) {
  const std::string top = f5.extreme(metric, max);
  const char* word = max ? "highest" : "lowest";
  std::string other;  // the best of the rest, to say by how much
  for (const auto& alg : f5.paper_algorithms()) {
    if (alg == top) continue;
    const double v = (f5.of(alg).*metric).mean;
    if (other.empty() || (max ? v > (f5.of(other).*metric).mean : v < (f5.of(other).*metric).mean)) {
      other = alg;
    }
  }
  const double s = (f5.of(subject).*metric).mean;
  if (top == subject) {
    const std::string next =
        other.empty() ? "" : fmt::format("; next: {} {}{}", display_name(other),
                                         pm(f5.of(other).*metric, digits), unit);
    out.push_back({figure, statement,
                   fmt::format("{} {}{}{}", display_name(subject), pm(f5.of(subject).*metric, digits),
                               unit, next),
                   "agrees",
                   other.empty() ? "" : fmt::format("by {:.{}f}{}", std::abs(s - (f5.of(other).*metric).mean),
                                                    digits, unit)});
  } else {
    out.push_back({figure, statement,
                   fmt::format("{}: {} {}{}; {} {}{}", word, display_name(top),
                               pm(f5.of(top).*metric, digits), unit, display_name(subject),
                               pm(f5.of(subject).*metric, digits), unit),
                   "differs",
                   fmt::format("{:.{}f}{} from the {}", std::abs((f5.of(top).*metric).mean - s), digits,
                               unit, word)});
  }
}

/// "rises", "falls" or "is not monotonic" over a sweep, for one algorithm.
struct Trend {
  bool rising = true, falling = true;
  std::string values;  ///< "v1: m1, v2: m2, ..."
};

Trend trend_of(const SweepResult& r, std::size_t alg, MeanCi Tail::*metric, int digits) {
  Trend t;
  for (std::size_t v = 0; v < r.values.size(); ++v) {
    const double m = (r.tail[alg][v].*metric).mean;
    if (v > 0) {
      const double prev = (r.tail[alg][v - 1].*metric).mean;
      t.rising = t.rising && m >= prev;
      t.falling = t.falling && m <= prev;
    }
    t.values += fmt::format("{}{:g}: {}", v ? ", " : "", sweep_display_value(r.parameter, r.values[v]),
                            pm(r.tail[alg][v].*metric, digits));
  }
  return t;
}

std::size_t index_of(const SweepResult& r, const std::string& alg) {
  for (std::size_t i = 0; i < r.algorithms.size(); ++i) {
    if (r.algorithms[i] == alg) return i;
  }
  return r.algorithms.size();
}

void monotonic_claim(std::vector<Claim>& out, const Aggregates& a, SweepParameter p,
                     const std::string& figure, const std::string& statement,
                     MeanCi Tail::*metric, bool want_rising, int digits = 2) {
  const SweepResult* r = a.sweep(p);
  if (!r) return;
  const std::size_t i = index_of(*r, kProposedAlgorithm);
  if (i == r->algorithms.size()) return;
  const Trend t = trend_of(*r, i, metric, digits);
  const bool ok = want_rising ? t.rising : t.falling;
  const double first = (r->tail[i].front().*metric).mean;
  const double last = (r->tail[i].back().*metric).mean;
  out.push_back({figure, statement, "FPER-CDDPG, " + sweep_label(p) + " → " + t.values,
                 ok ? "agrees" : "differs",
                 ok ? fmt::format("first to last value: {}", percent(last - first, first))
                    : fmt::format("not monotonic{}; first to last value: {}",
                                  (want_rising ? t.falling : t.rising) ? " (opposite direction)" : "",
                                  percent(last - first, first))});
}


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
/// the first (uniform replay), and FPER-CDDPG over the users.
void table_iv_claims(std::vector<Claim>& out, const nlohmann::json& timing) {
  std::vector<const TableIvRow*> at_k;
  for (const TableIvRow& r : kTableIv) {
    if (r.users == experiment::kTableIvUsers) at_k.push_back(&r);
  }
  std::string paper, ours;
  for (std::size_t i = 0; i < at_k.size(); ++i) {
    const std::string name = display_name(at_k[i]->algorithm);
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
                 ours + ", one CPU core", (p > 2 * c && f > p) ? "agrees" : "differs",
                 fmt::format("our prioritised updates cost {} and {} over uniform",
                             percent(p - c, c), percent(f - c, c))});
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
                             display_name(kFperCddpg), paper_ms, users,
                             100.0 * (hi.paper_ms - lo.paper_ms) / lo.paper_ms, lo.users,
                             hi.users),
                 ours_ms + " ms", grows && ms.back() / ms.front() < 2.0 ? "agrees" : "differs",
                 fmt::format("{} from {} to {} users", percent(ms.back() - ms.front(), ms.front()),
                             lo.users, hi.users)});
}

}  // namespace

std::vector<Claim> check_claims(const Aggregates& a, const Plan& plan) {
  std::vector<Claim> out;
  const SystemConfig& sys = plan.profile.config.system;
  const Fig5View f5(a);
  // Fig. 4
  if (f5.has(kAvg2k)) {
    const MeanCi& m = f5.of(kAvg2k).reward;
    const bool ok = std::abs(m.mean - 53.0) <= 0.02 * 53.0;
    out.push_back({"Fig. 4", "The 2K baseline's reward stays steady, fluctuating around 53.",
                   "2K + Average Allocation: " + pm(m), ok ? "agrees" : "differs",
                   fmt::format("{:+.2f} ({}) from 53 (tolerance ±2%)", m.mean - 53.0,
                               percent(m.mean - 53.0, 53.0))});
  }
  if (f5.has(kAvg) && f5.has(kAvg2k)) {
    const double d = f5.of(kAvg).reward.mean - f5.of(kAvg2k).reward.mean;
    out.push_back({"Fig. 4",
                   "Average Allocation (attention-based adaptive resolution) beats the 2K "
                   "baseline after about 500 rounds.",
                   fmt::format("Average Allocation {} vs 2K {}", pm(f5.of(kAvg).reward),
                               pm(f5.of(kAvg2k).reward)),
                   d > 0 ? "agrees" : "differs", fmt::format("Average − 2K = {:+.2f}", d)});
  }
  if (f5.has(kCddpg) && f5.has(kPerCddpg) && f5.has(kFperCddpg)) {
    const double c = f5.of(kCddpg).reward.mean, p = f5.of(kPerCddpg).reward.mean,
                 f = f5.of(kFperCddpg).reward.mean;
    const bool ok = c < p && p < f;
    out.push_back({"Fig. 4", "After long runs, CDDPG < PER-CDDPG < FPER-CDDPG in reward.",
                   fmt::format("CDDPG {}, PER-CDDPG {}, FPER-CDDPG {}", pm(f5.of(kCddpg).reward),
                               pm(f5.of(kPerCddpg).reward), pm(f5.of(kFperCddpg).reward)),
                   ok ? "agrees" : "differs",
                   fmt::format("PER − CDDPG = {:+.2f}, FPER − PER = {:+.2f}", p - c, f - p)});
  }
  // Fig. 5
  if (f5.has(kOfflineDdpg)) {
    extreme_claim(out, f5, "Fig. 5a", "Offline DDPG has the highest latency.", kOfflineDdpg,
                  &Tail::latency_ms, true, 1, " ms");
    extreme_claim(out, f5, "Fig. 5a", "Offline DDPG has the lowest successful delivery rate.",
                  kOfflineDdpg, &Tail::delivery_rate, false, 4, "");
    double mn = 1, mx = 0;
    for (const auto& alg : f5.paper_algorithms()) {
      if (alg == kOfflineDdpg) continue;
      mn = std::min(mn, f5.of(alg).delivery_rate.mean);
      mx = std::max(mx, f5.of(alg).delivery_rate.mean);
    }
    out.push_back({"Fig. 5a", "The other algorithms have the same level of delivery rate.",
                   fmt::format("from {:.4f} to {:.4f}", mn, mx),
                   mx - mn <= 0.01 ? "agrees" : "differs",
                   fmt::format("spread {:.4f} (tolerance 0.01)", mx - mn)});
  }
  if (f5.has(kAvg2k)) {
    extreme_claim(out, f5, "Fig. 5a", "The 2K baseline has the lowest latency of all.", kAvg2k,
                  &Tail::latency_ms, false, 1, " ms");
  }
  if (f5.has(kFperCddpg)) {
    extreme_claim(out, f5, "Fig. 5b", "FPER-CDDPG achieves the highest QoE of all.",
                  kFperCddpg, &Tail::qoe, true, 3, "");
  }
  {
    std::string below;
    double worst = 1;
    for (const auto& alg : a.curve_algorithms) {
      worst = std::min(worst, f5.of(alg).hfqoe.mean);
      if (f5.of(alg).hfqoe.mean < sys.hfqoe_th) below += (below.empty() ? "" : ", ") + display_name(alg);
    }
    out.push_back({"Fig. 5b", fmt::format("Every algorithm meets hfQoE_th = {}.", sys.hfqoe_th),
                   fmt::format("lowest hfQoE {:.4f}", worst), below.empty() ? "agrees" : "differs",
                   below.empty() ? "" : "below the threshold: " + below});
  }
  // Fig. 6
  for (SweepParameter p : {SweepParameter::kAlpha, SweepParameter::kBeta}) {
    const SweepResult* r = a.sweep(p);
    if (!r) continue;
    const Trend t = trend_of(*r, 0, &Tail::reward, 2);
    out.push_back({"Fig. 6", fmt::format("{} changes the reward (the text states no numbers or "
                                         "direction).", sweep_label(p)),
                   "FPER-CDDPG, " + sweep_label(p) + " → " + t.values, "no claim to check", ""});
  }
  if (const SweepResult* r = a.sweep(SweepParameter::kMu)) {
    const Trend t = trend_of(*r, 0, &Tail::reward, 2);
    double mn = 1e300, mx = -1e300, ci = 0;
    for (std::size_t v = 0; v < r->values.size(); ++v) {
      if (r->values[v] < 0.9) continue;
      mn = std::min(mn, r->tail[0][v].reward.mean);
      mx = std::max(mx, r->tail[0][v].reward.mean);
      if (!std::isnan(r->tail[0][v].reward.ci95)) ci = std::max(ci, r->tail[0][v].reward.ci95);
    }
    if (mx >= mn) {
      const bool ok = mx - mn <= std::max(ci, 0.01 * mx);
      out.push_back({"Fig. 6c", "The reward differs little between values of μ close to 1.",
                     "FPER-CDDPG, μ → " + t.values, ok ? "agrees" : "differs",
                     fmt::format("spread over μ ≥ 0.9: {:.2f} (tolerance: the larger of the 95% CI "
                                 "half-width, {:.2f}, and 1% of the reward)", mx - mn, ci)});
    }
  }
  // Fig. 7
  monotonic_claim(out, a, SweepParameter::kDeadline, "Fig. 7a",
                  "A lower T_th makes the deadline harder to meet: the reward rises with T_th.",
                  &Tail::reward, true);
  monotonic_claim(out, a, SweepParameter::kHfqoeThreshold, "Fig. 7b",
                  "A higher hfQoE_th lowers the reward.", &Tail::reward, false);
  monotonic_claim(out, a, SweepParameter::kCompressionRatio, "Fig. 7c",
                  "A higher compression ratio ω downloads faster: the reward rises with ω.",
                  &Tail::reward, true);
  // Fig. 8
  monotonic_claim(out, a, SweepParameter::kUsers, "Fig. 8a",
                  "The average latency rises with the number of users.", &Tail::latency_ms, true, 1);
  monotonic_claim(out, a, SweepParameter::kUsers, "Fig. 8a",
                  "The successful delivery rate falls with the number of users.",
                  &Tail::delivery_rate, false, 4);
  monotonic_claim(out, a, SweepParameter::kUsers, "Fig. 8b",
                  "The average QoE per user falls with the number of users.", &Tail::qoe, false, 3);
  monotonic_claim(out, a, SweepParameter::kUsers, "Fig. 8b",
                  "More users make hfQoE_th harder to meet (hfQoE falls).", &Tail::hfqoe, false, 4);
  // Figs. 9 and 10
  monotonic_claim(out, a, SweepParameter::kCpuMax, "Fig. 9a",
                  "A higher f_max lowers the average latency.", &Tail::latency_ms, false, 1);
  monotonic_claim(out, a, SweepParameter::kBandwidthMax, "Fig. 10a",
                  "A higher B_max lowers the average latency.", &Tail::latency_ms, false, 1);
  for (SweepParameter p : {SweepParameter::kCpuMax, SweepParameter::kBandwidthMax}) {
    const SweepResult* r = a.sweep(p);
    if (!r) continue;
    const std::size_t i = index_of(*r, kProposedAlgorithm);
    if (i == r->algorithms.size()) continue;
    double worst = 1;
    for (const Tail& t : r->tail[i]) worst = std::min(worst, t.hfqoe.mean);
    const Trend q = trend_of(*r, i, &Tail::qoe, 3);
    out.push_back({p == SweepParameter::kCpuMax ? "Fig. 9b" : "Fig. 10b",
                   fmt::format("FPER-CDDPG keeps its QoE level and meets hfQoE_th = {} at every {}.",
                               sys.hfqoe_th, p == SweepParameter::kCpuMax ? "f_max" : "B_max"),
                   fmt::format("QoE {}; lowest hfQoE {:.4f}", q.values, worst),
                   worst >= sys.hfqoe_th ? "agrees" : "differs",
                   worst >= sys.hfqoe_th ? "" : fmt::format("hfQoE {:.4f} below the threshold",
                                                            sys.hfqoe_th - worst)});
  }
  // Table IV
  if (a.timing) table_iv_claims(out, *a.timing);
  return out;
}

}  // namespace dtec::reproduce
