#pragma once
/// The policy registry: a table of rows (policy::PolicyInfo), one per
/// algorithm that a run accepts. Everything that depends on the algorithm
/// (building it, its memory, how long its runs take, its name and look in
/// the plots and the report) reads its row in the table the caller hands
/// it. A table is a value: checked when it is made and never changed after,
/// so a test or an extension makes its own with `with` instead of changing
/// one that others read (docs/extending.md).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/policy/policy_info.hpp"

namespace dtec::registry {

class Registry {
public:
  /// The empty table (no algorithm is accepted).
  Registry() = default;
  /// The table of `rows`, in their order (that of messages and help).
  /// std::logic_error if a name is taken or not of [a-z0-9-], or a row has
  /// no display name, not exactly one factory (make or make_with_truth), no
  /// round cost, or trains without a replay.
  explicit Registry(std::vector<policy::PolicyInfo> rows);

  /// The row called `name`, or nullptr.
  const policy::PolicyInfo* find(std::string_view name) const;
  /// The row called `name`; InputError "--algorithm: " + unknown(name)
  /// unless there is one.
  const policy::PolicyInfo& at(std::string_view name) const;
  /// "unknown algorithm 'NAME' (expected one of: ...)": every front end's
  /// complaint, after its own argument's name.
  std::string unknown(std::string_view name) const;
  /// The accepted names, comma-separated, for messages and help.
  const std::string& names() const { return names_; }
  /// Every row, in the table's order.
  std::span<const policy::PolicyInfo> rows() const { return rows_; }

  /// A new table: these rows, then `row` (checked as the constructor checks).
  Registry with(policy::PolicyInfo row) const;

private:
  std::vector<policy::PolicyInfo> rows_;
  std::string names_;
};

/// The built-in algorithms (src/registry/builtin.cpp), in the order of
/// messages and help.
const Registry& builtin();

}  // namespace dtec::registry
