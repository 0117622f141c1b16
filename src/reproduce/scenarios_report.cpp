// REPORT.md's sections of the scenarios profile: one per world, the twin's
// headline in every world, the gap table.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "dtec/policy/names.hpp"
#include "dtec/reproduce/scenarios.hpp"
#include "number_text.hpp"

namespace dtec::reproduce {
namespace {

std::string seeds_list(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (std::size_t i = 0; i < seeds.size(); ++i) s += (i ? ", " : "") + std::to_string(seeds[i]);
  return s;
}

std::string opt_pm(const std::optional<MeanCi>& m) { return m ? pm(*m) : "—"; }

/// The twin's headline in words: which twin dt-opt did better with.
std::string twin_words(const MeanCi& d, ChannelEstimator e) {
  const std::string_view w = difference_word(d);
  if (w == "above") return "the paper's twin does better";
  if (w == "below") return fmt::format("the {} twin does better", to_string(e));
  return "inconclusive (the 95% CI includes 0)";
}

std::string world_section(const ScenarioResult& r, const Plan& plan) {
  const Profile& p = plan.profile;
  std::string md = fmt::format("## World `{}`\n\nConfiguration `{}`. ", r.name, r.path);
  md += fmt::format("The causal controller here {}.\n\n", r.causal.text);
  md += fmt::format("![channel of {}](scenarios/{}/channel.png)\n\n", r.name, r.name);
  const ChannelStats& c = r.channel;
  md += fmt::format(
      "*The world's channel, drawn from its channel process ({} slots × {} users, seed 1; no run): "
      "E[h] = {:.3f} (Rayleigh: 1), P(h < 0.1) = {:.4f} (Rayleigh: 0.0952), autocorrelation at a "
      "lag of 1 slot {:.3f} (Rayleigh: 0). Data: `scenarios/{}/channel_*.dat`.*\n\n",
      c.slots, c.users, c.mean, c.deep_fade,
      c.autocorrelation.size() > 1 ? c.autocorrelation[1] : std::nan(""), r.name);
  md += fmt::format(
      "Means over the last {} of {} rounds, then over seeds {} (± a 95% CI). Gap = oracle − "
      "controller and \"− dt-opt\" = controller − dt-opt{}, both paired by seed; \"vs dt-opt\" "
      "says above or below only where the difference's CI excludes 0. Desync: the twin's mean "
      "|T_k twin − T_k physical| (metrics.csv `desync_ms`).\n\n",
      p.scenario_tail_rounds, p.scenario_rounds, seeds_list(p.scenario_seeds),
      p.scenario_estimators.empty() ? "" : " (paper twin)");
  md += "| controller | deployable | reward (executed) | greedy reward | gap to the oracle | − "
        "dt-opt | vs dt-opt | delivery rate | desync (ms) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ScenarioRow& row : r.rows) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", row.label,
                      row.deployable ? "yes" : "no", pm(row.reward),
                      row.learner ? pm(row.greedy_reward) : "(same)", opt_pm(row.gap),
                      opt_pm(row.vs_dt_opt),
                      row.vs_dt_opt ? std::string(difference_word(*row.vs_dt_opt)) : "—",
                      pm(row.delivery_rate, 4), pm(row.desync_ms, 1));
  }
  md += "\n";
  for (const auto& [e, d] : r.twin_headlines) {
    md += fmt::format("**dt-opt (paper twin) − dt-opt ({} twin)**, paired by seed: {}: {}.\n\n",
                      to_string(e), pm(d), twin_words(d, e));
  }
  return md;
}

/// oracle − controller in every world, one row per controller.
std::string gap_table(const std::vector<ScenarioResult>& results) {
  if (results.empty()) return "";
  bool oracle = false;
  for (const ScenarioRow& row : results.front().rows) oracle = oracle || row.gap.has_value();
  if (!oracle) return "";
  std::string md = "## Gap to the oracle in every world\n\nOracle − controller, tail means paired "
                   "by seed (± a 95% CI), and as a percentage of the oracle's reward.\n\n| "
                   "controller |";
  std::string rule = "|---|";
  for (const ScenarioResult& r : results) {
    md += fmt::format(" {} |", r.name);
    rule += "---|";
  }
  md += "\n" + rule + "\n";
  const std::vector<ScenarioRow>& rows = results.front().rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].gap) continue;
    md += fmt::format("| {} |", rows[i].name);
    for (const ScenarioResult& r : results) {
      const ScenarioRow& row = r.rows[i];
      const ScenarioRow* o = find_row(r, policy::kOracle);
      md += row.gap && o ? fmt::format(" {} ({:.1f}%) |", pm(*row.gap),
                                       100.0 * row.gap->mean / o->reward.mean)
                         : " — |";
    }
    md += "\n";
  }
  return md + "\n";
}

