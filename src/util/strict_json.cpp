#include "dtec/util/strict_json.hpp"

#include <fmt/format.h>

#include <set>
#include <string>
#include <vector>

#include "dtec/util/error.hpp"

namespace dtec {
namespace {

std::size_t line_of(std::string_view text, std::size_t byte) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

}  // namespace

nlohmann::json parse_json_strict(std::string_view text, std::string_view name) {
  using nlohmann::json;
  std::vector<std::set<std::string>> open_objects;
  const json::parser_callback_t no_duplicates = [&](int, json::parse_event_t event,
                                                    json& parsed) {
    if (event == json::parse_event_t::object_start) open_objects.emplace_back();
    if (event == json::parse_event_t::object_end) open_objects.pop_back();
    if (event == json::parse_event_t::key &&
        !open_objects.back().insert(parsed.get<std::string>()).second) {
      throw InputError(fmt::format("{}: /{}: duplicate key (each key may appear once)", name,
                                   parsed.get<std::string>()));
    }
    return true;
  };
  try {
    return json::parse(text, no_duplicates);
  } catch (const json::parse_error& e) {
    // e.what() starts with "[json.exception.parse_error.101] ", which says
    // nothing to a user; the rest names line, column and what was expected.
    std::string what = e.what();
    if (const auto end = what.find("] "); what.starts_with("[json.") && end != std::string::npos) {
      what.erase(0, end + 2);
    }
    throw InputError(fmt::format("{}:{}: invalid JSON: {}", name, line_of(text, e.byte), what));
  } catch (const json::out_of_range& e) {
    // A number literal too large for a double (1e999) is reported this way,
    // without a position.
    std::string what = e.what();
    if (const auto end = what.find("] "); what.starts_with("[json.") && end != std::string::npos) {
      what.erase(0, end + 2);
    }
    throw InputError(fmt::format("{}: invalid JSON: {}", name, what));
  }
}

}  // namespace dtec
