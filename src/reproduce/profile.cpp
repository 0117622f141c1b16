#include "dtec/reproduce/profile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <toml++/toml.h>

#include "dtec/policy/names.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

#ifndef DTEC_SOURCE_DIR
#define DTEC_SOURCE_DIR "."
#endif

namespace dtec::reproduce {
namespace fs = std::filesystem;
namespace {

constexpr std::array<std::string_view, kSweepParameters> kSweepKeys = {
    "alpha",    "beta",  "mu",         "deadline_s",      "hfqoe_th",
    "compression_ratio", "users", "users_scaled", "cpu_max_hz", "bandwidth_max_hz"};

/// Strict reading of one table of [reproduce]: every key it holds must be
/// read, and every message names file:line and the dotted key.
class Table {
public:
  Table(const toml::table* table, std::string section, std::string file)
      : table_(table), section_(std::move(section)), file_(std::move(file)) {}

  bool has(std::string_view key) const { return table_ && table_->contains(key); }

  /// Item i of the array at `key` (for its line in a message), or null.
  const toml::node* item(std::string_view key, std::size_t i) const {
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    const toml::array* a = n ? n->as_array() : nullptr;
    return a && i < a->size() ? a->get(i) : n;
  }

  const toml::table* subtable(std::string_view key) {
    const toml::node* n = take(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(n, key, "a table");
    return n->as_table();
  }

  int integer(std::string_view key, int lo, int hi) {
    const toml::node* n = need(key, fmt::format("an integer in [{}, {}]", lo, hi));
    auto v = n->value_exact<std::int64_t>();
    if (!v || *v < lo || *v > hi) fail(n, key, fmt::format("an integer in [{}, {}]", lo, hi));
    return static_cast<int>(*v);
  }

  std::string string(std::string_view key) {
    const toml::node* n = need(key, "a string");
    auto v = n->value_exact<std::string>();
    if (!v) fail(n, key, "a string");
    return *v;
  }

  std::vector<std::string> strings(std::string_view key) {
    const std::string expected = "a non-empty array of strings";
    const toml::array* a = array(key, expected);
    std::vector<std::string> out;
    for (const toml::node& item : *a) {
      auto v = item.value_exact<std::string>();
      if (!v) fail(&item, key, expected);
      out.push_back(*v);
    }
    return out;
  }

  std::vector<std::uint64_t> seeds(std::string_view key) {
    const std::string expected = "a non-empty array of distinct non-negative integers";
    const toml::array* a = array(key, expected);
    std::vector<std::uint64_t> out;
    std::set<std::int64_t> seen;
    for (const toml::node& item : *a) {
      auto v = item.value_exact<std::int64_t>();
      if (!v || *v < 0 || !seen.insert(*v).second) fail(&item, key, expected);
      out.push_back(static_cast<std::uint64_t>(*v));
    }
    return out;
  }

  std::vector<double> numbers(std::string_view key) {
    const std::string expected = "a non-empty array of distinct finite numbers";
    const toml::array* a = array(key, expected);
    std::vector<double> out;
    for (const toml::node& item : *a) {
      std::optional<double> v;
      if (auto i = item.value_exact<std::int64_t>()) v = static_cast<double>(*i);
      if (auto d = item.value_exact<double>()) v = *d;
      if (!v || !std::isfinite(*v)) fail(&item, key, expected);
      for (double seen : out) {
        if (seen == *v) fail(&item, key, expected);
      }
      out.push_back(*v);
    }
    return out;
  }

  /// Counts `key` as known, read or not (so that finish() blames only
  /// the keys nobody reads).
  void known(std::string_view key) { used_.insert(std::string(key)); }

  /// Unknown keys are errors, not silently ignored settings.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, node] : *table_) {
      if (!used_.contains(std::string(k.str()))) {
        throw InputError(fmt::format("{}:{}: unknown key '{}.{}'", file_,
                                     node.source().begin.line, section_, k.str()));
      }
    }
  }

