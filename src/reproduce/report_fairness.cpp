// REPORT.md's "The price of fairness": what the fairness guarantee costs
// the reward-maximising controllers, and what it buys their users.
#include <fmt/format.h>

#include <cmath>

#include "claims_detail.hpp"
#include "dtec/reproduce/plots.hpp"
#include "dtec/reproduce/report.hpp"
#include "dtec/reproduce/scenarios.hpp"
#include "number_text.hpp"

namespace dtec::reproduce {
namespace {

/// How a paired difference reads: only an interval that excludes 0 says
/// which way the guarantee moves the reward.
std::string_view price_word(const MeanCi& d) {
  const std::string_view w = difference_word(d);
  return w == "below" ? "costs reward" : w == "above" ? "gains reward" : "inconclusive";
}

/// Two decimals, or four where both the price and its interval would read
/// 0.00 (an interval that excludes 0 must show why).
int price_digits(const MeanCi& d) {
  return std::abs(d.mean) < 0.005 && !(d.ci95 >= 0.005) ? 4 : 2;
}

std::string sweep_heading(SweepParameter p) {
  switch (p) {
    case SweepParameter::kUsers: return "Fig. 8: users K, the cell's budgets fixed";
    case SweepParameter::kUsersScaled: return "Fig. 8s: users K, resources scaled per user";
    default: return fmt::format("{}: {}", sweep_figure(p), sweep_label(p));
  }
}

}  // namespace

std::string price_of_fairness_markdown(const Aggregates& a, const Plan& plan) {
  const Profile& p = plan.profile;
  const registry::Registry& table = plan.policies;
  bool any = false;
  for (const SweepResult& r : a.sweeps) any = any || !r.fair.empty();
  if (!any) return "";
  std::string names;
  for (std::size_t i = 0; i < p.fairness_algorithms.size(); ++i) {
    const char* sep = i == 0 ? "" : i + 1 == p.fairness_algorithms.size() ? " and " : ", ";
    names += sep + display_name(table, p.fairness_algorithms[i]);
  }
  std::string seeds;
  for (std::size_t i = 0; i < p.sweep_seeds.size(); ++i) {
    seeds += fmt::format("{}{}", i ? ", " : "", p.sweep_seeds[i]);
  }
  const FairnessConfig& fc = p.config.fairness;
  std::string md = fmt::format(
      "## The price of fairness\n\n{} ran again with [fairness] mode = \"guarantee\" "
      "(docs/fairness.md): a user that has gone {} slots in a row without a FoV is admitted "
      "in the next, so that none starves where the cell can serve the users due: the "
      "\"(fair)\" series of the figures above. The price of fairness is the fair "
      "variant's reward minus the reward-maximising one's, paired by seed (mean ± 95% CI "
      "over seeds {}, per-run means over the last {} of {} rounds): below 0, the guarantee "
      "costs reward; **costs reward** only where the interval excludes 0. Jain's index of the "
      "users' delivered fractions per round (1: all alike) and the longest starvation (slots "
      "in a row a user went without a FoV) show what it buys.\n\n",
      names, fc.max_starvation_slots, seeds, a.sweep_tail_rounds,
      p.sweep_rounds);
  for (const SweepResult& r : a.sweeps) {
    if (r.fair.empty()) continue;
    md += fmt::format("### {}\n\n", sweep_heading(r.parameter));
    md += fmt::format(
        "| {} | algorithm | reward | reward (fair) | price of fairness | which way | Jain's index | Jain's "
        "index (fair) | longest starvation (slots) | longest starvation (fair) |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n",
        sweep_label(r.parameter));
    for (std::size_t v = 0; v < r.values.size(); ++v) {
      for (const FairSeries& f : r.fair) {
        const Tail& plain = r.tail[f.plain][v];
        const Tail& fair = f.tail[v];
        md += fmt::format("| {:g} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                          sweep_display_value(r.parameter, r.values[v]),
                          display_name(table, f.algorithm), pm(plain.reward), pm(fair.reward),
                          claims_detail::signed_pm(f.price[v], price_digits(f.price[v])),
                          price_word(f.price[v]),
                          pm(plain.jain_delivered, 4), pm(fair.jain_delivered, 4),
                          pm(plain.longest_starvation_slots, 1),
                          pm(fair.longest_starvation_slots, 1));
      }
    }
    md += "\n";
  }
  return md;
}

}  // namespace dtec::reproduce
