// dtec.Env (docs/python.md): one environment stepped from Python, and the
// Allocation type its policies return.
#include "env.hpp"

#include <pybind11/stl.h>

#include <chrono>
#include <cstring>
#include <stdexcept>

#include "dtec/registry/registry.hpp"

namespace dtec::python {
namespace {

/// A shape as NumPy prints it: (16,) or (2, 16).
std::string shape_text(std::span<const py::ssize_t> shape) {
  std::string t = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    t += std::to_string(shape[i]);
    if (shape.size() == 1) t += ",";
    if (i + 1 < shape.size()) t += ", ";
  }
  return t + ")";
}

/// The per-user outcome of one world as NumPy arrays.
void add_users(py::dict& info, const char* prefix, const model::SlotOutcome& o) {
  const auto k = static_cast<py::ssize_t>(o.users.size());
  BoolArray delivered(k);
  DoubleArray latency(k), qoe(k);
  auto d = delivered.mutable_unchecked<1>();
  auto l = latency.mutable_unchecked<1>();
  auto q = qoe.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < k; ++i) {
    d(i) = o.users[i].delivered;
    l(i) = o.users[i].t_total_s;
    q(i) = o.users[i].qoe;
  }
  const std::string p(prefix);
  info[py::str(p + "delivered")] = delivered;
  info[py::str(p + "latency_s")] = latency;
  info[py::str(p + "qoe")] = qoe;
}

py::dict step_info(const env::StepInfo& i, bool episode_end) {
  py::dict info;
  info["slot"] = i.slot;
  info["round"] = i.round;
  info["physical_reward"] = i.physical_reward;
  info["twin_reward"] = i.twin_reward;
  info["physical_hfqoe"] = i.physical_hfqoe;
  info["twin_hfqoe"] = i.twin_hfqoe;
  info["desync_s"] = i.desync_s;
  info["infinite_latencies"] = i.infinite_latencies;
  info["episode_end"] = episode_end;
  add_users(info, "", *i.physical);
  add_users(info, "twin_", *i.twin);
  return info;
}

}  // namespace

Config make_config(const std::string& path, const std::vector<std::string>& overrides) {
  return apply_overrides(load_config(path), overrides);
}

FloatArray as_action(const py::array& a, std::initializer_list<py::ssize_t> shape,
                     std::string_view what) {
  if (a.dtype().kind() != 'f') {
    throw py::value_error(std::string(what) + ": expected a float32 array, got dtype " +
                          std::string(py::str(a.dtype())));
  }
  const std::span<const py::ssize_t> want(shape.begin(), shape.size());
  bool ok = a.ndim() == static_cast<py::ssize_t>(want.size());
  for (std::size_t i = 0; ok && i < want.size(); ++i)
    ok = a.shape(static_cast<py::ssize_t>(i)) == want[i];
  if (!ok) {
    throw py::value_error(
        std::string(what) + ": expected shape " + shape_text(want) + ", got " +
        shape_text(std::span<const py::ssize_t>(a.shape(), static_cast<std::size_t>(a.ndim()))));
  }
  return py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
}

FloatArray copy_obs(std::span<const float> s) {
  FloatArray out(static_cast<py::ssize_t>(s.size()));
  std::memcpy(out.mutable_data(), s.data(), s.size() * sizeof(float));
  return out;
}

EnvCore::EnvCore(Config config, int rounds, std::uint64_t seed) : config_(std::move(config)) {
  episode_.rounds = rounds;
  build(seed);
  env_->reset(seed);
  seed_ = seed;
}

void EnvCore::reset(std::uint64_t seed) {
  if (seed != episode_.seed) build(seed);
  env_->reset(seed);
  seed_ = seed;
}

void EnvCore::check_not_at_end() const {
  if (at_end()) {
    throw std::out_of_range("step: the episode ended at slot " + std::to_string(env_->slot()) +
                            " (" + std::to_string(episode_.rounds) + " rounds of " +
                            std::to_string(config_.system.slots_per_round) +
                            " slots); call reset()");
  }
}

void EnvCore::build(std::uint64_t seed) {
  experiment::EpisodeSpec spec = episode_;
  spec.seed = seed;
  // No algorithm: the environment alone, so no row of the table is read.
  experiment::Episode e =
      experiment::build_episode(registry::builtin(), config_, spec, experiment::kPythonArguments);
  trace_ = std::move(e.trace);
  env_ = std::move(e.env);
  episode_ = spec;
}

py::tuple step_tuple(EnvCore& core, const env::StepResult& r) {
  const bool end = core.at_end();
  return py::make_tuple(copy_obs(r.state), r.reward, r.terminated, r.truncated || end,
                        step_info(*r.info, end));
}

PyEnv::PyEnv(const std::string& config, std::uint64_t seed,
             const std::vector<std::string>& overrides, int rounds)
    : core_(make_config(config, overrides), rounds, seed) {}

