// REPORT.md's learning sections of the scenarios profile (learner_profiles):
// the learner of each learner profile against dt-opt's twins and the
// tightest bound, and the paper's learning claims in the worlds where the
// learners differ from dt-opt.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtec/policy/names.hpp"
#include "dtec/reproduce/plots.hpp"
#include "dtec/reproduce/scenarios.hpp"
#include "number_text.hpp"

namespace dtec::reproduce {
namespace {

bool every_seed_above(const MeanCi& a, const MeanCi& b) {
  if (a.samples.size() != b.samples.size() || a.samples.empty()) return false;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    if (!(a.samples[i] > b.samples[i])) return false;
  }
  return true;
}

std::string diff_cell(const ScenarioRow* a, const ScenarioRow* b) {
  if (!a || !b) return "—";
  const MeanCi d = paired_difference(a->reward, b->reward);
  return fmt::format("{} ({})", pm(d, 3), difference_word(d));
}

/// agrees where every step of the chain is above, differs where one is
/// below, inconclusive otherwise.
std::string_view chain_verdict(const std::vector<MeanCi>& steps) {
  bool all_above = !steps.empty();
  for (const MeanCi& d : steps) {
    if (difference_word(d) == "below") return "differs";
    all_above = all_above && difference_word(d) == "above";
  }
  return all_above ? "agrees" : "inconclusive";
}

/// The learner of `lp` (FPER-CDDPG, else the first learner) in every world;
/// `lp` is "" for the profile's own rows, which `profile` then names.
std::string against_twins(const std::vector<ScenarioResult>& results, const Plan& plan,
                          const std::string& lp, const std::string& profile) {
  const Profile& p = plan.profile;
  std::string algorithm;
  for (const std::string& a : p.scenario_algorithms) {
    const ScenarioRow* row = find_row(results.front(), a, lp);
    if (!row || !row->learner) continue;
    if (algorithm.empty() || a == policy::kFperCddpg) algorithm = a;
  }
  if (algorithm.empty()) return "";
  const std::string name = display_name(plan.policies, algorithm);
  std::string md = fmt::format(
      "## {} with profile `{}` against the twins\n\nIn every world: its executed reward, "
      "its paired difference to dt-opt on the paper's twin{} (\"every seed\": above it on each "
      "seed), and the part of dt-opt's gap to the tightest bound it closes (the causal bound "
      "where it is one, else the oracle where it is one; the gap also as a share of the "
      "bound's reward).\n\n| world | reward | − dt-opt (paper "
      "twin) | every seed |",
      name, profile, p.scenario_estimators.empty() ? "" : " and on each other twin");
  std::string rule = "|---|---|---|---|";
  for (ChannelEstimator e : p.scenario_estimators) {
    md += fmt::format(" − dt-opt ({} twin) |", to_string(e));
    rule += "---|";
  }
  md += " bound − dt-opt | gap closed |\n" + rule + "---|---|\n";
  for (const ScenarioResult& r : results) {
    const ScenarioRow* learner = find_row(r, algorithm, lp);
    const ScenarioRow* dt_opt = find_row(r, policy::kDtOpt);
    if (!learner || !dt_opt) continue;
    md += fmt::format("| {} | {} | {} | {} |", r.name, pm(learner->reward), diff_cell(learner, dt_opt),
                      every_seed_above(learner->reward, dt_opt->reward) ? "yes" : "no");
    for (ChannelEstimator e : p.scenario_estimators) {
      const ScenarioRow* other = nullptr;
      for (const ScenarioRow& row : r.rows) {
        if (row.estimator == e) other = &row;
      }
      md += fmt::format(" {} |", diff_cell(learner, other));
    }
    const ScenarioRow* bound = r.causal.bound ? find_row(r, policy::kCausal)
                               : r.causal.oracle_bound ? find_row(r, policy::kOracle)
                                                       : nullptr;
    if (bound) {
      const MeanCi gap = paired_difference(bound->reward, dt_opt->reward);
      const MeanCi won = paired_difference(learner->reward, dt_opt->reward);
      md += fmt::format(" {} ({}, {:.1f}%) | {} |\n", pm(gap, 3),
                        bound->algorithm == policy::kCausal ? "causal" : "oracle",
                        100.0 * gap.mean / bound->reward.mean,
                        difference_word(gap) == "above"
                            ? fmt::format("{:.0f}%", 100.0 * won.mean / gap.mean)
                            : "— (no gap: the CI includes 0)");
    } else {
      md += " — (no bound here) | — |\n";
    }
  }
  return md + "\n";
}

/// CDDPG < PER-CDDPG < FPER-CDDPG and continual > offline, with profile `lp`.
std::string learning_claims(const std::vector<ScenarioResult>& results, const std::string& lp,
                            const std::string& profile) {
  std::string md = fmt::format(
      "## The paper's learning claims with profile `{}`\n\nPaired by seed in every world; "
      "\"agrees\" only where every step's 95% CI is above 0, \"differs\" where one is below.\n\n"
      "| world | PER − CDDPG | FPER − PER | CDDPG < PER < FPER | CDDPG − offline | PER − offline | "
      "FPER − offline | continual > offline |\n|---|---|---|---|---|---|---|---|\n",
      profile);
  bool any = false;
  for (const ScenarioResult& r : results) {
    const ScenarioRow* c = find_row(r, policy::kCddpg, lp);
    const ScenarioRow* per = find_row(r, policy::kPerCddpg, lp);
    const ScenarioRow* f = find_row(r, policy::kFperCddpg, lp);
    const ScenarioRow* off = find_row(r, policy::kOfflineDdpg, lp);
    if (!c || !per || !f) continue;
    any = true;
    const std::string order(chain_verdict({paired_difference(per->reward, c->reward),
                                           paired_difference(f->reward, per->reward)}));
    std::string offline = "—";
    if (off) {
      std::vector<MeanCi> steps;
      for (const ScenarioRow* x : {c, per, f}) steps.push_back(paired_difference(x->reward, off->reward));
      offline = std::string(chain_verdict(steps));
    }
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.name, diff_cell(per, c),
                      diff_cell(f, per), order, diff_cell(c, off), diff_cell(per, off),
                      diff_cell(f, off), offline);
  }
  return any ? md + "\n" : "";
}

}  // namespace

std::string scenario_learning_markdown(const std::vector<ScenarioResult>& results,
                                       const Plan& plan) {
  if (results.empty()) return "";
  // Without other learner profiles the profile's own learner is the one
  // judged (profile scenarios-long: the worlds' default learner).
  if (plan.profile.scenario_learner_profiles.empty()) {
    const std::string& own = plan.profile.agent_profile;
    return against_twins(results, plan, "", own) + learning_claims(results, "", own);
  }
  std::string md;
  for (const std::string& lp : plan.profile.scenario_learner_profiles) {
    md += against_twins(results, plan, lp, lp);
    md += learning_claims(results, lp, lp);
  }
  return md;
}

}  // namespace dtec::reproduce
