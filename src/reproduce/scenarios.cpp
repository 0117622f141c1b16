// The scenarios profile's numbers: tail means per controller and world,
// paired differences, the causal controller's note, the channel statistics.
#include "dtec/reproduce/scenarios.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtec/model/system.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/reproduce/plots.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/world/channel_process.hpp"

namespace dtec::reproduce {
namespace fs = std::filesystem;
using experiment::RoundMetrics;
namespace {

/// Mean of one metrics.csv column over a run's last `tail` rounds.
double tail_mean(const std::vector<RoundMetrics>& rounds, int tail, double RoundMetrics::*column) {
  double sum = 0;
  for (std::size_t i = rounds.size() - static_cast<std::size_t>(tail); i < rounds.size(); ++i) {
    sum += rounds[i].*column;
  }
  return sum / tail;
}

std::string csv_num(double v) { return std::isnan(v) ? "nan" : fmt::format("{:.6g}", v); }

std::string ci_cells(const std::optional<MeanCi>& m) {
  return m ? fmt::format("{},{}", csv_num(m->mean), csv_num(m->ci95)) : std::string(",");
}

bool any_positive(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return x > 0; });
}

}  // namespace

CausalNote causal_note(const Config& c) {
  CausalNote n;
  std::vector<std::string> parts;
  if (c.world.channel == ChannelModel::kTrace) {
    n.bound = false;
    parts.push_back("plans on the trace's empirical marginal, not a bound");
  } else if (any_positive(c.world.shadowing_std_db) || c.world.blockage == BlockageModel::kMarkov) {
    parts.push_back("knows the slot's large-scale state (shadowing, blockage) and plans on the "
                    "small-scale fading's distribution: a bound for controllers that know no more");
  }
  if (c.world.render_contention != RenderContention::kNone) {
    // The oracle and causal plan a second time on the CPU their first plan's
    // load would leave (docs/oracle.md, "Load-dependent rendering").
    n.bound = false;
    n.oracle_bound = false;
    parts.push_back("plans for the render contention as the oracle does, again on the CPU its "
                    "first plan's load would leave: a contention-aware plan, not a bound (nor is "
                    "the oracle's here)");
  }
  if (parts.empty()) {
    parts.push_back("is a bound: it knows everything but the slot's fading, which it knows as the "
                    "channel's distribution given the slots before");
  }
  for (const std::string& p : parts) n.text += (n.text.empty() ? "" : "; ") + p;
  const bool large_scale = !parts.empty() && parts.front().starts_with("knows the slot's large");
  n.short_text = !n.bound ? "not a bound" : large_scale ? "bound given the large-scale state" : "bound";
  n.oracle_short_text = n.oracle_bound ? "" : "contention-aware plan, not a bound";
  return n;
}

ChannelStats channel_statistics(const Config& config, std::uint64_t seed, int slots) {
  const model::SystemParams params(config.system);
  const auto channel = world::make_channel_process(params, config.world);
  channel->reset(seed);
  const int users = config.system.users;
  std::vector<std::vector<double>> h(static_cast<std::size_t>(users),
                                     std::vector<double>(static_cast<std::size_t>(slots)));
  std::vector<double> gains(static_cast<std::size_t>(users));
  for (int t = 0; t < slots; ++t) {
    channel->draw(gains);
    for (int k = 0; k < users; ++k) h[k][t] = gains[k];
  }
  ChannelStats s;
  s.slots = slots;
  s.users = users;
  std::vector<double> pooled;
  for (const auto& u : h) pooled.insert(pooled.end(), u.begin(), u.end());
  std::sort(pooled.begin(), pooled.end());
  const double n = static_cast<double>(pooled.size());
  for (double v : pooled) s.mean += v / n;
  s.deep_fade = static_cast<double>(std::lower_bound(pooled.begin(), pooled.end(), 0.1) -
                                    pooled.begin()) / n;
  // 10^-4 .. 10^2 in 1/10 decades: Exp(1)'s deep fades, its tail and a
  // shadowed channel's longer one.
  for (int i = -40; i <= 20; ++i) {
    const double x = std::pow(10.0, i / 10.0);
    const double below =
        static_cast<double>(std::upper_bound(pooled.begin(), pooled.end(), x) - pooled.begin()) / n;
    s.x.push_back(x);
    s.cdf.push_back(below);
    s.ccdf.push_back(1.0 - below);
  }
  // Autocorrelation per user (its own mean and variance), then the mean over users.
  s.autocorrelation.assign(kChannelLags + 1, 0.0);
  for (const auto& u : h) {
    double m = 0;
    for (double v : u) m += v / slots;
    double var = 0;
    for (double v : u) var += (v - m) * (v - m);
    for (int lag = 0; lag <= kChannelLags && lag < slots; ++lag) {
      double cov = 0;
      for (int t = 0; t + lag < slots; ++t) cov += (u[t] - m) * (u[t + lag] - m);
      s.autocorrelation[lag] += (var > 0 ? cov / var : (lag == 0 ? 1.0 : 0.0)) / users;
    }
  }
  return s;
}

