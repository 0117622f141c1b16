#pragma once
/// JSON for readers of user files: nlohmann's parser with two differences a
/// reader needs. A syntax error is an InputError "NAME:LINE: invalid JSON:
/// ..." and a key given twice in one object (nlohmann keeps the last one
/// silently) is an InputError "NAME: /KEY: duplicate key".
#include <nlohmann/json.hpp>
#include <string_view>

namespace dtec {

nlohmann::json parse_json_strict(std::string_view text, std::string_view name);

}  // namespace dtec
