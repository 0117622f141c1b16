// The slot JSON reader of `dtec eval` (docs/eval.md). Every field is
// validated and a bad one is named by its JSON path.
#include "dtec/cli/slot_input.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "dtec/model/slot_checks.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/strict_json.hpp"

namespace dtec::cli {
namespace {

using nlohmann::json;

struct SlotReader {
  std::string file;
  int users;

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("{}: {}: {}", file, path, what));
  }

  const json& array_of_users(const json& root, const char* key) const {
    const std::string path = std::string("/") + key;
    if (!root.contains(key)) fail(path, "missing (expected an array of one entry per user)");
    const json& a = root.at(key);
    if (!a.is_array() || static_cast<int>(a.size()) != users) {
      fail(path, fmt::format("expected an array of {} entries (system.users), got {}", users,
                             a.is_array() ? fmt::format("{} entries", a.size()) : a.type_name()));
    }
    return a;
  }

  double number(const json& v, const std::string& path, const char* expected) const {
    if (!v.is_number()) fail(path, fmt::format("expected {}, got {}", expected, v.dump()));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, fmt::format("expected {}, got {}", expected, v.dump()));
    return x;
  }

  std::vector<double> numbers(const json& root, const char* key, double lo, bool lo_open,
                              const char* expected) const {
    const json& a = array_of_users(root, key);
    std::vector<double> out;
    for (int k = 0; k < users; ++k) {
      const std::string path = fmt::format("/{}/{}", key, k);
      const double x = number(a[k], path, expected);
      if (lo_open ? !(x > lo) : !(x >= lo)) {
        fail(path, fmt::format("expected {}, got {}", expected, a[k].dump()));
      }
      out.push_back(x);
    }
    return out;
  }
};

}  // namespace

SlotInput parse_slot(std::string_view text, std::string_view name, const SystemConfig& s) {
  const int users = s.users;
  const json root = parse_json_strict(text, name);
  SlotReader in{std::string(name), users};
  if (!root.is_object()) in.fail("/", "expected a JSON object");
  const std::set<std::string> known{"tiles",    "resolution",   "bandwidth_hz",  "cpu_hz",
                                    "channel_gain", "rate_bias_bps", "cpu_bias_hz"};
  for (const auto& [key, value] : root.items()) {
    if (!known.contains(key)) in.fail("/" + key, "unknown key");
  }

  SlotInput slot{model::SlotConditions(users), model::Allocation(users)};
  model::SlotConditions& c = slot.conditions;
  model::Allocation& alloc = slot.allocation;
  c.bias_unit = model::BiasUnit::kAbsolute;
  const json& jt = in.array_of_users(root, "tiles");
  for (int k = 0; k < users; ++k) {
    const std::string path = fmt::format("/tiles/{}", k);
    const std::string expected = model::tile_counts_expected(s.tiles());
    if (!jt[k].is_array() || jt[k].size() != 3) in.fail(path, "expected " + expected);
    for (int a = 0; a < 3; ++a) {
      const json& v = jt[k][a];
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > s.tiles()) {
        in.fail(fmt::format("{}/{}", path, a), "expected " + expected + ", got " + v.dump());
      }
      c.tiles[k][a] = static_cast<std::uint16_t>(v.get<long long>());
    }
    if (const auto problem = model::tile_counts_problem(c.tiles[k][0], c.tiles[k][1],
                                                        c.tiles[k][2], s.tiles())) {
      in.fail(path, *problem);
    }
  }
  const json& jr = in.array_of_users(root, "resolution");
  for (int k = 0; k < users; ++k) {
    const std::string path = fmt::format("/resolution/{}", k);
    if (!jr[k].is_array() || jr[k].size() != 3) in.fail(path, "expected 3 numbers [r1, r2, r3]");
    for (int a = 0; a < 3; ++a) {
      const std::string p = fmt::format("{}/{}", path, a);
      const double r = in.number(jr[k][a], p, "a finite number > 0");
      if (!(r > 0)) in.fail(p, "expected a finite number > 0, got " + jr[k][a].dump());
      alloc.resolution[k][a] = r;
    }
  }
  alloc.bandwidth_hz = in.numbers(root, "bandwidth_hz", 0, false, "a finite number >= 0 (Hz)");
  alloc.cpu_hz = in.numbers(root, "cpu_hz", 0, false, "a finite number >= 0 (Hz)");
  c.channel_gain = in.numbers(root, "channel_gain", 0, true, "a finite number > 0");
  c.rate_bias = in.numbers(root, "rate_bias_bps", -1e300, false, "a finite number (bit/s)");
  c.cpu_bias = in.numbers(root, "cpu_bias_hz", -1e300, false, "a finite number (Hz)");
  double b_sum = 0, f_sum = 0;
  for (int k = 0; k < users; ++k) {
    b_sum += alloc.bandwidth_hz[k];
    f_sum += alloc.cpu_hz[k];
  }
  if (const auto problem = model::bandwidth_sum_problem(b_sum, s)) in.fail("/bandwidth_hz", *problem);
  if (const auto problem = model::cpu_sum_problem(f_sum, s)) in.fail("/cpu_hz", *problem);
  return slot;
}

SlotInput read_slot(const std::filesystem::path& path, const SystemConfig& system) {
  return parse_slot(read_file(path), path.string(), system);
}

model::SlotOutcome evaluate_slot(const model::SystemParams& params, const SlotInput& slot) {
  model::SlotOutcome out(params.users());
  model::evaluate_slot(params, slot.conditions, slot.allocation, out);
  return out;
}

}  // namespace dtec::cli
