#include "dtec/reproduce/departures.hpp"

#include <fmt/format.h>

#include <map>
#include <string_view>
#include <utility>

#include "dtec/config/config.hpp"

namespace dtec::reproduce {
namespace {

struct Entry {
  std::string value, description;
};
/// "section.key" → value and description, read back from to_toml's text
/// (one `key = value  # description` line per key): every key, by the
/// configuration's own description table, so a new key is compared too.
using Flat = std::map<std::string, Entry>;

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

Flat flatten(const Config& c) {
  Flat out;
  const std::string text = to_toml(c);
  std::string section;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + at, end - at);
    at = end + 1;
    if (line.starts_with('[')) {
      section = std::string(line.substr(1, line.find(']') - 1));
      continue;
    }
    const std::size_t eq = line.find('=');
    if (line.starts_with('#') || eq == std::string_view::npos) continue;
    // The comment starts at the first '#' outside a string.
    std::size_t hash = std::string_view::npos;
    bool quoted = false;
    for (std::size_t i = eq; i < line.size(); ++i) {
      if (line[i] == '"') quoted = !quoted;
      if (line[i] == '#' && !quoted) {
        hash = i;
        break;
      }
    }
    const std::string value = trim(line.substr(eq + 1, hash == std::string_view::npos
                                                           ? std::string_view::npos
                                                           : hash - eq - 1));
    const std::string description =
        hash == std::string_view::npos ? "" : trim(line.substr(hash + 1));
    out[section + "." + trim(line.substr(0, eq))] = {value, description};
  }
  return out;
}

/// Decisions where the paper gives no value (or an ambiguous one), listed
/// whatever their value: a reader compares them with the paper first.
struct OpenDecision {
  const char* key;
  const char* paper;
};
constexpr OpenDecision kOpenDecisions[] = {
    {"system.noise_mode", "σ² = −174 dBm, printed without saying whether total or per Hz"},
    {"system.render_workload_scale", "no calibration κ of eq. 7's workload"},
    {"system.hfqoe_horizon", "not stated (the slots hfQoE is taken over)"},
    {"gaze.source", "Xu et al.'s gaze data set"},
    {"world.rate_bias_mean", "physical world drifts; how is not stated"},
    {"world.cpu_bias_mean", "physical world drifts; how is not stated"},
    {"twin.bias_estimator", "Algorithm 1: the DTs are updated once a round"},
    {"twin.attention_prediction", "not stated (the DT knows the users' tiles)"},
};

/// A Markdown table cell: the descriptions list choices as "a | b".
std::string cell(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

/// A TOML value as the table shows it: strings without their quotes.
std::string shown(const std::string& v) {
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') return v.substr(1, v.size() - 2);
  return v;
}

}  // namespace

std::vector<Departure> profile_departures(const Profile& p) {
  std::vector<Departure> out;
  const Flat ours = flatten(p.config);
  const Flat paper = flatten(default_config());
  // The learners' settings against Table II's (profile `paper` as printed).
  if (p.agent_profile != "paper") {
    const std::string mine = "agent." + p.agent_profile + ".";
    for (const auto& [key, e] : ours) {
      if (!key.starts_with(mine)) continue;
      const auto ref = paper.find("agent.paper." + key.substr(mine.size()));
      if (ref == paper.end() || ref->second.value != e.value) {
        out.push_back({key, e.description, ref == paper.end() ? "—" : ref->second.value, e.value});
      }
    }
  }
  // The profile's (and --set's) overrides of the paper's configuration,
  // except the agent profiles, compared above.
  for (const auto& [key, e] : ours) {
    if (key.starts_with("agent.")) continue;
    const auto ref = paper.find(key);
    if (ref == paper.end() || ref->second.value != e.value) {
      out.push_back({key, e.description, ref == paper.end() ? "—" : ref->second.value, e.value});
    }
  }
  for (const OpenDecision& d : kOpenDecisions) {
    const auto it = ours.find(d.key);
    if (it == ours.end()) continue;
    bool listed = false;
    for (const Departure& x : out) listed = listed || x.key == d.key;
    if (!listed) out.push_back({d.key, it->second.description, d.paper, it->second.value});
  }
  return out;
}

std::string departures_markdown(const Profile& p) {
  std::string md = fmt::format(
      "### How this run departs from the paper\n\nAgent profile `{}`{}; the table lists every "
      "key whose value is not the paper's, then the decisions where the paper gives no value "
      "(docs/model.md and docs/learning.md say why each was taken).\n\n"
      "| key | what | the paper | this report |\n|---|---|---|---|\n",
      p.agent_profile,
      p.agent_profile == "paper" ? " (the paper's Table II as printed)"
                                 : ", compared key by key with profile `paper` (Table II)");
  for (const Departure& d : profile_departures(p)) {
    md += fmt::format("| `{}` | {} | {} | `{}` |\n", d.key, cell(d.what), cell(shown(d.paper)),
                      cell(shown(d.ours)));
  }
  return md + "\n";
}

}  // namespace dtec::reproduce
