#include "dtec/reproduce/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtec/reproduce/plots.hpp"

namespace dtec::reproduce {
namespace {

/// The algorithms the paper compares (the oracle is ours).
bool in_paper(const std::string& algorithm) { return algorithm != "oracle"; }

std::string pm(const MeanCi& m, int digits = 2) {
  if (std::isnan(m.ci95)) return fmt::format("{:.{}f}", m.mean, digits);
  return fmt::format("{:.{}f} ± {:.{}f}", m.mean, digits, m.ci95, digits);
}

std::string percent(double part, double whole) {
  return fmt::format("{:+.1f}%", 100.0 * part / whole);
}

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

}  // namespace

std::vector<Claim> check_claims(const Aggregates& a, const Plan& plan) {
  std::vector<Claim> out;
  const SystemConfig& sys = plan.profile.config.system;
  const Fig5View f5(a);
  // Fig. 4
  if (f5.has("avg2k")) {
    const MeanCi& m = f5.of("avg2k").reward;
    const bool ok = std::abs(m.mean - 53.0) <= 0.02 * 53.0;
    out.push_back({"Fig. 4", "The 2K baseline's reward stays steady, fluctuating around 53.",
                   "2K + Average Allocation: " + pm(m), ok ? "agrees" : "differs",
                   fmt::format("{:+.2f} ({}) from 53 (tolerance ±2%)", m.mean - 53.0,
                               percent(m.mean - 53.0, 53.0))});
  }
  if (f5.has("avg") && f5.has("avg2k")) {
    const double d = f5.of("avg").reward.mean - f5.of("avg2k").reward.mean;
    out.push_back({"Fig. 4",
                   "Average Allocation (attention-based adaptive resolution) beats the 2K "
                   "baseline after about 500 rounds.",
                   fmt::format("Average Allocation {} vs 2K {}", pm(f5.of("avg").reward),
                               pm(f5.of("avg2k").reward)),
                   d > 0 ? "agrees" : "differs", fmt::format("Average − 2K = {:+.2f}", d)});
  }
  if (f5.has("cddpg") && f5.has("per-cddpg") && f5.has("fper-cddpg")) {
    const double c = f5.of("cddpg").reward.mean, p = f5.of("per-cddpg").reward.mean,
                 f = f5.of("fper-cddpg").reward.mean;
    const bool ok = c < p && p < f;
    out.push_back({"Fig. 4", "After long runs, CDDPG < PER-CDDPG < FPER-CDDPG in reward.",
                   fmt::format("CDDPG {}, PER-CDDPG {}, FPER-CDDPG {}", pm(f5.of("cddpg").reward),
                               pm(f5.of("per-cddpg").reward), pm(f5.of("fper-cddpg").reward)),
                   ok ? "agrees" : "differs",
                   fmt::format("PER − CDDPG = {:+.2f}, FPER − PER = {:+.2f}", p - c, f - p)});
  }
  // Fig. 5
  if (f5.has("ddpg")) {
    extreme_claim(out, f5, "Fig. 5a", "Offline DDPG has the highest latency.", "ddpg",
                  &Tail::latency_ms, true, 1, " ms");
    extreme_claim(out, f5, "Fig. 5a", "Offline DDPG has the lowest successful delivery rate.",
                  "ddpg", &Tail::delivery_rate, false, 4, "");
    double mn = 1, mx = 0;
    for (const auto& alg : f5.paper_algorithms()) {
      if (alg == "ddpg") continue;
      mn = std::min(mn, f5.of(alg).delivery_rate.mean);
      mx = std::max(mx, f5.of(alg).delivery_rate.mean);
    }
    out.push_back({"Fig. 5a", "The other algorithms have the same level of delivery rate.",
                   fmt::format("from {:.4f} to {:.4f}", mn, mx),
                   mx - mn <= 0.01 ? "agrees" : "differs",
                   fmt::format("spread {:.4f} (tolerance 0.01)", mx - mn)});
  }
  if (f5.has("avg2k")) {
    extreme_claim(out, f5, "Fig. 5a", "The 2K baseline has the lowest latency of all.", "avg2k",
                  &Tail::latency_ms, false, 1, " ms");
  }
  if (f5.has("fper-cddpg")) {
    extreme_claim(out, f5, "Fig. 5b", "FPER-CDDPG achieves the highest QoE of all.",
                  "fper-cddpg", &Tail::qoe, true, 3, "");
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
  if (a.timing) {
    const auto& u = (*a.timing)["update_ms"];
    const double c = u["cddpg"].get<double>(), p = u["per-cddpg"].get<double>(),
                 f = u["fper-cddpg"].get<double>();
    out.push_back({"Table IV",
                   "Prioritised replay makes an update much dearer: CDDPG 0.96 ms, PER-CDDPG 6.61 "
                   "ms (6.9×), FPER-CDDPG 10.28 ms (10.7×), on an RTX 3060 laptop GPU.",
                   fmt::format("CDDPG {:.3f} ms, PER-CDDPG {:.3f} ms ({:.2f}×), FPER-CDDPG {:.3f} ms "
                               "({:.2f}×), one CPU core",
                               c, p, p / c, f, f / c),
                   (p > 2 * c && f > p) ? "agrees" : "differs",
                   fmt::format("our prioritised updates cost {} and {} over uniform", percent(p - c, c),
                               percent(f - c, c))});
    const auto& k = (*a.timing)["fper_cddpg_update_ms_by_users"];
    const double k2 = k["2"].get<double>(), k4 = f, k8 = k["8"].get<double>(),
                 k16 = k["16"].get<double>();
    const bool grows = k2 <= k4 && k4 <= k8 && k8 <= k16;
    out.push_back({"Table IV",
                   "FPER-CDDPG's update time grows only slightly with the users: 10.05 / 10.28 / "
                   "11.57 / 12.21 ms at K = 2 / 4 / 8 / 16 (+21% from 2 to 16).",
                   fmt::format("{:.3f} / {:.3f} / {:.3f} / {:.3f} ms", k2, k4, k8, k16),
                   grows && k16 / k2 < 2.0 ? "agrees" : "differs",
                   fmt::format("{} from 2 to 16 users", percent(k16 - k2, k2))});
  }
  return out;
}

namespace {

std::string sweep_table(const SweepResult& r, MeanCi Tail::*metric, int digits) {
  std::string t = fmt::format("| {} |", sweep_label(r.parameter));
  for (const auto& alg : r.algorithms) t += fmt::format(" {} |", display_name(alg));
  t += "\n|---|";
  for (std::size_t i = 0; i < r.algorithms.size(); ++i) t += "---|";
  t += "\n";
  for (std::size_t v = 0; v < r.values.size(); ++v) {
    t += fmt::format("| {:g} |", sweep_display_value(r.parameter, r.values[v]));
    for (std::size_t al = 0; al < r.algorithms.size(); ++al) {
      t += fmt::format(" {} |", pm(r.tail[al][v].*metric, digits));
    }
    t += "\n";
  }
  return t;
}

std::string claims_table(const std::vector<Claim>& claims, const std::string& figure_prefix) {
  std::string t = "| | paper | ours | verdict |\n|---|---|---|---|\n";
  bool any = false;
  for (const Claim& c : claims) {
    if (!c.figure.starts_with(figure_prefix)) continue;
    any = true;
    t += fmt::format("| {} | {} | {} | **{}**{} |\n", c.figure, c.statement, c.ours, c.verdict,
                     c.by.empty() ? "" : ": " + c.by);
  }
  return any ? t : "";
}

/// Which builds made the runs, and on which CPU: learner results depend on
/// the compiler, its flags, the product kernels and the code.
std::string provenance_markdown(
    const std::vector<std::pair<nlohmann::json, std::vector<std::string>>>& made_by) {
  if (made_by.empty()) return "";
  auto field = [](const nlohmann::json& j, const char* key) {
    if (!j.contains(key)) return std::string("?");
    return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
  };
  std::string md = "Provenance of the runs (from their run.json):\n\n"
                   "| runs | commit | tree | compiler | flags | kernels | CPU |\n"
                   "|---|---|---|---|---|---|---|\n";
  for (const auto& [p, ids] : made_by) {
    const bool dirty = p.value("git_dirty", false);
    md += fmt::format("| {} | `{}` | {} | {} | `{}` | {} | {} |\n",
                      made_by.size() == 1 ? std::string("all") : fmt::format("{}", ids.size()),
                      field(p, "git_commit"), p.contains("git_dirty") ? (dirty ? "modified" : "clean") : "?",
                      field(p, "compiler"), field(p, "build_flags"), field(p, "product_kernels"),
                      field(p, "cpu_model"));
  }
  return md + "\n";
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (std::size_t i = 0; i < seeds.size(); ++i) s += (i ? ", " : "") + std::to_string(seeds[i]);
  return s;
}

}  // namespace

std::string report_markdown(const Aggregates& a, const Plan& plan, const ReportContext& ctx) {
  const Profile& p = plan.profile;
  const std::vector<Claim> claims = check_claims(a, plan);
  int agrees = 0, differs = 0, none = 0;
  for (const Claim& c : claims) {
    (c.verdict == "agrees" ? agrees : c.verdict == "differs" ? differs : none)++;
  }
  std::string md = fmt::format("# Reproduction of the paper: profile `{}`\n\n", p.name);
  std::string time = fmt::format("wall time of the runs {:.0f} s", ctx.wall_s);
  if (ctx.shards > 0) {
    time += fmt::format(" (summed over {} shards, {} invocations)", ctx.shards, ctx.invocations);
  } else if (ctx.invocations > 1) {
    time += fmt::format(
        " over {} invocations (the last resumed the reproduction: {} of {} runs were already "
        "finished, {} continued from a checkpoint)",
        ctx.invocations, ctx.runs_already_finished, plan.runs.size(), ctx.runs_resumed);
  }
  std::string overrides;
  for (const std::string& o : p.overrides) overrides += fmt::format(" `--set {}`", o);
  md += fmt::format(
      "{}\n\nMade by {}. {} runs; {}. Agent profile `{}`; base configuration `{}` with the "
      "profile's overrides (`{}`){}.\n\n",
      p.description, ctx.how, plan.runs.size(), time, p.agent_profile, p.base_config_path, p.path,
      overrides.empty() ? "" : " and" + overrides);
  md += provenance_markdown(ctx.provenance);
  md += fmt::format(
      "- Figs. 4 and 5 and the oracle gap: {} rounds of {} slots, seeds {}; per-run means over the "
      "last {} rounds.\n- Figs. 6-10: {} rounds, seeds {}; per-run means over the last {} "
      "rounds.\n- Every ± is the half-width of a 95% confidence interval over seeds (Student's "
      "t); the paper shows single runs.\n- The paper's figure images are not available: each "
      "verdict compares our numbers with a statement of its text.\n\n",
      p.curve_rounds, p.config.system.slots_per_round, seeds_text(p.curve_seeds),
      p.curve_tail_rounds, p.sweep_rounds, seeds_text(p.sweep_seeds), p.sweep_tail_rounds);
  md += fmt::format("## Verdicts\n\n{} statements agree, {} differ, {} give nothing to check.\n\n",
                    agrees, differs, none);
  md += claims_table(claims, "");
  md += "\n";

  md += "## Fig. 4: reward per DT-update round\n\n![Fig. 4](fig4/fig4.png)\n\n";
  md += "| algorithm | reward, last rounds |\n|---|---|\n";
  for (std::size_t i = 0; i < a.curve_algorithms.size(); ++i) {
    md += fmt::format("| {} | {} |\n", display_name(a.curve_algorithms[i]), pm(a.fig5[i].reward));
  }
  md += fmt::format("\n{}\n", claims_table(claims, "Fig. 4"));

  md += fmt::format("## Fig. 5: the last {} rounds\n\n![Fig. 5](fig5/fig5.png)\n\n",
                    a.curve_tail_rounds);
  md += "| algorithm | latency (ms) | delivery rate | QoE per user | hfQoE |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < a.curve_algorithms.size(); ++i) {
    const Tail& t = a.fig5[i];
    md += fmt::format("| {} | {} | {} | {} | {} |\n", display_name(a.curve_algorithms[i]),
                      pm(t.latency_ms, 1), pm(t.delivery_rate, 4), pm(t.qoe, 3), pm(t.hfqoe, 4));
  }
  md += fmt::format("\n{}\n", claims_table(claims, "Fig. 5"));

  if (!a.gaps.empty()) {
    md += "## Gap to the oracle\n\nThe oracle sees each slot's truth (attention, channel gains, "
          "biases) and maximises that slot's reward (docs/oracle.md): an upper bound for any "
          "myopic policy. Gap = oracle − algorithm, paired by seed, over the last rounds.\n\n";
    md += "| algorithm | reward | gap to the oracle | gap (% of the oracle's reward) |\n"
          "|---|---|---|---|\n";
    md += fmt::format("| {} | {} | 0 | 0 |\n", display_name("oracle"),
                      pm(a.fig5[static_cast<std::size_t>(a.curve_index("oracle"))].reward));
    for (const GapRow& g : a.gaps) {
      md += fmt::format("| {} | {} | {} | {:.2f}% |\n", display_name(g.algorithm), pm(g.reward),
                        pm(g.gap), g.gap_percent);
    }
    md += "\n";
  }

  struct FigureText {
    const char* id;
    const char* title;
    std::vector<SweepParameter> params;
    std::vector<std::pair<const char*, MeanCi Tail::*>> metrics;
  };
  const std::vector<FigureText> figures = {
      {"fig6", "Fig. 6: FPER-CDDPG's replay parameters β1, β2, μ",
       {SweepParameter::kAlpha, SweepParameter::kBeta, SweepParameter::kMu},
       {{"reward", &Tail::reward}}},
      {"fig7", "Fig. 7: environment parameters T_th, hfQoE_th, ω",
       {SweepParameter::kDeadline, SweepParameter::kHfqoeThreshold,
        SweepParameter::kCompressionRatio},
       {{"reward", &Tail::reward}}},
      {"fig8", "Fig. 8: scalability in the number of users",
       {SweepParameter::kUsers},
       {{"latency (ms)", &Tail::latency_ms}, {"delivery rate", &Tail::delivery_rate},
        {"QoE per user", &Tail::qoe}, {"hfQoE", &Tail::hfqoe}, {"reward", &Tail::reward}}},
      {"fig9", "Fig. 9: CPU capacity f_max",
       {SweepParameter::kCpuMax},
       {{"latency (ms)", &Tail::latency_ms}, {"delivery rate", &Tail::delivery_rate},
        {"QoE per user", &Tail::qoe}, {"hfQoE", &Tail::hfqoe}, {"reward", &Tail::reward}}},
      {"fig10", "Fig. 10: bandwidth B_max",
       {SweepParameter::kBandwidthMax},
       {{"latency (ms)", &Tail::latency_ms}, {"delivery rate", &Tail::delivery_rate},
        {"QoE per user", &Tail::qoe}, {"hfQoE", &Tail::hfqoe}, {"reward", &Tail::reward}}},
  };
  for (const FigureText& f : figures) {
    bool any = false;
    for (SweepParameter sp : f.params) any = any || a.sweep(sp);
    const std::string number = std::string(f.title).substr(0, std::string(f.title).find(':'));
    if (!any) {
      md += fmt::format("## {}\n\nNot in this profile.\n\n", f.title);
      continue;
    }
    md += fmt::format("## {}\n\n![{}]({}/{}.png)\n\n", f.title, number, f.id, f.id);
    for (SweepParameter sp : f.params) {
      const SweepResult* r = a.sweep(sp);
      if (!r) continue;
      for (const auto& [label, metric] : f.metrics) {
        const int digits = metric == &Tail::delivery_rate || metric == &Tail::hfqoe ? 4
                           : metric == &Tail::qoe                                  ? 3
                           : metric == &Tail::latency_ms                           ? 1
                                                                                   : 2;
        md += fmt::format("{}, last {} rounds:\n\n{}\n", label, a.sweep_tail_rounds,
                          sweep_table(*r, metric, digits));
      }
    }
    md += fmt::format("{}\n", claims_table(claims, number));
  }

  md += "## Table IV: time of one behavioural-model update\n\n";
  if (a.timing) {
    const auto& u = (*a.timing)["update_ms"];
    const auto& k = (*a.timing)["fper_cddpg_update_ms_by_users"];
    const auto& st = (*a.timing)["settings"];
    md += fmt::format(
        "Median of {} timed updates of one full DDPG update of profile `{}` (batch {}, {} hidden "
        "layers of {}, target networks included), one thread, on the machine that ran this "
        "reproduction (`dtec bench --json`); the paper's on an RTX 3060 laptop GPU.\n\n",
        st.value("repetitions", 0), st.value("profile", std::string("?")), st.value("batch_size", 0),
        st.value("hidden_layers", 0), st.value("hidden_units", 0));
    md += "| update | paper (ms) | ours (ms) |\n|---|---|---|\n";
    md += fmt::format("| CDDPG, K = 4 | 0.96 | {:.3f} |\n", u["cddpg"].get<double>());
    md += fmt::format("| PER-CDDPG, K = 4 | 6.61 | {:.3f} |\n", u["per-cddpg"].get<double>());
    md += fmt::format("| FPER-CDDPG, K = 4 | 10.28 | {:.3f} |\n", u["fper-cddpg"].get<double>());
    md += fmt::format("| FPER-CDDPG, K = 2 | 10.05 | {:.3f} |\n", k["2"].get<double>());
    md += fmt::format("| FPER-CDDPG, K = 8 | 11.57 | {:.3f} |\n", k["8"].get<double>());
    md += fmt::format("| FPER-CDDPG, K = 16 | 12.21 | {:.3f} |\n\n", k["16"].get<double>());
    md += fmt::format("{}\n", claims_table(claims, "Table IV"));
  } else {
    md += "Not measured in this profile (timing_repetitions = 0).\n\n";
  }
  md += "## Files\n\nPer figure `figN/`: `aggregate*.csv` (means and 95% CI half-widths over "
        "seeds), `raw.csv` (per run), the plot as PNG and SVG, and its gnuplot script. `runs/ID/` "
        "holds each run as `dtec run` writes it (metrics.csv, summary.json, config.toml, "
        "run.json).\n";
  return md;
}

}  // namespace dtec::reproduce