  [[noreturn]] void fail(const toml::node* n, std::string_view key,
                         const std::string& expected) const {
    throw InputError(fmt::format("{}:{}: {}.{}: expected {}", file_,
                                 n ? n->source().begin.line : 0, section_, key, expected));
  }

private:
  const toml::node* take(std::string_view key) {
    used_.insert(std::string(key));
    return table_ ? table_->get(key) : nullptr;
  }
  const toml::node* need(std::string_view key, const std::string& expected) {
    const toml::node* n = take(key);
    if (!n) {
      throw InputError(fmt::format("{}: [{}] needs the key '{}' ({})", file_, section_, key,
                                   expected));
    }
    return n;
  }
  const toml::array* array(std::string_view key, const std::string& expected) {
    const toml::node* n = need(key, expected);
    const toml::array* a = n->as_array();
    if (!a || a->empty()) fail(n, key, expected);
    return a;
  }

  const toml::table* table_;
  std::string section_;
  std::string file_;
  std::set<std::string> used_;
};

void check_algorithms(const registry::Registry& table, const std::vector<std::string>& names,
                      Table& t, std::string_view key) {
  for (const std::string& n : names) {
    try {
      (void)table.at(n);
    } catch (const InputError& e) {
      t.fail(nullptr, key, fmt::format("algorithm names ({})", e.what()));
    }
  }
}

/// [reproduce.scenarios]: the worlds (configuration files, relative to the
/// profile), the controllers, the twin's estimators dt-opt runs again with,
/// rounds and seeds. Each world's configuration is its file over the
/// defaults with the profile's own sections and --set on top.
void parse_scenarios(const registry::Registry& table, Profile& p, Table& t,
                     const std::vector<std::uint64_t>& seeds, const StoredFiles& stored) {
  p.scenario_rounds = t.integer("rounds", 1, 10'000'000);
  p.scenario_tail_rounds = t.integer("tail_rounds", 1, p.scenario_rounds);
  p.scenario_seeds = t.has("seeds") ? t.seeds("seeds") : seeds;
  p.scenario_algorithms = t.strings("algorithms");
  check_algorithms(table, p.scenario_algorithms, t, "algorithms");
  std::set<std::string> seen_algorithms;
  for (std::size_t i = 0; i < p.scenario_algorithms.size(); ++i) {
    const std::string& a = p.scenario_algorithms[i];
    if (!seen_algorithms.insert(a).second) {
      t.fail(t.item("algorithms", i), "algorithms",
             fmt::format("distinct algorithm names ({} twice)", a));
    }
  }
  if (t.has("estimators")) {
    constexpr std::array<ChannelEstimator, 5> kAll = {ChannelEstimator::kMean, ChannelEstimator::kLast,
                                                      ChannelEstimator::kEwma, ChannelEstimator::kFitted,
                                                      ChannelEstimator::kScored};
    const std::vector<std::string> names = t.strings("estimators");
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string& name = names[i];
      const toml::node* at = t.item("estimators", i);
      const auto it = std::find_if(kAll.begin(), kAll.end(),
                                   [&](ChannelEstimator e) { return to_string(e) == name; });
      if (it == kAll.end()) {
        t.fail(at, "estimators", fmt::format("channel estimators (mean | last | ewma | fitted | scored), "
                                             "not '{}'", name));
      }
      if (std::find(p.scenario_estimators.begin(), p.scenario_estimators.end(), *it) !=
          p.scenario_estimators.end()) {
        t.fail(at, "estimators", fmt::format("distinct channel estimators ({} twice)", name));
      }
      p.scenario_estimators.push_back(*it);
    }
    if (!p.scenario_estimators.empty() && !seen_algorithms.contains(policy::kDtOpt)) {
      t.fail(t.item("estimators", 0), "estimators", "no estimators unless dt-opt is among the algorithms (they "
                                    "are dt-opt's twin)");
    }
  }
  if (t.has("learner_profiles")) {
    const std::vector<std::string> names = t.strings("learner_profiles");
    for (std::size_t i = 0; i < names.size(); ++i) {
      const toml::node* at = t.item("learner_profiles", i);
      const std::string& name = names[i];
      if (std::find(kAgentProfileNames.begin(), kAgentProfileNames.end(), name) ==
              kAgentProfileNames.end() ||
          name == p.agent_profile) {
        t.fail(at, "learner_profiles",
               fmt::format("agent profiles other than agent_profile ({}), not '{}'",
                           agent_profile_names_text(), name));
      }
      if (std::find(p.scenario_learner_profiles.begin(), p.scenario_learner_profiles.end(),
                    name) != p.scenario_learner_profiles.end()) {
        t.fail(at, "learner_profiles", fmt::format("distinct agent profiles ({} twice)", name));
      }
      p.scenario_learner_profiles.push_back(name);
    }
    const bool learner = std::any_of(p.scenario_algorithms.begin(), p.scenario_algorithms.end(),
                                     [&](const std::string& a) {
                                       return table.at(a).learns();
                                     });
    if (!p.scenario_learner_profiles.empty() && !learner) {
      t.fail(t.item("learner_profiles", 0), "learner_profiles",
             "no learner profiles unless a learner is among the algorithms");
    }
  }
  const fs::path folder = fs::path(p.path).parent_path();
  std::set<std::string> names;
  const std::vector<std::string> entries = t.strings("configs");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string& entry = entries[i];
    const toml::node* at = t.item("configs", i);
    Scenario s;
    s.path = (folder / entry).lexically_normal().string();
    s.name = fs::path(entry).stem().string();
    if (!names.insert(s.name).second) {
      t.fail(at, "configs", fmt::format("configuration files of distinct names ({} twice)",
                                        s.name));
    }
    if (const auto it = stored.find(s.path); it != stored.end()) {
      s.text = it->second;
    } else {
      std::error_code ec;
      if (!fs::is_regular_file(s.path, ec)) {
        t.fail(at, "configs", fmt::format("scenario configuration files (relative to the "
                                          "profile); there is no {}", s.path));
      }
      s.text = read_file(s.path);
    }
    s.config = parse_config_over(parse_config(s.text, s.path), p.text, p.path, "reproduce");
    s.config = apply_overrides(std::move(s.config), p.overrides);
    p.scenarios.push_back(std::move(s));
  }
}

