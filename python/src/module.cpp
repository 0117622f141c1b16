// The compiled part of the Python package dtec (docs/python.md): the
// module's exceptions and its parts, the environment (env.cpp), its
// vectorised form (vector_env.cpp), the registry's policies and runs
// (policies.cpp), the configuration's hash for dtec.client (config.cpp).
// The pure-Python part (python/dtec/__init__.py) adds the spaces and the
// friendlier signatures. Episodes are built by the library's
// episode builder and every outcome is the library's own code, so results
// are bit-identical to `dtec run`.
#include <pybind11/pybind11.h>

#include <exception>

#include "dtec/nn/kernels.hpp"
#include "dtec/util/error.hpp"
#include "env.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_dtec, m) {
  using namespace dtec;
  // As the dtec binary does: a DTEC_KERNELS that forces no path this CPU
  // runs is refused now (ImportError with its message), not at the first
  // product in the middle of a run.
  nn::init_kernel_path_from_environment();
  m.doc() = "dtec: the digital-twin edge-computing VR simulator (compiled part)";
  // The text the CLI prints after "dtec: " (with the arguments as Python
  // names them); a ValueError to Python.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    }
  });
  py::register_exception<RunFailure>(m, "RunFailure", PyExc_RuntimeError);
  python::bind_env(m);
  python::bind_vector_env(m);
  python::bind_policies(m);
  python::bind_config(m);
}
