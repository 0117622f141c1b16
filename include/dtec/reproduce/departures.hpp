#pragma once
/// Every way a reproduction's configuration departs from the paper as
/// printed, in one table for the report's header: the learners' settings
/// against profile `paper` (Table II), the profile's overrides of the base
/// configuration, and the decisions where the paper is silent.
#include <string>
#include <vector>

#include "dtec/reproduce/profile.hpp"

namespace dtec::reproduce {

struct Departure {
  std::string key;    ///< "agent.tuned.gamma", "system.noise_mode"
  std::string what;   ///< the key's description
  std::string paper;  ///< the paper's value, or what it says
  std::string ours;   ///< this reproduction's value
};

/// The departures of a profile's configuration, in the order above.
std::vector<Departure> profile_departures(const Profile& p);

/// The same as a Markdown section ("How this run departs from the paper").
std::string departures_markdown(const Profile& p);

}  // namespace dtec::reproduce
