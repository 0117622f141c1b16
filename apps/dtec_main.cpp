// The dtec executable: everything lives in the library; run_cli maps
// exceptions to exit codes.
#include <cstdio>
#include <exception>

#include "dtec/cli/cli.hpp"
#include "dtec/serve/commands.hpp"

int main(int argc, char** argv) {
  try {
    const dtec::cli::CommandGroup extra[] = {dtec::serve::add_serve_commands};
    return dtec::cli::run_cli(argc, argv, extra);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dtec: internal error: %s\n", e.what());
    return 1;
  }
}
