#include "dtec/reproduce/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "dtec/experiment/table_iv.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/reproduce/claims.hpp"
#include "dtec/reproduce/departures.hpp"
#include "dtec/reproduce/plots.hpp"
#include "number_text.hpp"

namespace dtec::reproduce {
namespace {

/// A measure at every value: a column per algorithm, then per fairness variant.
std::string sweep_table(const registry::Registry& table, const SweepResult& r, MeanCi Tail::*metric,
                        int digits) {
  std::string t = fmt::format("| {} |", sweep_label(r.parameter));
  for (const auto& alg : r.algorithms) t += fmt::format(" {} |", display_name(table, alg));
  for (const FairSeries& f : r.fair) {
    t += fmt::format(" {} |", fair_series_name(display_name(table, f.algorithm), f.mode));
  }
  t += "\n|---|";
  for (std::size_t i = 0; i < r.algorithms.size() + r.fair.size(); ++i) t += "---|";
  t += "\n";
  for (std::size_t v = 0; v < r.values.size(); ++v) {
    t += fmt::format("| {:g} |", sweep_display_value(r.parameter, r.values[v]));
    for (std::size_t al = 0; al < r.algorithms.size(); ++al) {
      t += fmt::format(" {} |", pm(r.tail[al][v].*metric, digits));
    }
    for (const FairSeries& f : r.fair) t += fmt::format(" {} |", pm(f.tail[v].*metric, digits));
    t += "\n";
  }
  return t;
}

std::string claims_table(const std::vector<Claim>& claims, const std::string& figure_prefix) {
  std::string t = "| | paper | ours | verdict |\n|---|---|---|---|\n";
  bool any = false;
  for (const Claim& c : claims) {
    if (!c.figure.starts_with(figure_prefix)) continue;
    if (figure_prefix.empty() && c.figure == "Headline") continue;  // they have their own table
    any = true;
    t += fmt::format("| {} | {} | {} | **{}**{} |\n", c.figure, c.statement, c.ours,
                     verdict_word(c.verdict), c.by.empty() ? "" : ": " + c.by);
  }
  return any ? t : "";
}


/// The caption under every figure: the profile that made it, and what its
/// learners are (a reader compares a figure with the paper's at a glance).
std::string caption(const Profile& p, const std::string& figure, const std::string& what) {
  const AgentConfig& ag = p.config.agent.profile(p.agent_profile);
  return fmt::format(
      "*{}: {}. Profile `{}`; learners of agent profile `{}` (action space `{}`, reward source "
      "`{}`, γ = {:g}).*\n\n",
      figure, what, p.name, p.agent_profile, to_string(ag.learner.action_space),
      to_string(ag.learner.reward_source), ag.ddpg.gamma);
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (std::size_t i = 0; i < seeds.size(); ++i) s += (i ? ", " : "") + std::to_string(seeds[i]);
  return s;
}

/// "1 statement agrees, 5 differ, …": the verdicts' counts in words.
std::string verdict_counts_text(std::map<Verdict, int>& counts) {
  const auto n = [&](Verdict v, const char* one, const char* many) {
    const int c = counts[v];
    return fmt::format("{} {}", c, c == 1 ? one : many);
  };
  return n(Verdict::kAgrees, "statement agrees", "statements agree") + ", " +
         n(Verdict::kDiffers, "differs", "differ") + ", " +
         n(Verdict::kInconclusive, "is inconclusive", "are inconclusive") + ", " +
         n(Verdict::kNotTestable, "is not testable at this length",
           "are not testable at this length") +
         ", " + n(Verdict::kNoClaim, "gives nothing to check", "give nothing to check");
}

/// What Fig. 8s changes against Fig. 8 (docs/model.md, "Resource budgets").
std::string fig8s_text(const Profile& p) {
  const SystemConfig& sys = p.config.system;
  const double ref = sys.resource_reference_users;
  return fmt::format(
      "Fig. 8 with resource_scaling = \"per_user\": B_max = {:g} MHz and f_max = {:g} GHz are "
      "the budgets of {} users, and the cell at K users gets K/{} times them, so every user "
      "keeps {:g} MHz and {:g} GHz at any K. Fig. 8 keeps the cell's budgets fixed (the "
      "paper's reading): there a larger K is a fuller cell, here only more users.\n\n",
      sys.bandwidth_max_hz * 1e-6, sys.cpu_max_hz * 1e-9, sys.resource_reference_users,
      sys.resource_reference_users, sys.bandwidth_max_hz * 1e-6 / ref,
      sys.cpu_max_hz * 1e-9 / ref);
}

/// What Fig. 8's latency and fairness panels cover (docs/model.md).
std::string fig8_text(const Profile& p) {
  return fmt::format(
      "Which users each panel covers: (a) the mean latency over every (user, slot) pair with "
      "a finite T_k; (b) the mean over the delivered FoVs only (T_k ≤ T_th), so it says "
      "nothing about the users left out; (c) the 95th percentile over every (user, slot) "
      "pair, an undelivered FoV counted at the cap (10^6 ms). (g) Jain's index, (Σx)²/(K·Σx²), "
      "of the users' delivered fractions in each round (1: all alike; 1/K: one user gets "
      "everything; a round where nobody receives anything counts as 1), averaged over the "
      "last rounds; summary.json's jain_delivered is the index of the users' means over the "
      "run instead. (h) The users per round that go S = {} slots or more in a row without a "
      "FoV (fairness.starvation_slots, {:.2f} s of video), a run that began in an earlier "
      "round counted whole.\n\n",
      p.config.fairness.starvation_slots,
      p.config.fairness.starvation_slots * p.config.system.frames_per_gop /
          p.config.system.frame_rate_hz);
}

/// Figs. 4 and 5: the curves' sections.
std::string curves_markdown(const Aggregates& a, const Plan& plan, const std::vector<Claim>& claims) {
  const Profile& p = plan.profile;
  const registry::Registry& table = plan.policies;
  std::string md;
  md += "## Fig. 4: reward per DT-update round\n\n![Fig. 4](fig4/fig4.png)\n\n";
  md += caption(p, "Fig. 4",
                fmt::format("reward per DT-update round, mean of {} seeds", p.curve_seeds.size()));
  md += "Every reward in this report, Fig. 4 included, is the executed one: a learner's "
        "with its exploration noise, as it ran. The greedy reward is what the same learner's "
        "noise-free action would have scored on the same slots (same fading, biases and "
        "hfQoE horizon); for every other policy the two are equal.\n\n";
  md += "| algorithm | reward (executed), last rounds | greedy reward, last rounds |\n|---|---|---|\n";
  for (std::size_t i = 0; i < a.curve_algorithms.size(); ++i) {
    md += fmt::format("| {} | {} | {} |\n", display_name(table, a.curve_algorithms[i]),
                      pm(a.fig5[i].reward), pm(a.fig5[i].greedy_reward));
  }
  md += fmt::format("\n{}\n", claims_table(claims, "Fig. 4"));

  md += fmt::format("## Fig. 5: the last {} rounds\n\n![Fig. 5](fig5/fig5.png)\n\n",
                    a.curve_tail_rounds);
  md += caption(p, "Fig. 5",
                fmt::format("means over the last {} of {} rounds, {} seeds, 95% CIs",
                            a.curve_tail_rounds, a.curve_rounds, p.curve_seeds.size()));
  md += "Latency three ways, panels (a)-(c): (a) the mean over every FoV with a finite "
        "latency (the paper's average latency; starved users dominate it), (b) the mean over "
        "the delivered FoVs (T_k ≤ T_th), and (c) the 95th percentile over every FoV, "
        "undelivered ones included (docs/model.md).\n\n";
  md += "| algorithm | latency (ms) | delivered FoVs' latency (ms) | p95 latency (ms) | delivery "
        "rate | QoE per user | hfQoE |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < a.curve_algorithms.size(); ++i) {
    const Tail& t = a.fig5[i];
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n",
                      display_name(table, a.curve_algorithms[i]), pm(t.latency_ms, 1),
                      pm(t.delivered_latency_ms, 1), pm(t.p95_latency_ms, 1),
                      pm(t.delivery_rate, 4), pm(t.qoe, 3), pm(t.hfqoe, 4));
  }
  md += fmt::format("\n{}\n", claims_table(claims, "Fig. 5"));

