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
#include "dtec/experiment/table_iv.hpp"
#include "dtec/experiment/update_timing.hpp"
#include "dtec/nn/kernels.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/error.hpp"

namespace dtec::cli {
namespace {

constexpr const char* kDefaultConfig = "configs/paper.toml";

struct BenchArgs {
  std::string config;
  std::string profile = "paper";
  int repetitions = 100;
  bool json = false;
  std::string kernels;  ///< forced kernel path ("" = what start-up chose)
  bool floor = false;
};

/// --floor: this core's FMA peak at the kernel path's vector width and the
/// FPER-CDDPG update's floor at K = 4, FLOPs / peak, with the measured
/// update's ratio to it.
nlohmann::ordered_json floor_json(const Config& config, const std::string& profile,
                                  double update_ms) {
  const nn::KernelPath path = nn::kernel_path();
  // Both widths where the CPU has them; the floor takes the path's own (the
  // generic path's: the width the rest of the build was compiled for).
  const bool has512 = nn::cpu_supports(nn::KernelPath::kAvx512);
  const bool has256 = nn::cpu_supports(nn::KernelPath::kAvx2);
  const double peak512 = has512 ? nn::fma_peak_gflops(nn::KernelPath::kAvx512) : 0.0;
  const double peak256 = has256 ? nn::fma_peak_gflops(nn::KernelPath::kAvx2) : 0.0;
  const int bits = nn::vector_bits(path);
  const double peak = bits == 512 ? peak512 : bits == 256 ? peak256 : 0.0;
  const double flops =
      experiment::update_flops(config.agent.profile(profile), experiment::kTableIvUsers);
  nlohmann::ordered_json f;
  f["vector_bits"] = bits;
  f["fma_peak_gflops"] = peak;
  f["peak_gflops_512"] = has512 ? nlohmann::ordered_json(peak512) : nlohmann::ordered_json(nullptr);
  f["peak_gflops_256"] = has256 ? nlohmann::ordered_json(peak256) : nlohmann::ordered_json(nullptr);
  f["update_mflop"] = flops * 1e-6;
  const double floor_ms = peak > 0 ? flops / (peak * 1e9) * 1e3 : 0.0;
  f["floor_ms"] = floor_ms;
  f["fper_cddpg_update_ms"] = update_ms;
  f["ratio_to_floor"] = floor_ms > 0 ? update_ms / floor_ms : 0.0;
  return f;
}

void run_bench(const BenchArgs& a) {
  if (!a.kernels.empty()) {
    try {
      nn::set_kernel_path(std::string_view(a.kernels));
    } catch (const nn::KernelPathError& e) {
      throw InputError(std::string("bench --kernels: ") + e.what());
    }
  }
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
  spdlog::info("bench: product kernels {} ({})", nn::to_string(nn::kernel_path()),
               nn::product_kernels());
  const nlohmann::json t = experiment::table_iv_timings(config, o);
  const double fper4 = experiment::measured_ms(
      t, experiment::table_iv_row(policy::kFperCddpg, experiment::kTableIvUsers));
  nlohmann::ordered_json floor;
  if (a.floor) floor = floor_json(config, a.profile, fper4);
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
    out["kernels"] = std::string(nn::to_string(nn::kernel_path()));
    out["product_kernels"] = std::string(nn::product_kernels());
    if (a.floor) out["floor"] = floor;
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::string line = fmt::format("one update (ms, median), K = {}:", experiment::kTableIvUsers);
  for (const experiment::TableIvRow& row : experiment::kTableIv) {
    if (row.users != experiment::kTableIvUsers) continue;
    line += fmt::format("  {} {:.3f} ", registry::builtin().at(row.algorithm).display_name,
                        experiment::measured_ms(t, row));
  }
  std::printf("%s\n", line.substr(0, line.size() - 1).c_str());
  line = fmt::format("{} by users (ms, median):",
                     registry::builtin().at(policy::kFperCddpg).display_name);
  for (int k : users) {
    line += fmt::format(" K={} {:.3f}  ", k,
                        experiment::measured_ms(t, experiment::table_iv_row(policy::kFperCddpg, k)));
  }
  std::printf("%s\n", line.substr(0, line.size() - 2).c_str());
  std::printf("kernels: %s (%s)\n", std::string(nn::to_string(nn::kernel_path())).c_str(),
              std::string(nn::product_kernels()).c_str());
  if (a.floor) {
    std::printf("floor: FMA peak %.1f GFLOP/s (%d-bit), update %.1f MFLOP, floor %.3f ms; "
                "FPER-CDDPG K=%d %.3f ms = %.2fx the floor\n",
                floor["fma_peak_gflops"].get<double>(), floor["vector_bits"].get<int>(),
                floor["update_mflop"].get<double>(), floor["floor_ms"].get<double>(),
                experiment::kTableIvUsers, fper4, floor["ratio_to_floor"].get<double>());
  }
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
  cmd->add_option("--profile", args->profile, "agent profile: paper | tuned | feedback | gated (default paper)")
      ->check(CLI::IsMember(std::vector<std::string>(kAgentProfileNames.begin(), kAgentProfileNames.end())));
  cmd->add_flag("--json", args->json, "print the table as JSON (machine-readable)");
  cmd->add_option("--kernels", args->kernels,
                  "force the product kernels: avx512 | avx2 | generic (default: the best this "
                  "CPU runs, or DTEC_KERNELS); a path the CPU lacks is refused");
  cmd->add_flag("--floor", args->floor,
                "also measure this core's FP32 FMA peak at the kernels' vector width and print "
                "the FPER-CDDPG update's ratio to the floor FLOPs / peak");
  cmd->callback([args] { run_bench(*args); });
}

}  // namespace dtec::cli
