// The dtec executable: everything lives in the library; run_cli maps
// exceptions to exit codes.
#include <cstdio>
#include <exception>

#include "dtec/cli/cli.hpp"

int main(int argc, char** argv) {
  try {
    return dtec::cli::run_cli(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dtec: internal error: %s\n", e.what());
    return 1;
  }
}
