#include "dtec/reproduce/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "dtec/util/error.hpp"

namespace dtec::reproduce {
namespace {

std::string key_of(const std::string& algorithm, const std::string& setting, int rounds,
                   std::uint64_t seed) {
  return fmt::format("{}|{}|{}|{}", algorithm, setting, rounds, seed);
}

/// A directory name: the setting with '=' replaced, nothing a shell minds.
std::string run_id(const std::string& algorithm, const std::string& setting, int rounds,
                   std::uint64_t seed) {
  std::string s = setting;
  for (char& c : s) {
    if (c == '=') c = '-';
    if (c == ';') c = '_';
  }
  return fmt::format("{}_{}_r{}_s{}", algorithm, s, rounds, seed);
}

/// The configuration TOML that sets one sweep value, so that the
/// configuration reader checks its range like any other key.
std::string sweep_toml(const Profile& p, SweepParameter param, double value) {
  const std::string v = fmt::format("{}", value);
  const std::string real = v.find_first_of(".eEn") == std::string::npos ? v + ".0" : v;
  switch (param) {
    case SweepParameter::kAlpha:
      return fmt::format("[agent.{}]\nalpha = {}\n", p.agent_profile, real);
    case SweepParameter::kBeta:
      return fmt::format("[agent.{}]\nbeta = {}\n", p.agent_profile, real);
    case SweepParameter::kMu:
      return fmt::format("[agent.{}]\nmu = {}\n", p.agent_profile, real);
    case SweepParameter::kDeadline:
      return fmt::format("[system]\ndeadline_s = {}\n", real);
    case SweepParameter::kHfqoeThreshold:
      return fmt::format("[system]\nhfqoe_th = {}\n", real);
    case SweepParameter::kCompressionRatio:
      return fmt::format("[system]\ncompression_ratio = {}\n", real);
    case SweepParameter::kCpuMax:
      return fmt::format("[system]\ncpu_max_hz = {}\n", real);
    case SweepParameter::kBandwidthMax:
      return fmt::format("[system]\nbandwidth_max_hz = {}\n", real);
    case SweepParameter::kUsers:
    case SweepParameter::kUsersScaled: {
      // K users by the configuration's placement rule (docs/model.md,
      // "Scenario"): at most the listed positions, the first K; beyond them,
      // extend_uniform draws the rest (fixed placement_seed, so every seed
      // and algorithm of one K sees one geometry).
      const int users = static_cast<int>(value);
      const bool beyond = users > static_cast<int>(p.config.system.user_positions_m.size());
      std::string toml = fmt::format("[system]\nusers = {}\n", users);
      if (beyond) toml += "user_placement = \"extend_uniform\"\n";
      // Fig. 8s: the budgets are resource_reference_users users' and grow
      // with K, so that more users do not mean a fuller cell.
      if (param == SweepParameter::kUsersScaled) toml += "resource_scaling = \"per_user\"\n";
      return toml;
    }
  }
  throw std::logic_error("sweep_toml: unknown parameter");
}

/// Expected run time in units of one base-setting uniform-replay learner
/// round (the row's round cost); only the order of the run list depends
/// on it.
double run_cost(const policy::PolicyInfo& row, const Config& c, const std::string& agent_profile,
                int rounds) {
  double r = rounds;
  if (row.training == policy::Training::kOffline) r += c.agent.profile(agent_profile).learner.offline_rounds;
  return r * row.round_cost(c.system.users);
}

}  // namespace

const RunItem& Plan::find(const std::string& algorithm, const std::string& setting, int rounds,
                          std::uint64_t seed) const {
  const auto it = index.find(key_of(algorithm, setting, rounds, seed));
  if (it == index.end()) {
    throw std::logic_error(fmt::format("plan has no run {} / {} / {} rounds / seed {}", algorithm,
                                       setting, rounds, seed));
  }
  return runs[it->second];
}

std::string scenario_setting(const std::string& scenario,
                             std::optional<ChannelEstimator> estimator) {
  return estimator ? fmt::format("scenario={};estimator={}", scenario, to_string(*estimator))
                   : fmt::format("scenario={}", scenario);
}

std::string scenario_learner_setting(const std::string& scenario, const std::string& profile) {
  return fmt::format("scenario={};learner={}", scenario, profile);
}

std::string fairness_setting(const std::string& setting, FairnessMode mode) {
  return fmt::format("{};fairness={}", setting, to_string(mode));
}

Plan build_plan(const registry::Registry& table, const Profile& profile) {
  Plan plan;
  plan.profile = profile;
  plan.policies = table;
  plan.timing = profile.timing_repetitions > 0;
  std::map<std::string, std::size_t> by_content;  // algorithm|rounds|seed|config -> run
  auto add = [&](const std::string& algorithm, const std::string& setting, int rounds,
                 std::uint64_t seed, const Config& config) {
    const std::string key = key_of(algorithm, setting, rounds, seed);
    if (plan.index.contains(key)) return;
    const std::string content = fmt::format("{}|{}|{}|{}", algorithm, rounds, seed,
                                            to_toml(config));
    if (const auto it = by_content.find(content); it != by_content.end()) {
      plan.index[key] = it->second;
      return;
    }
    RunItem item;
    item.id = run_id(algorithm, setting, rounds, seed);
    item.algorithm = algorithm;
    item.setting = setting;
    item.rounds = rounds;
    item.seed = seed;
    item.config = config;
    item.cost = run_cost(table.at(algorithm), config, profile.agent_profile, rounds);
    by_content[content] = plan.runs.size();
    plan.index[key] = plan.runs.size();
    plan.runs.push_back(std::move(item));
  };
  for (const std::string& a : profile.curve_algorithms) {
    for (std::uint64_t s : profile.curve_seeds) add(a, "base", profile.curve_rounds, s, profile.config);
  }
  for (const SweepGrid& g : profile.grids) {
    const bool fig6 = g.parameter == SweepParameter::kAlpha ||
                      g.parameter == SweepParameter::kBeta || g.parameter == SweepParameter::kMu;
    const std::vector<std::string> algorithms =
        fig6 ? std::vector<std::string>{kProposedAlgorithm} : profile.sweep_algorithms;
    for (double v : g.values) {
      SweepPoint point{g.parameter, v, fmt::format("{}={:g}", sweep_key(g.parameter), v)};
      const std::string name = fmt::format("{}: reproduce.sweeps.{} = {}", profile.path,
                                           sweep_key(g.parameter), v);
      const Config config =
          parse_config_over(profile.config, sweep_toml(profile, g.parameter, v), name, {});
      for (const std::string& a : algorithms) {
        for (std::uint64_t s : profile.sweep_seeds) add(a, point.setting, profile.sweep_rounds, s, config);
      }
      // The fairness variants: the same runs with [fairness] mode set, in
      // settings of their own so that their ids never meet the plain ones'.
      for (FairnessMode mode : fig6 ? std::vector<FairnessMode>{} : profile.sweep_fairness) {
        const Config fair = parse_config_over(
            config, fmt::format("[fairness]\nmode = \"{}\"\n", to_string(mode)),
            fmt::format("{}: reproduce.sweeps.fairness = {} ({})", profile.path, to_string(mode),
                        point.setting),
            {});
        for (const std::string& a : profile.fairness_algorithms) {
          for (std::uint64_t s : profile.sweep_seeds) {
            add(a, fairness_setting(point.setting, mode), profile.sweep_rounds, s, fair);
          }
        }
      }
      plan.sweep_points.push_back(std::move(point));
    }
  }
  // Every controller in every world; dt-opt again with each twin estimator.
  for (const Scenario& sc : profile.scenarios) {
    const std::string setting = scenario_setting(sc.name);
    for (const std::string& a : profile.scenario_algorithms) {
      for (std::uint64_t s : profile.scenario_seeds) {
        add(a, setting, profile.scenario_rounds, s, sc.config);
      }
    }
    for (ChannelEstimator e : profile.scenario_estimators) {
      const std::string name = fmt::format("{}: reproduce.scenarios.estimators = {} ({})",
                                           profile.path, to_string(e), sc.path);
      const Config config = parse_config_over(
          sc.config, fmt::format("[twin]\nchannel_estimator = \"{}\"\n", to_string(e)), name, {});
      for (std::uint64_t s : profile.scenario_seeds) {
        add(policy::kDtOpt, scenario_setting(sc.name, e), profile.scenario_rounds, s, config);
      }
    }
    // The learners again with each learner profile: the run's agent profile
    // section holds that profile (the run's config.toml shows it).
    for (const std::string& lp : profile.scenario_learner_profiles) {
      Config config = sc.config;
      config.agent.profile(profile.agent_profile) = config.agent.profile(lp);
      for (const std::string& a : profile.scenario_algorithms) {
        if (!table.at(a).learns()) continue;
        for (std::uint64_t s : profile.scenario_seeds) {
          add(a, scenario_learner_setting(sc.name, lp), profile.scenario_rounds, s, config);
        }
      }
    }
  }
  // Most expensive first (workers and shards balance better), ties by id.
  std::vector<std::size_t> order(plan.runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (plan.runs[a].cost != plan.runs[b].cost) return plan.runs[a].cost > plan.runs[b].cost;
    return plan.runs[a].id < plan.runs[b].id;
  });
  std::vector<std::size_t> position(order.size());
  std::vector<RunItem> sorted;
  sorted.reserve(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    position[order[i]] = i;
    sorted.push_back(std::move(plan.runs[order[i]]));
  }
  plan.runs = std::move(sorted);
  for (auto& [key, i] : plan.index) i = position[i];
  return plan;
}

std::vector<const RunItem*> shard_runs(const Plan& plan, Shard shard) {
  std::vector<const RunItem*> out;
  for (std::size_t i = static_cast<std::size_t>(shard.index - 1); i < plan.runs.size();
       i += static_cast<std::size_t>(shard.count)) {
    out.push_back(&plan.runs[i]);
  }
  return out;
}

bool shard_has_timing(const Plan& plan, Shard shard) { return plan.timing && shard.index == 1; }

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  auto parse = [&](std::string_view part, int& out) {
    const auto [p, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && p == part.data() + part.size();
  };
  const std::string_view t(text);
  if (slash == std::string::npos || !parse(t.substr(0, slash), s.index) ||
      !parse(t.substr(slash + 1), s.count) || s.count < 1 || s.index < 1 || s.index > s.count) {
    throw InputError(fmt::format("--shard {}: expected I/N with 1 <= I <= N (e.g. 2/8)", text));
  }
  return s;
}

}  // namespace dtec::reproduce