/// The fairness variants of [reproduce.sweeps]: the modes and the sweep
/// algorithms that run again under each.
void parse_fairness(Profile& p, Table& t) {
  if (!t.has("fairness") && !t.has("fairness_algorithms")) return;
  // One without the other is most likely the other misspelt: say that first.
  t.known("fairness");
  t.known("fairness_algorithms");
  t.finish();
  if (!t.has("fairness")) {
    t.fail(t.item("fairness_algorithms", 0), "fairness", "a mode: fairness_algorithms needs it");
  }
  const std::vector<std::string> modes = t.strings("fairness");
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const toml::node* at = t.item("fairness", i);
    // "none" is the plain runs themselves, which every sweep has.
    if (modes[i] != to_string(FairnessMode::kGuarantee)) {
      t.fail(at, "fairness", fmt::format("fairness modes other than none (guarantee), not '{}'",
                                         modes[i]));
    }
    if (std::find(p.sweep_fairness.begin(), p.sweep_fairness.end(), FairnessMode::kGuarantee) !=
        p.sweep_fairness.end()) {
      t.fail(at, "fairness", fmt::format("distinct fairness modes ({} twice)", modes[i]));
    }
    p.sweep_fairness.push_back(FairnessMode::kGuarantee);
  }
  if (p.config.fairness.mode != FairnessMode::kNone) {
    t.fail(t.item("fairness", 0), "fairness",
           fmt::format("no variants where the profile's own [fairness] mode is {}: the variants "
                       "are paired with the reward-maximising runs (mode none)",
                       to_string(p.config.fairness.mode)));
  }
  p.fairness_algorithms = t.strings("fairness_algorithms");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < p.fairness_algorithms.size(); ++i) {
    const std::string& a = p.fairness_algorithms[i];
    const toml::node* at = t.item("fairness_algorithms", i);
    if (std::find(p.sweep_algorithms.begin(), p.sweep_algorithms.end(), a) ==
        p.sweep_algorithms.end()) {
      t.fail(at, "fairness_algorithms",
             fmt::format("names among reproduce.sweeps.algorithms (each variant is paired with "
                         "its plain runs), not '{}'", a));
    }
    if (!seen.insert(a).second) {
      t.fail(at, "fairness_algorithms", fmt::format("distinct algorithm names ({} twice)", a));
    }
  }
}

