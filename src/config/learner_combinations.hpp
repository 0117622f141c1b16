#pragma once
/// The learner settings that go together: agent.PROFILE's action_space,
/// reward_source, reward_baseline and gamma (docs/learning.md, "Legal
/// combinations"). validate() refuses a profile that no row admits, with a
/// message naming the keys. Every action space takes every reward source
/// (each source prices the executed allocation, whatever produced it); the
/// rows differ in what the baseline needs.
#include <fmt/format.h>

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "dtec/config/agent_config.hpp"

namespace dtec::detail {

/// One row: a baseline, with every action space and reward source.
struct LearnerCombination {
  RewardBaseline baseline;
  const char* baseline_name;  ///< its value in the file
  bool gamma_zero;            ///< only with gamma = 0
};

inline constexpr std::array<LearnerCombination, 3> kLearnerCombinations = {{
    {RewardBaseline::kNone, "none", false},
    // A state-only baseline keeps the greedy action only when the critic
    // learns the one-slot reward; with γ > 0 it would reweight future slots.
    {RewardBaseline::kDtOpt, "dt_opt", true},
    {RewardBaseline::kDtOptMeasured, "dt_opt_measured", true},
}};

/// What is wrong with agent.`name` = `profile`'s learner settings, or
/// nullopt if a row admits them.
inline std::optional<std::string> illegal_combination(const AgentConfig& profile,
                                                      std::string_view name) {
  for (const LearnerCombination& row : kLearnerCombinations) {
    if (row.baseline != profile.learner.reward_baseline) continue;
    if (!row.gamma_zero || profile.ddpg.gamma == 0.0) return std::nullopt;
    return fmt::format("agent.{0}.reward_baseline = \"{1}\" needs agent.{0}.gamma = 0 (agent.{0}: "
                       "action_space = \"{2}\", reward_source = \"{3}\", gamma = {4})",
                       name, row.baseline_name, to_string(profile.learner.action_space),
                       to_string(profile.learner.reward_source), profile.ddpg.gamma);
  }
  return fmt::format("agent.{}.reward_baseline: no legal combination lists it", name);
}

}  // namespace dtec::detail
