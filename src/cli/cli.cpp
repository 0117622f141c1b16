#include "dtec/cli/cli.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <charconv>
#include <cstdio>
#include <exception>
#include <limits>

#include "dtec/nn/kernels.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/version.hpp"

namespace dtec::cli {

std::uint64_t parse_seed(const std::string& text, std::string_view flag) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw InputError(fmt::format("{}: expected an integer in [0, {}], got \"{}\"", flag,
                                 std::numeric_limits<std::uint64_t>::max(), text));
  }
  return v;
}

CLI::Validator non_empty(const char* type) {
  return CLI::Validator(
      [type](std::string& s) {
        return s.empty() ? fmt::format("expected a {}, got an empty string", type) : std::string();
      },
      type);
}

void add_set_option(CLI::App* cmd, std::vector<std::string>& sets) {
  cmd->add_option("--set", sets,
                  "override a configuration key, checked like the same key in the file, e.g. "
                  "--set system.users=8 (repeatable; the resolved config.toml shows the result)")
      ->type_name("SECTION.KEY=VALUE")
      ->allow_extra_args(false);
}

void add_progress_option(CLI::App* cmd, double& seconds) {
  cmd->add_option("--progress-every", seconds,
                  "seconds between progress lines when stderr is not a terminal (0: none)")
      ->check(CLI::Range(0.0, 86400.0));
}

namespace {

/// CLI11 says only "A subcommand is required" for `dtec frobnicate` or a
/// bare `dtec gaze`; this names the word it did not know and the choices.
std::string missing_command_message(CLI::App& app, int argc, char** argv) {
  CLI::App* cur = &app;
  std::string path = "dtec";
  std::string unknown;
  for (int i = 1; i < argc; ++i) {
    const std::string token = argv[i];
    if (token.starts_with("-")) continue;  // global flags such as -q
    const auto found = cur->get_subcommands(
        [&](const CLI::App* sub) { return sub->get_name() == token; });
    if (found.empty()) {
      unknown = token;
      break;
    }
    cur = found.front();
    path += " " + token;
  }
  std::string choices;
  for (const CLI::App* sub : cur->get_subcommands([](const CLI::App*) { return true; })) {
    choices += (choices.empty() ? "" : ", ") + sub->get_name();
  }
  return unknown.empty()
             ? fmt::format("'{}' needs a command: one of {}", path, choices)
             : fmt::format("unknown command '{}' for '{}'; expected one of {}", unknown, path,
                           choices);
}

}  // namespace

int run_cli(int argc, char** argv, std::span<const CommandGroup> extra) {
  // The product kernels are chosen once, here (cpuid, or DTEC_KERNELS): a
  // forced path the CPU lacks is bad input, before anything runs.
  try {
    nn::init_kernel_path_from_environment();
  } catch (const nn::KernelPathError& e) {
    std::fprintf(stderr, "dtec: %s\n", e.what());
    return kExitBadInput;
  }
  // Logs go to stderr so that stdout carries only results (JSON, summaries).
  spdlog::set_default_logger(spdlog::stderr_color_mt("dtec"));
  spdlog::set_pattern("[%H:%M:%S] %v");
  CLI::App app{"dtec: digital-twin-empowered edge computing for immersive VR (FPER-CDDPG)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("dtec ") + kDtecVersion);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "log warnings and errors only (progress included)");
  app.fallthrough();  // `dtec run ... --quiet` as well as `dtec -q run ...`
  app.parse_complete_callback([&quiet] {
    spdlog::set_level(quiet ? spdlog::level::warn : spdlog::level::info);
  });
  add_eval_command(app);
  add_simulate_commands(app);
  add_gaze_commands(app);
  add_reproduce_commands(app);
  add_bench_command(app);
  add_channel_commands(app);
  for (const CommandGroup add : extra) add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RequiredError& e) {
    const std::string what = e.what();
    std::fprintf(stderr, "dtec: %s\n",
                 what.find("subcommand") != std::string::npos
                     ? missing_command_message(app, argc, argv).c_str()
                     : what.c_str());
    return kExitBadInput;
  } catch (const CLI::ParseError& e) {
    // Includes errors thrown by the command callbacks as CLI::RuntimeError.
    if (e.get_exit_code() == kExitOk) return kExitOk;
    std::fprintf(stderr, "dtec: %s\n", e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    std::fprintf(stderr, "dtec: %s\n", e.what());
    return kExitBadInput;
  } catch (const RunFailure& e) {
    std::fprintf(stderr, "dtec: %s\n", e.what());
    return kExitRunFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dtec: internal error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitOk;
}

}  // namespace dtec::cli