  return md;
}

}  // namespace

// Which builds made the runs, and on which CPU: learner results depend on
// the compiler, its flags, the product kernels and the code.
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

std::string report_markdown(const Aggregates& a, const Plan& plan, const ReportContext& ctx) {
  const Profile& p = plan.profile;
  const registry::Registry& table = plan.policies;
  const std::vector<Claim> claims = check_claims(a, plan);
  std::map<Verdict, int> counts;
  for (const Claim& c : claims) ++counts[c.verdict];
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
  md += departures_markdown(p);
  md += fmt::format(
      "- Figs. 4 and 5 and the oracle gap: {}.\n- Figs. 6-10: {}.\n- Every ± is the half-width of a 95% confidence interval over seeds (Student's "
      "t); the paper shows single runs.\n- The paper's figure images are not available: each "
      "verdict compares our numbers with a statement of its text, by the seeds' paired "
      "differences: **agrees** only where the 95% interval excludes the contrary, **differs** "
      "where it excludes the statement, **inconclusive** where it straddles, **not testable at "
      "this length** where the statement is about later rounds than this profile runs "
      "(docs/reproduce.md gives every rule and tolerance).\n\n",
      p.curve_algorithms.empty()
          ? std::string("not in this profile")
          : fmt::format("{} rounds of {} slots, seeds {}; per-run means over the last {} rounds",
                        p.curve_rounds, p.config.system.slots_per_round,
                        seeds_text(p.curve_seeds), p.curve_tail_rounds),
      p.grids.empty() ? std::string("not in this profile")
                      : fmt::format("{} rounds, seeds {}; per-run means over the last {} rounds",
                                    p.sweep_rounds, seeds_text(p.sweep_seeds),
                                    p.sweep_tail_rounds));
  md += fmt::format(
      "## Verdicts\n\n{}.\n\n### The paper's headline claims\n\n{}\n"
      "### Every statement\n\n{}\n",
      verdict_counts_text(counts), claims_table(claims, "Headline"),
      claims_table(claims, ""));

  if (a.curve_algorithms.empty()) {
    md += "## Fig. 4: reward per DT-update round\n\nNot in this profile.\n\n"
          "## Fig. 5: the last rounds\n\nNot in this profile.\n\n";
  } else {
    md += curves_markdown(a, plan, claims);
  }
  if (!a.gaps.empty()) {
    md += "## Gap to the oracle\n\nThe oracle sees each slot's truth (attention, channel gains, "
          "biases) and maximises that slot's reward (docs/oracle.md): an upper bound for any "
          "myopic policy. Gap = oracle − algorithm, paired by seed, over the last rounds.\n\n";
    const bool causal = a.curve_index(policy::kCausal) >= 0;
    if (causal) {
      md += "The causal bound knows the slot's truth except its fading, which it knows as "
            "a distribution, and maximises the expected reward: what no policy that does not "
            "see the current fading can beat by more than noise. Its gap to the oracle is "
            "the part of the oracle's lead that no such policy can reach; the gap to causal "
            "is what is left to learn. Deployable: uses only what the DTEC knows.\n\n";
    }
    md += "| algorithm | deployable | reward | gap to the oracle | gap (% of the oracle's reward) |";
    md += causal ? " gap to causal |\n|---|---|---|---|---|---|\n" : "\n|---|---|---|---|---|\n";
    md += fmt::format("| {} | {} | {} | 0 | 0 |{}\n", display_name(table, policy::kOracle),
                      table.at(policy::kOracle).deployable() ? "yes" : "no",
                      pm(a.fig5[static_cast<std::size_t>(a.curve_index(policy::kOracle))].reward),
                      causal ? " |" : "");
    for (const GapRow& g : a.gaps) {
      md += fmt::format("| {} | {} | {} | {} | {:.2f}% |{}\n", display_name(table, g.algorithm),
                        g.deployable ? "yes" : "no", pm(g.reward), pm(g.gap), g.gap_percent,
                        g.causal_gap ? fmt::format(" {} |", pm(*g.causal_gap)) : std::string());
    }
    md += "\n";
  }

  struct FigureText {
    const char* id;
    const char* title;
    std::vector<SweepParameter> params;
    std::vector<std::pair<const char*, MeanCi Tail::*>> metrics;
  };
  // Figs. 8-10's tables: the resources' measures; the users sweeps add
  // who is left behind.
  const std::vector<std::pair<const char*, MeanCi Tail::*>> resource_metrics = {
      {"latency (ms)", &Tail::latency_ms},
      {"latency of delivered FoVs (ms)", &Tail::delivered_latency_ms},
      {"p95 latency (ms)", &Tail::p95_latency_ms}, {"delivery rate", &Tail::delivery_rate},
      {"QoE per user", &Tail::qoe}, {"hfQoE", &Tail::hfqoe}, {"reward", &Tail::reward}};
  std::vector<std::pair<const char*, MeanCi Tail::*>> users_metrics = resource_metrics;
  users_metrics.insert(
      users_metrics.end(),
      {{"Jain's index of the users' delivered fractions, per round", &Tail::jain_delivered},
       {"starved users per round", &Tail::starved_users},
       {"longest starvation (slots)", &Tail::longest_starvation_slots}});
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
       users_metrics},
      {"fig8s", "Fig. 8s: the number of users, resources scaled per user",
       {SweepParameter::kUsersScaled},
       users_metrics},
      {"fig9", "Fig. 9: CPU capacity f_max",
       {SweepParameter::kCpuMax},
       resource_metrics},
      {"fig10", "Fig. 10: bandwidth B_max",
       {SweepParameter::kBandwidthMax},
       resource_metrics},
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
    md += caption(p, number,
                  std::string(f.id) == "fig6"
                      ? fmt::format("FPER-CDDPG's reward per round at each value, mean of {} seeds",
                                    p.sweep_seeds.size())
                      : fmt::format("means over the last {} of {} rounds, {} seeds, 95% CIs",
                                    a.sweep_tail_rounds, p.sweep_rounds, p.sweep_seeds.size()));
    if (std::string(f.id) == "fig8s") md += fig8s_text(p);
    if (std::string(f.id).starts_with("fig8")) md += fig8_text(p);
    for (SweepParameter sp : f.params) {
      const SweepResult* r = a.sweep(sp);
      if (!r) continue;
      for (const auto& [label, metric] : f.metrics) {
        const int digits = metric == &Tail::delivery_rate || metric == &Tail::hfqoe ||
                                   metric == &Tail::jain_delivered
                               ? 4
                           : metric == &Tail::qoe                                  ? 3
                           : metric == &Tail::latency_ms ||
                                     metric == &Tail::delivered_latency_ms ||
                                     metric == &Tail::p95_latency_ms                       ? 1
                                                                                   : 2;
        md += fmt::format("{}, last {} rounds:\n\n{}\n", label, a.sweep_tail_rounds,
                          sweep_table(table, *r, metric, digits));
      }
    }
    md += fmt::format("{}\n", claims_table(claims, number));
  }
  md += price_of_fairness_markdown(a, plan);

  md += "## Table IV: time of one behavioural-model update\n\n";
  if (a.timing) {
    const auto& st = (*a.timing)["settings"];
    md += fmt::format(
        "Median of {} timed updates of one full DDPG update of profile `{}` (batch {}, {} hidden "
        "layers of {}, target networks included), one thread, on the machine that ran this "
        "reproduction (`dtec bench --json`); the paper's on an RTX 3060 laptop GPU.\n\n",
        st.value("repetitions", 0), st.value("profile", std::string("?")), st.value("batch_size", 0),
        st.value("hidden_layers", 0), st.value("hidden_units", 0));
    md += "| update | paper (ms) | ours (ms) |\n|---|---|---|\n";
    for (const experiment::TableIvRow& row : experiment::kTableIv) {
      md += fmt::format("| {}, K = {} | {:.2f} | {:.3f} |\n", display_name(table, row.algorithm),
                        row.users, row.paper_ms, experiment::measured_ms(*a.timing, row));
    }
    md += "\n";
    md += fmt::format("{}\n", claims_table(claims, "Table IV"));
  } else {
    md += "Not measured in this profile (timing_repetitions = 0).\n\n";
  }
  md += "## Files\n\nPer figure `figN/`: `aggregate*.csv` (means and 95% CI half-widths over "
        "seeds), `raw.csv` (per run), the plot as PNG and SVG, and its gnuplot script; "
        "`fig8/fairness.csv` (and `fig8s/fairness.csv`) the fairness panels' means and CIs; where "
        "the profile has fairness variants, `figN/fairness_variants.csv` their means and "
        "`figN/price_of_fairness.csv` the price of fairness. `runs/ID/` holds each run as "
        "`dtec run` writes it (metrics.csv, users.csv, summary.json, config.toml, run.json).\n";
  return md;
}

}  // namespace dtec::reproduce