const ScenarioRow* find_row(const ScenarioResult& result, std::string_view algorithm,
                            std::string_view learner_profile) {
  for (const ScenarioRow& row : result.rows) {
    if (row.algorithm == algorithm && !row.estimator && row.learner_profile == learner_profile) {
      return &row;
    }
  }
  return nullptr;
}

std::string_view difference_word(const MeanCi& d) {
  if (std::isnan(d.ci95)) return "inconclusive";
  if (d.lo() > 0) return "above";
  if (d.hi() < 0) return "below";
  return "inconclusive";
}

std::vector<ScenarioResult> aggregate_scenarios(const Plan& plan, const RunData& data) {
  const Profile& p = plan.profile;
  const registry::Registry& table = plan.policies;
  const bool variants = !p.scenario_estimators.empty();
  std::vector<ScenarioResult> out;
  for (const Scenario& sc : p.scenarios) {
    ScenarioResult r;
    r.name = sc.name;
    r.path = sc.path;
    r.causal = causal_note(sc.config);
    auto row_of = [&](const std::string& algorithm, std::optional<ChannelEstimator> e,
                      const std::string& learner_profile = {}) {
      ScenarioRow row;
      row.algorithm = algorithm;
      row.estimator = e;
      row.learner_profile = learner_profile;
      row.setting = learner_profile.empty() ? scenario_setting(sc.name, e)
                                            : scenario_learner_setting(sc.name, learner_profile);
      const policy::PolicyInfo& info = table.at(algorithm);
      row.learner = info.learns();
      row.deployable = info.deployable();
      row.name = display_name(table, algorithm);
      row.label = row.name;
      if (!learner_profile.empty()) {
        row.name = row.label = row.name + fmt::format(" (profile {})", learner_profile);
      } else if (e) {
        row.name = row.label = row.name + fmt::format(" ({} twin)", to_string(*e));
      } else if (algorithm == policy::kDtOpt && variants) {
        row.name = row.label = row.name + " (paper twin)";
      } else if (algorithm == policy::kOracle && !r.causal.oracle_bound) {
        row.label = fmt::format("{} ({})", row.name, r.causal.oracle_short_text);
      } else if (algorithm == policy::kCausal) {
        // "Causal bound (not a bound)" would contradict itself.
        if (row.name.ends_with(" bound")) row.name.resize(row.name.size() - 6);
        row.label = fmt::format("{} ({})", row.name, r.causal.short_text);
      }
      std::vector<double> reward, greedy, desync, latency, delivery, hfqoe;
      for (std::uint64_t s : p.scenario_seeds) {
        const auto& rounds = data.at(plan.find(algorithm, row.setting, p.scenario_rounds, s).id);
        const int tail = p.scenario_tail_rounds;
        reward.push_back(tail_mean(rounds, tail, &RoundMetrics::reward));
        greedy.push_back(tail_mean(rounds, tail, &RoundMetrics::greedy_reward));
        desync.push_back(tail_mean(rounds, tail, &RoundMetrics::desync_ms));
        latency.push_back(tail_mean(rounds, tail, &RoundMetrics::latency_ms));
        delivery.push_back(tail_mean(rounds, tail, &RoundMetrics::delivery_rate));
        hfqoe.push_back(tail_mean(rounds, tail, &RoundMetrics::hfqoe));
      }
      row.reward = mean_ci95(reward);
      row.greedy_reward = mean_ci95(greedy);
      row.desync_ms = mean_ci95(desync);
      row.latency_ms = mean_ci95(latency);
      row.delivery_rate = mean_ci95(delivery);
      row.hfqoe = mean_ci95(hfqoe);
      return row;
    };
    for (const std::string& a : p.scenario_algorithms) r.rows.push_back(row_of(a, std::nullopt));
    for (ChannelEstimator e : p.scenario_estimators) r.rows.push_back(row_of(policy::kDtOpt, e));
    for (const std::string& lp : p.scenario_learner_profiles) {
      for (const std::string& a : p.scenario_algorithms) {
        if (table.at(a).learns()) {
          r.rows.push_back(row_of(a, std::nullopt, lp));
        }
      }
    }
    const ScenarioRow* oracle = find_row(r, policy::kOracle);
    const ScenarioRow* dt_opt = find_row(r, policy::kDtOpt);
    const MeanCi oracle_reward = oracle ? oracle->reward : MeanCi{};
    const MeanCi dt_opt_reward = dt_opt ? dt_opt->reward : MeanCi{};
    for (ScenarioRow& row : r.rows) {
      if (oracle && &row != oracle) row.gap = paired_difference(oracle_reward, row.reward);
      if (dt_opt && &row != dt_opt) {
        row.vs_dt_opt = paired_difference(row.reward, dt_opt_reward);
      }
      if (row.estimator && dt_opt) {
        r.twin_headlines.push_back({*row.estimator, paired_difference(dt_opt_reward, row.reward)});
      }
    }
    r.channel = channel_statistics(sc.config);
    out.push_back(std::move(r));
  }
  return out;
}

