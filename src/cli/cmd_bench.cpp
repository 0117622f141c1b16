// `dtec bench [--json]`: the paper's Table IV as measured on this machine,
// the median time of one full behavioural-model update per algorithm at
// K = 4 and of FPER-CDDPG at K = 2, 4, 8, 16, one thread. The timing itself
// is experiment::table_iv_timings (a reproduction report calls it directly).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/cli/cli.hpp"
#include "dtec/config/config.hpp"
#include "dtec/experiment/policy_registry.hpp"
#include "dtec/experiment/table_iv.hpp"
#include "dtec/experiment/update_timing.hpp"
#include "dtec/policy/names.hpp"

namespace dtec::cli {
namespace {

constexpr const char* kDefaultConfig = "configs/paper.toml";

struct BenchArgs {
  std::string config;
  std::string profile = "paper";
  int repetitions = 100;
  bool json = false;
};

void run_bench(const BenchArgs& a) {
  Config config;
  if (!a.config.empty()) {
    config = load_config(a.config);
  } else if (std::filesystem::exists(kDefaultConfig)) {
    config = load_config(kDefaultConfig);
  } else {
    // The built-in defaults are configs/paper.toml's values.
    spdlog::info("bench: {} not found here, using the built-in paper configuration",
                 kDefaultConfig);
    config = default_config();
  }
  experiment::UpdateTimingOptions o;
  o.profile = a.profile;
  o.repetitions = a.repetitions;
  spdlog::info("bench: median of {} updates each, profile {}, one thread", o.repetitions,
               o.profile);
  const nlohmann::json t = experiment::table_iv_timings(config, o);
  // FPER-CDDPG's rows by users ascending (Table IV lists K = 4 first).
  std::vector<int> users;
  for (const experiment::TableIvRow& row : experiment::kTableIv) {
    if (std::string_view(row.algorithm) == policy::kFperCddpg) users.push_back(row.users);
  }
  std::sort(users.begin(), users.end());
  if (a.json) {
    // Table IV's order (nlohmann::json sorts keys): the two objects first,
    // users ascending, then the settings.
    nlohmann::ordered_json out;
    out["update_ms"] = nlohmann::ordered_json::object();
    for (const experiment::TableIvRow& row : experiment::kTableIv) {
      if (row.users == experiment::kTableIvUsers) {
        out["update_ms"][row.algorithm] = t["update_ms"][row.algorithm];
      }
    }
    out["fper_cddpg_update_ms_by_users"] = nlohmann::ordered_json::object();
    for (int k : users) {
      const std::string key = std::to_string(k);
      out["fper_cddpg_update_ms_by_users"][key] = t["fper_cddpg_update_ms_by_users"][key];
    }
    for (const auto& [key, value] : t.items()) {
      if (!out.contains(key)) out[key] = nlohmann::ordered_json::parse(value.dump());
    }
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::string line = fmt::format("one update (ms, median), K = {}:", experiment::kTableIvUsers);
  for (const experiment::TableIvRow& row : experiment::kTableIv) {
    if (row.users != experiment::kTableIvUsers) continue;
    line += fmt::format("  {} {:.3f} ", experiment::policy_info(row.algorithm).display_name,
                        experiment::measured_ms(t, row));
  }
  std::printf("%s\n", line.substr(0, line.size() - 1).c_str());
  line = fmt::format("{} by users (ms, median):",
                     experiment::policy_info(policy::kFperCddpg).display_name);
  for (int k : users) {
    line += fmt::format(" K={} {:.3f}  ", k,
                        experiment::measured_ms(t, experiment::table_iv_row(policy::kFperCddpg, k)));
  }
  std::printf("%s\n", line.substr(0, line.size() - 2).c_str());
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand(
      "bench", "Time one behavioural-model update per algorithm (the paper's Table IV)");
  cmd->add_option("--config", args->config,
                  fmt::format("configuration file (TOML; default {})", kDefaultConfig));
  cmd->add_option("--repetitions", args->repetitions,
                  "timed updates per entry; each entry is their median (default 100)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--profile", args->profile, "agent profile: paper | tuned (default paper)")
      ->check(CLI::IsMember({"paper", "tuned"}));
  cmd->add_flag("--json", args->json, "print the table as JSON (machine-readable)");
  cmd->callback([args] { run_bench(*args); });
}

}  // namespace dtec::cli