/// [reproduce.sweeps]: rounds, seeds, the algorithms of Figs. 7-10, the
/// grids and the fairness variants.
void parse_sweeps(const registry::Registry& table, Profile& p, Table& sweeps,
                  const std::vector<std::uint64_t>& seeds) {
  p.sweep_rounds = sweeps.integer("rounds", 1, 10'000'000);
  p.sweep_tail_rounds = sweeps.integer("tail_rounds", 1, p.sweep_rounds);
  p.sweep_seeds = sweeps.has("seeds") ? sweeps.seeds("seeds") : seeds;
  // A profile without Figs. 7-10 (e.g. `long`) names no sweep algorithms.
  if (sweeps.has("algorithms")) {
    p.sweep_algorithms = sweeps.strings("algorithms");
    check_algorithms(table, p.sweep_algorithms, sweeps, "algorithms");
  }
  for (int i = 0; i < kSweepParameters; ++i) {
    const auto param = static_cast<SweepParameter>(i);
    const std::string key(sweep_key(param));
    if (!sweeps.has(key)) continue;
    SweepGrid g{param, sweeps.numbers(key)};
    if (param == SweepParameter::kUsers || param == SweepParameter::kUsersScaled) {
      for (std::size_t v = 0; v < g.values.size(); ++v) {
        const double k = g.values[v];
        if (k != std::floor(k) || k < 1 || k > 1024) {
          sweeps.fail(sweeps.item(key, v), key, "whole numbers of users in [1, 1024]");
        }
      }
    }
    if (param >= SweepParameter::kDeadline && p.sweep_algorithms.empty()) {
      sweeps.fail(nullptr, "algorithms",
                  fmt::format("a non-empty array of strings: the {} grid (Figs. 7-10) needs it",
                              key));
    }
    p.grids.push_back(std::move(g));
  }
  parse_fairness(p, sweeps);
}

}  // namespace

std::string_view sweep_key(SweepParameter p) { return kSweepKeys.at(static_cast<std::size_t>(p)); }

fs::path find_profile(const std::string& name_or_path) {
  if (name_or_path.ends_with(".toml") || name_or_path.find('/') != std::string::npos) {
    return name_or_path;
  }
  const fs::path folder = fs::path("configs") / "reproduce";
  const fs::path relative = folder / (name_or_path + ".toml");
  // The profiles there are what the message offers: one list, the folder's.
  std::set<std::string> offered;
  for (const fs::path& root : {fs::path("."), fs::path(DTEC_SOURCE_DIR)}) {
    std::error_code ec;
    if (fs::is_regular_file(root / relative, ec)) return root / relative;
    for (const auto& entry : fs::directory_iterator(root / folder, ec)) {
      if (entry.path().extension() == ".toml") offered.insert(entry.path().stem().string());
    }
  }
  std::string names;
  for (const std::string& n : offered) names += (names.empty() ? "" : ", ") + n;
  throw InputError(fmt::format(
      "--profile {}: no such profile (looked for {} in the working directory and in {}); give "
      "one of {} or the path of a profile file",
      name_or_path, relative.string(), DTEC_SOURCE_DIR, names.empty() ? "(none found)" : names));
}