py::tuple PyEnv::reset(std::optional<std::uint64_t> seed) {
  // No seed: the next one, so that successive episodes differ while the
  // whole sequence stays fixed by the constructor's seed.
  core_.reset(seed ? *seed : (stepped_ ? core_.seed() + 1 : core_.seed()));
  stepped_ = false;
  py::dict info;
  info["slot"] = 0;
  info["round"] = 0;
  info["seed"] = core_.seed();
  return py::make_tuple(copy_obs(core_.env().observation()), info);
}

py::tuple PyEnv::step(const py::array& action) {
  const auto a = as_action(action, {core_.env().action_dim()}, "step: action");
  stepped_ = true;
  const env::StepResult r = core_.step(std::span<const float>(a.data(), a.size()));
  return step_tuple(core_, r);
}

py::tuple PyEnv::step_allocation(const model::Allocation& alloc) {
  if (alloc.users() != core_.env().params().users()) {
    throw py::value_error("step_allocation: the allocation is for " +
                          std::to_string(alloc.users()) + " users, the environment has " +
                          std::to_string(core_.env().params().users()));
  }
  stepped_ = true;
  return step_tuple(core_, core_.step_allocation(alloc));
}

FloatArray PyEnv::action_of(const model::Allocation& alloc) {
  FloatArray out(core_.env().action_dim());
  core_.env().action_of(alloc, std::span<float>(out.mutable_data(), out.size()));
  return out;
}

model::Allocation PyEnv::map_action(const py::array& action) {
  const auto a = as_action(action, {core_.env().action_dim()}, "map_action: action");
  model::Allocation out(core_.env().params().users());
  core_.env().map_action(std::span<const float>(a.data(), a.size()), out);
  return out;
}

double PyEnv::time_cpp_steps(int steps, const py::array& action) {
  const auto a = as_action(action, {core_.env().action_dim()}, "time_cpp_steps: action");
  std::vector<float> act(a.data(), a.data() + a.size());
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    if (core_.at_end()) core_.reset(core_.seed());
    core_.env().step(act);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / steps;
}

void bind_env(py::module_& m) {
  py::class_<model::Allocation>(
      m, "Allocation", "Resources of one slot: resolution (K, 3), bandwidth_hz (K,), cpu_hz (K,)")
      .def(py::init<int>(), py::arg("users"))
      .def_property(
          "resolution",
          [](const model::Allocation& a) {
            DoubleArray r({a.users(), 3});
            auto v = r.mutable_unchecked<2>();
            for (int k = 0; k < a.users(); ++k)
              for (int l = 0; l < 3; ++l) v(k, l) = a.resolution[k][l];
            return r;
          },
          [](model::Allocation& a, const DoubleArray& r) {
            if (r.ndim() != 2 || r.shape(0) != a.users() || r.shape(1) != 3)
              throw py::value_error("resolution: expected shape (" + std::to_string(a.users()) +
                                    ", 3)");
            auto v = r.unchecked<2>();
            for (int k = 0; k < a.users(); ++k)
              for (int l = 0; l < 3; ++l) a.resolution[k][l] = v(k, l);
          })
      .def_readwrite("bandwidth_hz", &model::Allocation::bandwidth_hz)
      .def_readwrite("cpu_hz", &model::Allocation::cpu_hz)
      .def_property_readonly("users", &model::Allocation::users);

  py::class_<PyEnv>(m, "_Env")
      .def(py::init<const std::string&, std::uint64_t, const std::vector<std::string>&, int>(),
           py::arg("config"), py::arg("seed"), py::arg("overrides"), py::arg("rounds"))
      .def("reset", &PyEnv::reset, py::arg("seed") = py::none())
      .def("step", &PyEnv::step, py::arg("action"))
      .def("step_allocation", &PyEnv::step_allocation, py::arg("allocation"))
      .def("action_of", &PyEnv::action_of, py::arg("allocation"))
      .def("map_action", &PyEnv::map_action, py::arg("action"))
      .def("_time_cpp_steps", &PyEnv::time_cpp_steps, py::arg("steps"), py::arg("action"))
      .def_property_readonly("state_dim", [](PyEnv& e) { return e.core().env().state_dim(); })
      .def_property_readonly("action_dim", [](PyEnv& e) { return e.core().env().action_dim(); })
      .def_property_readonly("users", [](PyEnv& e) { return e.core().env().params().users(); })
      .def_property_readonly("slot", [](PyEnv& e) { return e.core().env().slot(); })
      .def_property_readonly("round", [](PyEnv& e) { return e.core().env().round(); })
      .def_property_readonly("total_slots", [](PyEnv& e) { return e.core().env().total_slots(); })
      .def_property_readonly("rounds", [](PyEnv& e) { return e.core().rounds(); })
      .def_property_readonly("slots_per_round",
                             [](PyEnv& e) { return e.core().config().system.slots_per_round; })
      .def_property_readonly("current_seed", [](PyEnv& e) { return e.core().seed(); })
      .def_property_readonly("config_toml", [](PyEnv& e) { return to_toml(e.core().config()); });
}

}  // namespace dtec::python
