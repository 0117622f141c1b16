#include "dtec/cli/cli.hpp"
namespace dtec::cli {
void add_eval_command(CLI::App&) {}
void add_simulate_commands(CLI::App&) {}
void add_gaze_commands(CLI::App&) {}
}  // namespace dtec::cli