Profile load_profile(const registry::Registry& table, const std::string& name_or_path,
                     const std::vector<std::string>& overrides) {
  const fs::path path = find_profile(name_or_path);
  const std::string text = read_file(path);
  // base_config is relative to the profile file; read it before parsing fully.
  toml::table root;
  try {
    root = toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}: invalid TOML: {}", path.string(), e.source().begin.line,
                                 e.description()));
  }
  auto base = root["reproduce"]["base_config"].value_exact<std::string>();
  if (!base) {
    throw InputError(fmt::format("{}: [reproduce] needs the key 'base_config' (the path of a "
                                 "configuration file, relative to this file)",
                                 path.string()));
  }
  const fs::path base_path = path.parent_path() / *base;
  return parse_profile(table, name_or_path, path.string(), text,
                       base_path.lexically_normal().string(), read_file(base_path), overrides);
}

Profile parse_profile(const registry::Registry& table, const std::string& name,
                      const std::string& path, const std::string& text,
                      const std::string& base_config_path, const std::string& base_config_text,
                      const std::vector<std::string>& overrides,
                      const StoredFiles& scenario_files) {
  Profile p;
  p.name = name;
  p.path = path;
  p.text = text;
  p.base_config_path = base_config_path;
  p.base_config_text = base_config_text;
  p.config = parse_config_over(parse_config(base_config_text, base_config_path), text, path,
                               "reproduce");
  p.overrides = overrides;
  p.config = apply_overrides(std::move(p.config), overrides);
  const toml::table root = toml::parse(text, path);  // parsed above already: cannot fail here
  const toml::node* node = root.get("reproduce");
  if (!node || !node->is_table()) {
    throw InputError(fmt::format("{}: not a reproduction profile: it has no [reproduce] table",
                                 path));
  }
  Table r(node->as_table(), "reproduce", path);
  (void)r.string("base_config");
  p.description = r.string("description");
  p.agent_profile = r.string("agent_profile");
  try {
    (void)p.config.agent.profile(p.agent_profile);
  } catch (const InputError&) {
    r.fail(node, "agent_profile", agent_profile_names_text());
  }
  const std::vector<std::uint64_t> seeds = r.seeds("seeds");
  p.checkpoint_every = r.integer("checkpoint_every", 0, 1'000'000);
  p.timing_repetitions = r.integer("timing_repetitions", 0, 1'000'000);

  // Any of the three parts may be left out, not all of them.
  if (!r.has("curves") && !r.has("sweeps") && !r.has("scenarios")) {
    throw InputError(fmt::format("{}: an empty profile: it needs at least one of "
                                 "[reproduce.curves] (Figs. 4 and 5), [reproduce.sweeps] "
                                 "(Figs. 6-10) and [reproduce.scenarios]",
                                 path));
  }
  if (r.has("curves")) {
    Table curves(r.subtable("curves"), "reproduce.curves", path);
    p.curve_rounds = curves.integer("rounds", 1, 10'000'000);
    p.curve_tail_rounds = curves.integer("tail_rounds", 1, p.curve_rounds);
    p.curve_seeds = curves.has("seeds") ? curves.seeds("seeds") : seeds;
    p.curve_algorithms = curves.strings("algorithms");
    check_algorithms(table, p.curve_algorithms, curves, "algorithms");
    curves.finish();
  }
  if (r.has("sweeps")) {
    Table sweeps(r.subtable("sweeps"), "reproduce.sweeps", path);
    parse_sweeps(table, p, sweeps, seeds);
    sweeps.finish();
  }
  if (r.has("scenarios")) {
    Table sc(r.subtable("scenarios"), "reproduce.scenarios", path);
    parse_scenarios(table, p, sc, seeds, scenario_files);
    sc.finish();
  }
  r.finish();
  if (p.curve_algorithms.empty() && p.grids.empty() && p.scenarios.empty()) {
    throw InputError(fmt::format("{}: an empty profile: it runs nothing (no curves, no sweep grid, "
                                 "no scenarios)",
                                 path));
  }
  return p;
}

}  // namespace dtec::reproduce
