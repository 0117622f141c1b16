#pragma once
/// The bearer tokens of `dtec serve --tokens FILE`: one `tenant token` pair
/// per line ('#' starts a comment, blank lines are skipped). A tenant may
/// have several tokens (rotation: add the new one, move the clients, remove
/// the old one); a token belongs to one tenant. The table is reloaded on
/// SIGHUP without a restart: lookups see the old table or the new one,
/// never a mix, and a file that does not parse leaves the old one in force.
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace dtec::serve {

class TokenTable {
public:
  /// Reads `path`: InputError naming the file and line for a malformed line
  /// (not two fields, a token shorter than 16 characters, a token given
  /// twice) or an empty table.
  explicit TokenTable(const std::filesystem::path& path);

  /// The tenant whose token `token` is (compared in constant time per
  /// candidate), or nothing.
  std::optional<std::string> tenant_of(std::string_view token) const;

  /// Reads the file again; on an error keeps the current table and rethrows.
  void reload();

  const std::filesystem::path& path() const { return path_; }

private:
  using Map = std::unordered_map<std::string, std::string>;  // token -> tenant
  static std::shared_ptr<const Map> parse(const std::filesystem::path& path);

  std::filesystem::path path_;
  mutable std::mutex mu_;
  std::shared_ptr<const Map> map_;
};

}  // namespace dtec::serve
