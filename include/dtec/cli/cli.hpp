#pragma once
/// The `dtec` command line. apps/dtec_main.cpp calls run_cli; it is the only
/// place that turns exceptions into exit codes (0 ok, 2 bad input, 3 run
/// failed, 1 bug).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dtec::cli {

/// Registers a group of subcommands (as the add_*_command functions below).
using CommandGroup = void (*)(CLI::App& app);

/// Parses argv, runs the chosen command, returns the process exit code.
/// `extra`: command groups of modules the CLI does not depend on (the
/// executable adds `dtec serve` and `dtec headsets` from the serve module).
int run_cli(int argc, char** argv, std::span<const CommandGroup> extra = {});

/// A seed argument: a decimal integer in [0, 2^64), strictly (CLI11 would
/// clamp an overflowing value to the largest one without a word).
/// InputError naming `flag` otherwise.
std::uint64_t parse_seed(const std::string& text, std::string_view flag);

/// Validator for arguments that take a value (paths, seeds): "" is refused,
/// since it would otherwise select a default silently. `type` is shown in
/// the help.
CLI::Validator non_empty(const char* type = "PATH");

/// `--set section.key=value`, repeatable, one override per flag (see
/// dtec::apply_overrides), shared by `run` and `reproduce`.
void add_set_option(CLI::App* cmd, std::vector<std::string>& sets);

/// `--progress-every SECONDS`: the interval of progress log lines when
/// stderr is not a terminal (default 30; 0: none).
void add_progress_option(CLI::App* cmd, double& seconds);

/// Each command group registers its subcommands; the callback it sets runs
/// after parsing succeeded.
void add_eval_command(CLI::App& app);
void add_simulate_commands(CLI::App& app);
void add_gaze_commands(CLI::App& app);
void add_reproduce_commands(CLI::App& app);
void add_bench_command(CLI::App& app);
/// `dtec channel generate`: runs dtec-channel-ns3 (built next to dtec).
void add_channel_commands(CLI::App& app);

}  // namespace dtec::cli
