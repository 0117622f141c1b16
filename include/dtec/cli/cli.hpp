#pragma once
/// The `dtec` command line. apps/dtec_main.cpp calls run_cli; it is the only
/// place that turns exceptions into exit codes (0 ok, 2 bad input, 1 bug).
#include <CLI/CLI.hpp>
#include <functional>

namespace dtec::cli {

/// Parses argv, runs the chosen command, returns the process exit code.
int run_cli(int argc, char** argv);

/// Each command group registers its subcommands; the callback it sets runs
/// after parsing succeeded.
void add_eval_command(CLI::App& app);
void add_simulate_commands(CLI::App& app);
void add_gaze_commands(CLI::App& app);
void add_reproduce_commands(CLI::App& app);
void add_bench_command(CLI::App& app);

}  // namespace dtec::cli
