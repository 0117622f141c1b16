#include "dtec/cli/cli.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>

#include "dtec/util/error.hpp"

namespace dtec::cli {

int run_cli(int argc, char** argv) {
  // Logs go to stderr so that stdout carries only results (JSON, summaries).
  spdlog::set_default_logger(spdlog::stderr_color_mt("dtec"));
  spdlog::set_pattern("[%H:%M:%S] %v");
  CLI::App app{"dtec: digital-twin-empowered edge computing for immersive VR (FPER-CDDPG)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dtec 0.1.0");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "log warnings and errors only");
  app.parse_complete_callback([&quiet] {
    spdlog::set_level(quiet ? spdlog::level::warn : spdlog::level::info);
  });
  add_eval_command(app);
  add_simulate_commands(app);
  add_gaze_commands(app);
  add_reproduce_commands(app);
  add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Includes errors thrown by the command callbacks as CLI::RuntimeError.
    if (e.get_exit_code() == kExitOk) return kExitOk;
    std::fprintf(stderr, "dtec: %s\n", e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    std::fprintf(stderr, "dtec: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dtec: internal error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitOk;
}

}  // namespace dtec::cli
