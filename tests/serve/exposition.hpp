#pragma once
// Reading samples back out of an exposition text, for the serve tests.
#include <optional>
#include <sstream>
#include <string>

namespace dtec::serve::test {

/// The value of the sample line whose series is exactly `series` (name and
/// labels as written, e.g. `dtec_sessions_refused_total{reason="x"}`), or
/// nothing if no line has it.
inline std::optional<std::string> sample_value(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() > series.size() && line.compare(0, series.size(), series) == 0 &&
        line[series.size()] == ' ')
      return line.substr(series.size() + 1);
  }
  return std::nullopt;
}

/// The same as an unsigned count; -1 if absent.
inline long long sample_count(const std::string& text, const std::string& series) {
  const auto v = sample_value(text, series);
  return v ? std::stoll(*v) : -1;
}

}  // namespace dtec::serve::test
