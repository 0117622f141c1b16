#include "dtec/registry/registry.hpp"

#include <stdexcept>

#include "dtec/util/error.hpp"

namespace dtec::registry {
namespace {

using policy::PolicyInfo;

/// The rules every row obeys, whatever made it; `table` holds the rows before it.
void check_row(const Registry& table, const PolicyInfo& row) {
  auto bad = [&](const std::string& why) {
    throw std::logic_error("registry row '" + row.name + "': " + why);
  };
  if (row.name.empty()) bad("empty name");
  for (char c : row.name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) {
      bad("a name is of [a-z0-9-] (it names run directories)");
    }
  }
  if (table.find(row.name)) bad("the name is taken");
  if (row.display_name.empty()) bad("no display name");
  if (!row.make == !row.make_with_truth) bad("not exactly one factory (make or make_with_truth)");
  if (!row.round_cost) bad("no round cost");
  if (row.learns() && !row.replay) bad("a learner without a replay");
}

}  // namespace

Registry::Registry(std::vector<PolicyInfo> rows) {
  rows_.reserve(rows.size());
  for (PolicyInfo& row : rows) {
    check_row(*this, row);
    names_ += (names_.empty() ? "" : ", ") + row.name;
    rows_.push_back(std::move(row));
  }
}

const PolicyInfo* Registry::find(std::string_view name) const {
  for (const PolicyInfo& row : rows_) {
    if (row.name == name) return &row;
  }
  return nullptr;
}

const PolicyInfo& Registry::at(std::string_view name) const {
  if (const PolicyInfo* row = find(name)) return *row;
  // The CLI's flag: the episode builder says the same with the caller's names.
  throw InputError("--algorithm: " + unknown(name));
}

std::string Registry::unknown(std::string_view name) const {
  return "unknown algorithm '" + std::string(name) + "' (expected one of: " + names_ + ")";
}

Registry Registry::with(PolicyInfo row) const {
  std::vector<PolicyInfo> rows = rows_;
  rows.push_back(std::move(row));
  return Registry(std::move(rows));
}

}  // namespace dtec::registry
