// What the compiled module's files share (python/src/): the NumPy array
// types, the action check, and one environment with its episode (EnvCore),
// which Env, VectorEnv and the policies all step.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/episode.hpp"

namespace dtec::python {

namespace py = pybind11;

using FloatArray = py::array_t<float, py::array::c_style>;
using DoubleArray = py::array_t<double, py::array::c_style>;
using BoolArray = py::array_t<bool, py::array::c_style>;

/// The configuration file with `--set`-style overrides applied in order.
Config make_config(const std::string& path, const std::vector<std::string>& overrides);

/// The action as float32 values of shape `shape`: float32 passes as is (no
/// copy), float64 is rounded to float32 (as an actor's output would be);
/// another dtype or shape raises ValueError naming `what`. Allocates
/// nothing for a float32 array of the right shape.
FloatArray as_action(const py::array& a, std::initializer_list<py::ssize_t> shape,
                     std::string_view what);

FloatArray copy_obs(std::span<const float> s);

/// One environment and its episode (experiment::build_episode without an
/// algorithm: `rounds` DT-update rounds of data, as `dtec run --rounds`
/// builds them). Which seed the next episode gets is the caller's (Env's
/// reset, VectorEnv's autoreset).
class EnvCore {
public:
  EnvCore(Config config, int rounds, std::uint64_t seed);

  /// Positions at slot 0 with streams for `seed`; the attention data
  /// depend on the seed too (the run seed picks the files), so a new seed
  /// rebuilds them (allocates: resets are not the hot path).
  void reset(std::uint64_t seed);

  bool at_end() const { return env_->slot() >= env_->total_slots(); }
  env::StepResult step(std::span<const float> action) {
    check_not_at_end();
    return env_->step(action);
  }
  env::StepResult step_allocation(const model::Allocation& a) {
    check_not_at_end();
    return env_->step_allocation(a);
  }
  env::DtecEnv& env() { return *env_; }
  const Config& config() const { return config_; }
  int rounds() const { return episode_.rounds; }
  std::uint64_t seed() const { return seed_; }
  const std::shared_ptr<const gaze::AttentionTrace>& trace() const { return trace_; }

private:
  void check_not_at_end() const;
  void build(std::uint64_t seed);
  Config config_;
  experiment::EpisodeSpec episode_;  ///< its seed: the one the data were built for
  std::uint64_t seed_ = 0;           ///< the seed of the last reset
  std::shared_ptr<const gaze::AttentionTrace> trace_;
  std::unique_ptr<env::DtecEnv> env_;
};

/// env.step's 5-tuple for a step of `core`.
py::tuple step_tuple(EnvCore& core, const env::StepResult& r);

/// dtec.Env's compiled part (_Env).
class PyEnv {
public:
  PyEnv(const std::string& config, std::uint64_t seed, const std::vector<std::string>& overrides,
        int rounds);
  py::tuple reset(std::optional<std::uint64_t> seed);
  py::tuple step(const py::array& action);
  py::tuple step_allocation(const model::Allocation& alloc);
  FloatArray action_of(const model::Allocation& alloc);
  model::Allocation map_action(const py::array& action);
  /// A bare C++ stepping loop with fixed actions, for the benchmark's
  /// baseline (no Python between steps): seconds per step.
  double time_cpp_steps(int steps, const py::array& action);
  EnvCore& core() { return core_; }

private:
  EnvCore core_;
  bool stepped_ = false;
};

void bind_env(py::module_& m);
void bind_vector_env(py::module_& m);
void bind_policies(py::module_& m);
void bind_config(py::module_& m);

}  // namespace dtec::python
