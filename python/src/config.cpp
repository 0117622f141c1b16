// dtec.config_hash and the configuration's shape for dtec.client
// (docs/python.md, "The service's Python client"): what `dtec serve`
// compares in the handshake, computed here without linking the serve
// module (and so without gRPC): FNV-1a 64 of to_toml(config), 16 hex
// digits, the text of serve::config_hash (src/serve/protocol.cpp), which
// python/tests/test_client.py checks against a running server.
#include <pybind11/stl.h>

#include <cinttypes>
#include <cstdio>

#include "dtec/util/binary_io.hpp"
#include "env.hpp"

namespace dtec::python {
namespace {

std::string hash_of(const Config& config) {
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, bin::fnv1a64(to_toml(config)));
  return text;
}

}  // namespace

void bind_config(py::module_& m) {
  m.def(
      "_config_hash",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        return hash_of(make_config(path, overrides));
      },
      py::arg("config"), py::arg("overrides"),
      "The configuration's fingerprint as `dtec serve` computes it (Hello.config_hash)");
  m.def(
      "_session_shape",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        const Config c = make_config(path, overrides);
        py::dict d;
        d["config_hash"] = hash_of(c);
        d["users"] = c.system.users;
        d["slots_per_round"] = c.system.slots_per_round;
        d["tiles"] = c.system.tiles();
        d["bandwidth_budget_hz"] = c.system.bandwidth_budget_hz();
        d["cpu_budget_hz"] = c.system.cpu_budget_hz();
        return d;
      },
      py::arg("config"), py::arg("overrides"),
      "What a session's messages must fit: the hash, K, slots_per_round, N and the budgets");
}

}  // namespace dtec::python
