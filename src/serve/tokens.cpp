#include "dtec/serve/tokens.hpp"

#include <fmt/format.h>

#include <sstream>

#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::serve {
namespace {

constexpr std::size_t kMinTokenLength = 16;

/// Equal strings in a time that does not depend on where they differ.
bool same(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

}  // namespace

TokenTable::TokenTable(const std::filesystem::path& path) : path_(path), map_(parse(path)) {}

std::shared_ptr<const TokenTable::Map> TokenTable::parse(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  auto map = std::make_shared<Map>();
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string tenant, token, extra;
    if (!(fields >> tenant)) continue;  // blank or comment
    if (!(fields >> token) || (fields >> extra)) {
      throw InputError(fmt::format("{}:{}: expected two fields, `tenant token`", path.string(),
                                   number));
    }
    if (token.size() < kMinTokenLength) {
      throw InputError(fmt::format("{}:{}: the token of tenant '{}' has {} characters; at least "
                                   "{} are needed",
                                   path.string(), number, tenant, token.size(), kMinTokenLength));
    }
    if (!map->emplace(token, tenant).second) {
      throw InputError(fmt::format("{}:{}: this token is given twice", path.string(), number));
    }
  }
  if (map->empty()) throw InputError(fmt::format("{}: no `tenant token` line", path.string()));
  return map;
}

std::optional<std::string> TokenTable::tenant_of(std::string_view token) const {
  std::shared_ptr<const Map> map;
  {
    std::lock_guard lock(mu_);
    map = map_;
  }
  // The hash lookup finds the candidate; the constant-time compare confirms it.
  const auto it = map->find(std::string(token));
  if (it == map->end() || !same(it->first, token)) return std::nullopt;
  return it->second;
}

void TokenTable::reload() {
  auto fresh = parse(path_);
  std::lock_guard lock(mu_);
  map_ = std::move(fresh);
}

}  // namespace dtec::serve