/// dt-opt's two twins in every world, one line per world and estimator.
std::string twin_summary(const std::vector<ScenarioResult>& results) {
  if (results.empty() || results.front().twin_headlines.empty()) return "";
  std::string md = "## The twin in every world: dt-opt (paper twin) − dt-opt (other twin)\n\n"
                   "| world | twin | difference (paired by seed) | verdict |\n|---|---|---|---|\n";
  for (const ScenarioResult& r : results) {
    for (const auto& [e, d] : r.twin_headlines) {
      md += fmt::format("| {} | {} | {} | {} |\n", r.name, to_string(e), pm(d), twin_words(d, e));
    }
  }
  return md + "\n";
}

}  // namespace

std::string scenario_sections_markdown(const std::vector<ScenarioResult>& results,
                                       const Plan& plan) {
  std::string md = twin_summary(results);
  md += scenario_learning_markdown(results, plan);
  for (const ScenarioResult& r : results) md += world_section(r, plan);
  md += gap_table(results);
  return md;
}

std::string scenario_report_markdown(const std::vector<ScenarioResult>& results, const Plan& plan,
                                     const ReportContext& ctx) {
  const Profile& p = plan.profile;
  std::string md = fmt::format("# Every controller in every world: profile `{}`\n\n", p.name);
  std::string time = fmt::format("wall time of the runs {:.0f} s", ctx.wall_s);
  if (ctx.shards > 0) {
    time += fmt::format(" (summed over {} shards, {} invocations)", ctx.shards, ctx.invocations);
  } else if (ctx.invocations > 1) {
    time += fmt::format(" over {} invocations ({} of {} runs were already finished, {} continued "
                        "from a checkpoint)",
                        ctx.invocations, ctx.runs_already_finished, plan.runs.size(),
                        ctx.runs_resumed);
  }
  std::string overrides;
  for (const std::string& o : p.overrides) overrides += fmt::format(" `--set {}`", o);
  md += fmt::format("{}\n\nMade by {}. {} runs; {}. Agent profile `{}`; each world's configuration "
                    "file with the profile's own sections (`{}`){} on top.\n\n",
                    p.description, ctx.how, plan.runs.size(), time, p.agent_profile, p.path,
                    overrides.empty() ? "" : " and" + overrides);
  md += provenance_markdown(ctx.provenance);
  md += fmt::format(
      "- {} worlds × {} controllers{} × seeds {}; {} rounds of {} slots each, per-run means over "
      "the last {} rounds.\n- Every ± is the half-width of a 95% confidence interval over seeds "
      "(Student's t). A controller is above or below another only where the 95% CI of their "
      "paired differences (same seeds) excludes 0; otherwise the comparison is inconclusive.\n"
      "- The learners' executed reward is what they scored with their exploration noise; the "
      "greedy reward is what their noise-free action would have scored on the same slots.\n\n",
      p.scenarios.size(), p.scenario_algorithms.size(),
      (p.scenario_estimators.empty()
           ? std::string()
           : fmt::format(" (and dt-opt on {} other twin{})", p.scenario_estimators.size(),
                         p.scenario_estimators.size() == 1 ? "" : "s")) +
          (p.scenario_learner_profiles.empty()
               ? std::string()
               : fmt::format(" (and the learners with agent profile{} {})",
                             p.scenario_learner_profiles.size() == 1 ? "" : "s",
                             fmt::join(p.scenario_learner_profiles, ", "))),
      seeds_list(p.scenario_seeds), p.scenario_rounds, p.config.system.slots_per_round,
      p.scenario_tail_rounds);
  md += scenario_sections_markdown(results, plan);
  md += "## Files\n\n`scenarios/aggregate.csv` (per world and controller: means, 95% CI "
        "half-widths, paired gaps), `scenarios/raw.csv` (per run), `scenarios/NAME/` (the "
        "world's channel statistics as data files and the figure drawn from them, PNG, SVG, "
        "PDFs and its gnuplot script), `runs/ID/` (each run as `dtec run` writes it).\n";
  return md;
}

}  // namespace dtec::reproduce
