#pragma once
/// `dtec serve` and `dtec headsets` (docs/serve.md), registered by the
/// executable: the CLI module does not depend on the service.
#include <CLI/CLI.hpp>

namespace dtec::serve {

void add_serve_commands(CLI::App& app);

}  // namespace dtec::serve
