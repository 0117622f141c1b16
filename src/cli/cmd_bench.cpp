// `dtec bench [--json]`: the paper's Table IV as measured on this machine,
// the median time of one full behavioural-model update per algorithm at
// K = 4 and of FPER-CDDPG at K = 2, 4, 8, 16, one thread. The timing itself
// is experiment::table_iv_timings (a reproduction report calls it directly).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "dtec/cli/cli.hpp"
#include "dtec/config/config.hpp"
#include "dtec/experiment/update_timing.hpp"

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
  if (a.json) {
    // Table IV's order (nlohmann::json sorts keys): the two objects first,
    // users ascending, then the settings.
    nlohmann::ordered_json out;
    out["update_ms"] = nlohmann::ordered_json::object();
    for (const char* k : {"cddpg", "per-cddpg", "fper-cddpg"}) out["update_ms"][k] = t["update_ms"][k];
    out["fper_cddpg_update_ms_by_users"] = nlohmann::ordered_json::object();
    for (const char* k : {"2", "4", "8", "16"}) {
      out["fper_cddpg_update_ms_by_users"][k] = t["fper_cddpg_update_ms_by_users"][k];
    }
    for (const auto& [key, value] : t.items()) {
      if (!out.contains(key)) out[key] = nlohmann::ordered_json::parse(value.dump());
    }
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  const auto& u = t["update_ms"];
  const auto& k = t["fper_cddpg_update_ms_by_users"];
  std::printf("one update (ms, median), K = 4:  CDDPG %.3f   PER-CDDPG %.3f   FPER-CDDPG %.3f\n",
              u["cddpg"].get<double>(), u["per-cddpg"].get<double>(),
              u["fper-cddpg"].get<double>());
  std::printf("FPER-CDDPG by users (ms, median): K=2 %.3f   K=4 %.3f   K=8 %.3f   K=16 %.3f\n",
              k["2"].get<double>(), k["4"].get<double>(), k["8"].get<double>(),
              k["16"].get<double>());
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