void write_scenario_outputs(const std::vector<ScenarioResult>& results, const Plan& plan,
                            const RunData& data, const fs::path& out) {
  const Profile& p = plan.profile;
  const fs::path dir = out / "scenarios";
  fs::create_directories(dir);
  std::string agg =
      "scenario,controller,setting,reward_mean,reward_ci95,greedy_reward_mean,greedy_reward_ci95,"
      "desync_ms_mean,desync_ms_ci95,gap_mean,gap_ci95,vs_dt_opt_mean,vs_dt_opt_ci95\n";
  std::string raw = "scenario,controller,setting,seed,run,reward,greedy_reward,desync_ms\n";
  for (const ScenarioResult& r : results) {
    for (const ScenarioRow& row : r.rows) {
      agg += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", r.name, row.algorithm, row.setting,
                         csv_num(row.reward.mean), csv_num(row.reward.ci95),
                         csv_num(row.greedy_reward.mean), csv_num(row.greedy_reward.ci95),
                         csv_num(row.desync_ms.mean), csv_num(row.desync_ms.ci95),
                         ci_cells(row.gap), ci_cells(row.vs_dt_opt));
      for (std::size_t i = 0; i < p.scenario_seeds.size(); ++i) {
        const RunItem& run =
            plan.find(row.algorithm, row.setting, p.scenario_rounds, p.scenario_seeds[i]);
        (void)data.at(run.id);
        raw += fmt::format("{},{},{},{},{},{},{},{}\n", r.name, row.algorithm, row.setting,
                           p.scenario_seeds[i], run.id, csv_num(row.reward.samples[i]),
                           csv_num(row.greedy_reward.samples[i]),
                           csv_num(row.desync_ms.samples[i]));
      }
    }
    draw_channel_figure(r, dir / r.name);
  }
  write_file_atomic(dir / "aggregate.csv", agg);
  write_file_atomic(dir / "raw.csv", raw);
}

}  // namespace dtec::reproduce
