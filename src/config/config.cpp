#include "dtec/config/config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"
#include "learner_combinations.hpp"
#include "sections.hpp"
#include "toml_reader.hpp"
#include "toml_writer.hpp"

namespace dtec {
namespace {

using namespace config_detail;

void check(bool ok, const Config& c, const std::string& what) {
  if (!ok) throw InputError(c.source_name + ": " + what);
}

}  // namespace

std::string_view to_string(FairnessHorizon h) { return kHorizonChoices.at(static_cast<int>(h)); }
std::string_view to_string(FairnessMode m) {
  return kFairnessModeChoices.at(static_cast<int>(m));
}
std::string_view to_string(ResourceScaling s) {
  return kResourceScalingChoices.at(static_cast<int>(s));
}
std::string_view to_string(NoiseMode m) { return kNoiseChoices.at(static_cast<int>(m)); }
std::string_view to_string(GazeSource s) { return kGazeSourceChoices.at(static_cast<int>(s)); }
std::string_view to_string(Neighbourhood n) {
  return kNeighbourhoodChoices.at(static_cast<int>(n));
}
std::string_view to_string(AttentionPrediction p) {
  return kAttentionPredictionChoices.at(static_cast<int>(p));
}
std::string_view to_string(BiasEstimator e) {
  return kBiasEstimatorChoices.at(static_cast<int>(e));
}
std::string_view to_string(ChannelModel m) { return kChannelModelChoices.at(static_cast<int>(m)); }
std::string_view to_string(FadingCorrelation m) {
  return kFadingCorrelationChoices.at(static_cast<int>(m));
}
std::string_view to_string(BlockageModel m) { return kBlockageChoices.at(static_cast<int>(m)); }
std::string_view to_string(RenderContention m) {
  return kRenderContentionChoices.at(static_cast<int>(m));
}
std::string_view to_string(ChannelEstimator m) {
  return kChannelEstimatorChoices.at(static_cast<int>(m));
}
double per_user(const std::vector<double>& values, int user) {
  if (values.empty()) throw std::logic_error("per_user: an empty per-user list");
  return values.size() == 1 ? values[0] : values.at(static_cast<std::size_t>(user));
}
std::string_view to_string(UserPlacement p) {
  return kUserPlacementChoices.at(static_cast<int>(p));
}
std::string_view to_string(RewardSource s) {
  return kRewardSourceChoices.at(static_cast<int>(s));
}
std::string_view to_string(ActionSpace s) {
  return kActionSpaceChoices.at(static_cast<int>(s));
}

Config default_config() {
  Config c;
  // The profile that learns on the DTEC environment (docs/learning.md).
  DdpgConfig& d = c.agent.tuned.ddpg;
  d.actor_learning_rate = 1e-4;
  d.critic_learning_rate = 1e-3;
  d.gamma = 0.0;
  // The critic learns the reward relative to dt-opt's plan on the same twin
  // view (reward_baseline below): O(1) without an offset or a scale.
  d.reward_offset = 0.0;
  d.reward_scale = 1.0;
  d.noise_std_start = 0.1;
  d.noise_std_end = 0.02;
  d.noise_decay_slots = 20000;
  // The actor picks each user's miss risk and dt-opt's solver plans at it;
  // the critic learns the twin's expected reward (docs/learning.md).
  c.agent.tuned.learner.action_space = ActionSpace::kGuided;
  c.agent.tuned.learner.reward_source = RewardSource::kTwinExpected;
  c.agent.tuned.learner.reward_baseline = RewardBaseline::kDtOpt;
  // tuned, taught by the world: the physical reward minus dt-opt's plan at
  // the slot's measured gains (a control variate for the fading), the
  // feedback features (the channel's memory), and less exploration noise,
  // which the physical reward pays for in missed deadlines.
  AgentConfig& f = c.agent.feedback;
  f = c.agent.tuned;
  f.learner.reward_source = RewardSource::kPhysical;
  f.learner.reward_baseline = RewardBaseline::kDtOptMeasured;
  f.learner.state_features = StateFeatures::kFeedback;
  f.ddpg.noise_std_start = 0.05;
  f.ddpg.noise_std_end = 0.01;
  // feedback, deployed behind the gate: dt-opt's plan until its own measures better.
  AgentConfig& g = c.agent.gated;
  g = f;
  g.learner.deployment = Deployment::kGated;
  return c;
}

std::string agent_profile_names_text() {
  std::string s;
  for (std::size_t i = 0; i < kAgentProfileNames.size(); ++i) {
    if (i > 0) s += i + 1 == kAgentProfileNames.size() ? " or " : ", ";
    s += kAgentProfileNames[i];
  }
  return s;
}

const AgentConfig& AgentProfiles::profile(std::string_view name) const {
  if (name == "paper") return paper;
  if (name == "tuned") return tuned;
  if (name == "feedback") return feedback;
  if (name == "gated") return gated;
  throw InputError("unknown agent profile '" + std::string(name) + "' (expected " +
                   agent_profile_names_text() + ")");
}

Config parse_config(std::string_view text, std::string_view name) {
  return parse_config_over(default_config(), text, name, {});
}

namespace {

/// Sets the keys that `text` names in `config`, checking each as its
/// section describes it; no cross-field validation (that runs once, after
/// every layer). `with_lines`: see Reader.
void overlay(Config& config, std::string_view text, std::string_view name,
             std::string_view foreign_section, bool with_lines) {
  toml::table root;
  try {
    root = toml::parse(text, std::string(name));
  } catch (const toml::parse_error& e) {
    throw InputError(with_lines ? fmt::format("{}:{}: invalid TOML: {}", name,
                                              e.source().begin.line, e.description())
                                : fmt::format("{}: invalid TOML value: {}", name, e.description()));
  }
  // An empty file is far more often a failed copy or a wrong path than a
  // wish for every default; configs/paper.toml states the defaults.
  if (root.empty()) {
    throw InputError(fmt::format("{}: empty configuration (no section or key); expected TOML "
                                 "such as configs/paper.toml",
                                 name));
  }
  std::set<std::string> known;
  std::vector<std::string> sections;
  for_each_section([&](std::string_view section, auto) { sections.emplace_back(section); });
  auto where = [&](const toml::node& node) {
    return with_lines ? fmt::format("{}:{}", name, node.source().begin.line) : std::string(name);
  };
  for_each_section([&](std::string_view section, auto describe) {
    known.insert(std::string(section.substr(0, section.find('.'))));
    const toml::node* node = root.at_path(section).node();
    if (node && !node->is_table()) {
      throw InputError(fmt::format("{}: [{}] must be a table", where(*node), section));
    }
    Reader reader(node ? node->as_table() : nullptr, std::string(section), std::string(name),
                  with_lines);
    for (const std::string& child : sections) {
      if (child.size() > section.size() && child.starts_with(section) &&
          child[section.size()] == '.') {
        reader.skip(std::string_view(child).substr(section.size() + 1));
      }
    }
    describe(reader, config);
    reader.finish();
  });
  for (const auto& [k, node] : root) {
    if (!foreign_section.empty() && k.str() == foreign_section) continue;
    if (!known.contains(std::string(k.str()))) {
      throw InputError(fmt::format("{}: unknown section or key '{}'", where(node), k.str()));
    }
  }
}

/// A `--set` value as a TOML value: itself where it is one (numbers,
/// booleans, arrays, quoted strings, nan, inf), else a bare word taken as a
/// string (`--set gaze.source=dataset`).
std::string toml_value(std::string_view value) {
  try {
    const toml::table t = toml::parse("v = " + std::string(value));
    if (t.size() == 1 && t.contains("v")) return std::string(value);
  } catch (const toml::parse_error&) {
  }
  std::ostringstream q;
  q << toml::value<std::string>(std::string(value));
  return q.str();
}

}  // namespace

Config parse_config_over(Config config, std::string_view text, std::string_view name,
                         std::string_view foreign_section) {
  config.source_name = std::string(name);
  overlay(config, text, name, foreign_section, true);
  validate(config);
  return config;
}

Config apply_overrides(Config config, const std::vector<std::string>& overrides) {
  for (const std::string& item : overrides) {
    const std::string name = "--set " + item;
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const std::size_t dot = key.rfind('.');
    const bool bare = key.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_.") == std::string::npos;
    if (eq == std::string::npos || !bare || dot == std::string::npos || dot == 0 ||
        dot + 1 == key.size() || key.starts_with('.') || key.find("..") != std::string::npos) {
      throw InputError(fmt::format("{}: expected section.key=value (e.g. system.users=8)", name));
    }
    const std::string value = item.substr(eq + 1);
    if (value.empty()) throw InputError(fmt::format("{}: {}: expected a value after '='", name, key));
    overlay(config,
            fmt::format("[{}]\n{} = {}\n", key.substr(0, dot), key.substr(dot + 1),
                        toml_value(value)),
            name, {}, false);
  }
  if (!overrides.empty()) {
    config.source_name += " with --set";
    validate(config);
  }
  return config;
}

Config load_config(const std::string& path) { return parse_config(read_file(path), path); }

void validate(const Config& c) {
  const SystemConfig& s = c.system;
  const int listed = static_cast<int>(s.user_positions_m.size());
  if (s.user_placement == UserPlacement::kListed) {
    check(listed >= s.users, c,
          fmt::format("system.user_positions_m has {} entries but system.users = {}: give one "
                      "position per user, or set system.user_placement = \"extend_uniform\" "
                      "to draw the users beyond them",
                      listed, s.users));
  } else {
    check(listed >= 1, c,
          "system.user_positions_m: system.user_placement = \"extend_uniform\" draws from the "
          "listed positions' distances and angles: list at least one");
  }
  // The positions in use (with K > P under extend_uniform, every listed one:
  // they set the drawn range, so the drawn users are off the BS too).
  for (std::size_t k = 0; k < static_cast<std::size_t>(std::min(listed, s.users)); ++k) {
    const double dx = s.user_positions_m[k][0] - s.bs_position_m[0];
    const double dy = s.user_positions_m[k][1] - s.bs_position_m[1];
    check(std::hypot(dx, dy) > 0, c,
          fmt::format("system.user_positions_m[{}] is at the BS position: distance must be > 0", k));
  }
  check(s.resolution_sd_range[0] <= s.resolution_sd_range[1], c,
        "system.resolution_sd_range: expected lo <= hi");
  check(s.resolution_hd_range[0] <= s.resolution_hd_range[1], c,
        "system.resolution_hd_range: expected lo <= hi");
  check(s.tile_bits_th <= s.tile_bits_max, c, "system.tile_bits_th: expected <= tile_bits_max");
  check(c.world.rate_regime_range[0] <= c.world.rate_regime_range[1], c,
        "world.rate_regime_range: expected lo <= hi");
  check(c.world.cpu_regime_range[0] <= c.world.cpu_regime_range[1], c,
        "world.cpu_regime_range: expected lo <= hi");
  check(c.gaze.synthetic_video_duration_s[0] <= c.gaze.synthetic_video_duration_s[1], c,
        "gaze.synthetic_video_duration_s: expected lo <= hi");
  for (const auto& [name, r] : {std::pair{"synthetic_fixation_mean_s", c.gaze.synthetic_fixation_mean_s},
                                 std::pair{"synthetic_explore_prob", c.gaze.synthetic_explore_prob},
                                 std::pair{"synthetic_pursuit_prob", c.gaze.synthetic_pursuit_prob},
                                 std::pair{"synthetic_gaze_spread_deg", c.gaze.synthetic_gaze_spread_deg},
                                 std::pair{"synthetic_head_speed_dps", c.gaze.synthetic_head_speed_dps},
                                 std::pair{"synthetic_head_turn_rate_hz", c.gaze.synthetic_head_turn_rate_hz}}) {
    check(r[0] <= r[1], c, fmt::format("gaze.{}: expected lo <= hi", name));
  }
  for (const std::string_view name : kAgentProfileNames) {
    const AgentConfig& profile = c.agent.profile(name);
    const auto& r = profile.learner.guided_miss_risk_range;
    check(r[0] <= r[1], c, fmt::format("agent.{}.guided_miss_risk_range: expected lo <= hi", name));
    // The table of legal learner settings (learner_combinations.hpp).
    if (const auto why = detail::illegal_combination(profile, name)) check(false, c, *why);
    // The gate prices dt-opt's plan, and the learner's unexecuted action, at
    // the measured gains: the measured baseline's view.
    check(profile.learner.deployment != Deployment::kGated ||
              profile.learner.reward_baseline == RewardBaseline::kDtOptMeasured,
          c,
          fmt::format("agent.{0}.deployment = \"gated\" needs agent.{0}.reward_baseline = "
                      "\"dt_opt_measured\"",
                      name));
    // A belief of the learner's own is planned on once its plan measured
    // better, on slots that execute dt-opt's plan: behind the gate.
    const LearnerConfig& l = profile.learner;
    check(l.channel_belief == ChannelBelief::kTwin || l.deployment == Deployment::kGated, c,
          fmt::format("agent.{0}.channel_belief = \"{1}\" needs agent.{0}.deployment = "
                      "\"gated\": the learner plans on a belief of its own only once dt-opt's "
                      "plan on it has measured better than on the twin, on the slots that "
                      "execute dt-opt's plan behind the gate (docs/learning.md)",
                      name, config_detail::kChannelBeliefChoices.at(static_cast<int>(l.channel_belief))));
  }
  // Per-user lists: one value for every user, or at least one per user.
  for (const auto& [name, list] : {std::pair{"rician_k_factor_db", &c.world.rician_k_factor_db},
                                   std::pair{"shadowing_std_db", &c.world.shadowing_std_db}}) {
    check(list->size() == 1 || static_cast<int>(list->size()) >= s.users, c,
          fmt::format("world.{} has {} values but system.users = {}: give one value for every "
                      "user, or one per user",
                      name, list->size(), s.users));
  }
  check(c.world.channel != ChannelModel::kTrace || !c.world.channel_trace.empty(), c,
        "world.channel_trace: required when world.channel = \"trace\"");
  check(c.gaze.source != GazeSource::kDataset || !c.gaze.dataset_dir.empty(), c,
        "gaze.dataset_dir: required when gaze.source = \"dataset\"");
  check(c.gaze.source != GazeSource::kCache || !c.gaze.cache_file.empty(), c,
        "gaze.cache_file: required when gaze.source = \"cache\"");
}

std::string to_toml(const Config& config) {
  std::string out = "# dtec configuration, fully resolved\n";
  for_each_section([&](std::string_view section, auto describe) {
    Writer writer(out);
    writer.begin(section);
    describe(writer, config);
  });
  return out;
}

}  // namespace dtec
