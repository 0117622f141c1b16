// `dtec eval --config FILE --slot FILE`: one slot of the model, JSON in and
// out (SPEC section 7). Every field of the input is validated and a bad one
// is named by its JSON path.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "dtec/cli/cli.hpp"
#include "dtec/config/config.hpp"
#include "dtec/model/system.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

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

std::string line_of(const std::string& text, std::size_t byte) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return std::to_string(line);
}

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

int run_eval(const std::string& config_path, const std::string& slot_path) {
  const Config config = load_config(config_path);
  const model::SystemParams params(config.system);
  const SystemConfig& s = config.system;
  const int users = s.users;
  const std::string text = read_file(slot_path);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(fmt::format("{}:{}: invalid JSON: {}", slot_path, line_of(text, e.byte),
                                 e.what()));
  }
  SlotReader in{slot_path, users};
  if (!root.is_object()) in.fail("/", "expected a JSON object");
  const std::set<std::string> known{"tiles",    "resolution",   "bandwidth_hz",  "cpu_hz",
                                    "channel_gain", "rate_bias_bps", "cpu_bias_hz"};
  for (const auto& [key, value] : root.items()) {
    if (!known.contains(key)) in.fail("/" + key, "unknown key");
  }

  std::vector<gaze::TileCounts> tiles(static_cast<std::size_t>(users));
  const json& jt = in.array_of_users(root, "tiles");
  for (int k = 0; k < users; ++k) {
    const std::string path = fmt::format("/tiles/{}", k);
    const std::string expected =
        fmt::format("3 non-negative integers [n1, n2, n3] summing to N = {}", s.tiles());
    if (!jt[k].is_array() || jt[k].size() != 3) in.fail(path, "expected " + expected);
    int sum = 0;
    for (int a = 0; a < 3; ++a) {
      const json& v = jt[k][a];
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > s.tiles()) {
        in.fail(fmt::format("{}/{}", path, a), "expected " + expected + ", got " + v.dump());
      }
      tiles[k][a] = static_cast<std::uint16_t>(v.get<long long>());
      sum += tiles[k][a];
    }
    if (sum != s.tiles()) in.fail(path, fmt::format("expected {}, got sum {}", expected, sum));
  }
  std::vector<std::array<double, 3>> resolution(static_cast<std::size_t>(users));
  const json& jr = in.array_of_users(root, "resolution");
  for (int k = 0; k < users; ++k) {
    const std::string path = fmt::format("/resolution/{}", k);
    if (!jr[k].is_array() || jr[k].size() != 3) in.fail(path, "expected 3 numbers [r1, r2, r3]");
    for (int a = 0; a < 3; ++a) {
      const std::string p = fmt::format("{}/{}", path, a);
      const double r = in.number(jr[k][a], p, "a finite number > 0");
      if (!(r > 0)) in.fail(p, "expected a finite number > 0, got " + jr[k][a].dump());
      resolution[k][a] = r;
    }
  }
  const auto bandwidth = in.numbers(root, "bandwidth_hz", 0, false, "a finite number >= 0 (Hz)");
  const auto cpu = in.numbers(root, "cpu_hz", 0, false, "a finite number >= 0 (Hz)");
  const auto gain = in.numbers(root, "channel_gain", 0, true, "a finite number > 0");
  const auto rate_bias =
      in.numbers(root, "rate_bias_bps", -1e300, false, "a finite number (bit/s)");
  const auto cpu_bias = in.numbers(root, "cpu_bias_hz", -1e300, false, "a finite number (Hz)");
  double b_sum = 0, f_sum = 0;
  for (int k = 0; k < users; ++k) {
    b_sum += bandwidth[k];
    f_sum += cpu[k];
  }
  // Relative slack for decimal round-off in hand-written inputs.
  if (b_sum > s.bandwidth_max_hz * (1 + 1e-9)) {
    in.fail("/bandwidth_hz", fmt::format("sum {} exceeds B_max = {} (system.bandwidth_max_hz)",
                                         b_sum, s.bandwidth_max_hz));
  }
  if (f_sum > s.cpu_max_hz * (1 + 1e-9)) {
    in.fail("/cpu_hz",
            fmt::format("sum {} exceeds f_max = {} (system.cpu_max_hz)", f_sum, s.cpu_max_hz));
  }

  model::SlotOutcome out(users);
  for (int k = 0; k < users; ++k) {
    out.users[k] = model::evaluate_user(params, k, tiles[k], resolution[k], bandwidth[k], cpu[k],
                                        gain[k], rate_bias[k], cpu_bias[k]);
  }
  model::summarise(params, out);
  json result;
  result["users"] = json::array();
  for (const model::UserOutcome& u : out.users) {
    result["users"].push_back({{"rate_bps", u.rate_bps},
                               {"gop_bits", u.gop_bits},
                               {"t_download_s", finite_or_null(u.t_download_s)},
                               {"t_render_s", finite_or_null(u.t_render_s)},
                               {"t_total_s", finite_or_null(u.t_total_s)},
                               {"delivered", u.delivered},
                               {"psnr_db", u.psnr_db},
                               {"qoe", u.qoe}});
  }
  result["qoe_sum"] = out.qoe_sum;
  result["qoe_penalties"] = out.qoe_penalties;
  std::printf("%s\n", result.dump(2).c_str());
  return 0;
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Evaluate one slot of the system model (JSON in, JSON out)");
  auto config = std::make_shared<std::string>();
  auto slot = std::make_shared<std::string>();
  cmd->add_option("--config", *config, "configuration file (TOML)")->required();
  cmd->add_option("--slot", *slot, "slot description (JSON, SPEC section 7)")->required();
  cmd->callback([config, slot] { run_eval(*config, *slot); });
}

}  // namespace dtec::cli
