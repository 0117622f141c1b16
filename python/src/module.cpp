// The compiled part of the Python package dtec (docs/python.md): the
// environment, its vectorised form, the registry's policies and runs. The
// pure-Python part (python/dtec/__init__.py) adds the spaces and the
// friendlier signatures; everything that decides an outcome is the C++
// library's own code, so results are bit-identical to `dtec run`.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <shared_mutex>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/policy_registry.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/util/error.hpp"

namespace py = pybind11;
using namespace dtec;

namespace {

using FloatArray = py::array_t<float, py::array::c_style>;
using DoubleArray = py::array_t<double, py::array::c_style>;
using BoolArray = py::array_t<bool, py::array::c_style>;

Config make_config(const std::string& path, const std::vector<std::string>& overrides) {
  return apply_overrides(load_config(path), overrides);
}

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

/// The action as float32 values of shape `shape`: float32 passes as is (no
/// copy), float64 is rounded to float32 (as an actor's output would be);
/// another dtype or shape raises ValueError naming `what`. Allocates
/// nothing for a float32 array of the right shape.
py::array_t<float, py::array::c_style> as_action(const py::array& a,
                                                 std::initializer_list<py::ssize_t> shape,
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

/// One environment with its attention data: DtecEnv plus the episode
/// (`rounds` DT-update rounds of data, built as `dtec run --rounds` builds it).
class EnvCore {
public:
  EnvCore(Config config, int rounds, std::uint64_t seed)
      : config_(std::move(config)), rounds_(rounds) {
    if (rounds < 1)
      throw InputError("rounds: expected a positive number of rounds, got " +
                       std::to_string(rounds));
    // As a run's limit (experiment::start_run): slot numbers are ints.
    if (static_cast<long long>(rounds) * config_.system.slots_per_round > 2'000'000'000LL)
      throw InputError("rounds: " + std::to_string(rounds) + " rounds of " +
                       std::to_string(config_.system.slots_per_round) +
                       " slots are too many for one episode (at most 2e9 slots)");
    build(seed);
    env_->reset(seed);
    seed_ = seed;
  }

  /// Positions at slot 0 with streams for `seed`; the attention data
  /// depends on the seed too (the run seed picks the files), so a new seed
  /// rebuilds it (allocates: resets are not the hot path).
  void reset(std::uint64_t seed) {
    if (seed != trace_seed_) build(seed);
    env_->reset(seed);
    seed_ = seed;
  }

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
  int rounds() const { return rounds_; }
  std::uint64_t seed() const { return seed_; }
  const std::shared_ptr<const gaze::AttentionTrace>& trace() const { return trace_; }

private:
  void check_not_at_end() const {
    if (at_end()) {
      throw std::out_of_range("step: the episode ended at slot " + std::to_string(env_->slot()) +
                              " (" + std::to_string(rounds_) + " rounds of " +
                              std::to_string(config_.system.slots_per_round) +
                              " slots); call reset()");
    }
  }
  void build(std::uint64_t seed) {
    trace_ =
        experiment::make_attention_trace(config_, rounds_ * config_.system.slots_per_round, seed);
    env_ = std::make_unique<env::DtecEnv>(config_, trace_);
    trace_seed_ = seed;
  }
  Config config_;
  int rounds_;
  std::uint64_t seed_ = 0, trace_seed_ = 0;
  std::shared_ptr<const gaze::AttentionTrace> trace_;
  std::unique_ptr<env::DtecEnv> env_;
};

FloatArray copy_obs(std::span<const float> s) {
  FloatArray out(static_cast<py::ssize_t>(s.size()));
  std::memcpy(out.mutable_data(), s.data(), s.size() * sizeof(float));
  return out;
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

py::tuple step_tuple(EnvCore& core, const env::StepResult& r) {
  const bool end = core.at_end();
  return py::make_tuple(copy_obs(r.state), r.reward, r.terminated, r.truncated || end,
                        step_info(*r.info, end));
}

/// `env.step` in Python.
class PyEnv {
public:
  PyEnv(const std::string& config, std::uint64_t seed, const std::vector<std::string>& overrides,
        int rounds)
      : core_(make_config(config, overrides), rounds, seed) {}

  py::tuple reset(std::optional<std::uint64_t> seed) {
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

  py::tuple step(const py::array& action) {
    const auto a = as_action(action, {core_.env().action_dim()}, "step: action");
    stepped_ = true;
    const env::StepResult r = core_.step(std::span<const float>(a.data(), a.size()));
    return step_tuple(core_, r);
  }

  py::tuple step_allocation(const model::Allocation& alloc) {
    if (alloc.users() != core_.env().params().users()) {
      throw py::value_error("step_allocation: the allocation is for " +
                            std::to_string(alloc.users()) + " users, the environment has " +
                            std::to_string(core_.env().params().users()));
    }
    stepped_ = true;
    return step_tuple(core_, core_.step_allocation(alloc));
  }

  FloatArray action_of(const model::Allocation& alloc) {
    FloatArray out(core_.env().action_dim());
    core_.env().action_of(alloc, std::span<float>(out.mutable_data(), out.size()));
    return out;
  }
  model::Allocation map_action(const py::array& action) {
    const auto a = as_action(action, {core_.env().action_dim()}, "map_action: action");
    model::Allocation out(core_.env().params().users());
    core_.env().map_action(std::span<const float>(a.data(), a.size()), out);
    return out;
  }

  /// A bare C++ stepping loop with fixed actions, for the benchmark's
  /// baseline (no Python between steps): seconds per step.
  double time_cpp_steps(int steps, const py::array& action) {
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

  EnvCore& core() { return core_; }

private:
  EnvCore core_;
  bool stepped_ = false;
};

/// N environments stepped in one call on preallocated arrays, without the
/// GIL. Autoreset is same-step (docs/python.md): an environment whose
/// episode ends is reset in that step, its last state in final_obs.
class PyVectorEnv {
public:
  PyVectorEnv(int num_envs, const std::string& config, const std::vector<std::uint64_t>& seeds,
              const std::vector<std::string>& overrides, int rounds) {
    if (num_envs < 1)
      throw py::value_error("num_envs: expected a positive number, got " +
                            std::to_string(num_envs));
    if (static_cast<int>(seeds.size()) != num_envs) {
      throw py::value_error("seeds: expected " + std::to_string(num_envs) + " seeds, got " +
                            std::to_string(seeds.size()));
    }
    const Config c = make_config(config, overrides);
    envs_.reserve(num_envs);
    for (int i = 0; i < num_envs; ++i) envs_.emplace_back(c, rounds, seeds[i]);
    const int n = num_envs, s = envs_[0].env().state_dim(), k = c.system.users;
    obs_ = FloatArray({n, s});
    final_obs_ = FloatArray({n, s});
    rewards_ = DoubleArray(n);
    terminated_ = BoolArray(n);
    truncated_ = BoolArray(n);
    episode_end_ = BoolArray(n);
    physical_reward_ = DoubleArray(n);
    twin_reward_ = DoubleArray(n);
    hfqoe_ = DoubleArray(n);
    slot_ = py::array_t<std::int64_t>(n);
    round_ = py::array_t<std::int64_t>(n);
    delivered_ = BoolArray({n, k});
    latency_ = DoubleArray({n, k});
    qoe_ = DoubleArray({n, k});
    info_["physical_reward"] = physical_reward_;
    info_["twin_reward"] = twin_reward_;
    info_["physical_hfqoe"] = hfqoe_;
    info_["slot"] = slot_;
    info_["round"] = round_;
    info_["delivered"] = delivered_;
    info_["latency_s"] = latency_;
    info_["qoe"] = qoe_;
    info_["final_obs"] = final_obs_;
    info_["_final_obs"] = truncated_;
    info_["episode_end"] = episode_end_;
    std::fill_n(terminated_.mutable_data(), n, false);
  }

  py::tuple reset(std::optional<std::vector<std::uint64_t>> seeds) {
    const Busy busy(stepping_);
    const int n = num_envs();
    if (seeds && static_cast<int>(seeds->size()) != n) {
      throw py::value_error("reset: seeds: expected " + std::to_string(n) + " seeds, got " +
                            std::to_string(seeds->size()));
    }
    for (int i = 0; i < n; ++i) {
      EnvCore& e = envs_[i];
      e.reset(seeds ? (*seeds)[i] : e.seed());
      write_obs(obs_, i, e.env().observation());
    }
    py::dict info;
    return py::make_tuple(obs_, info);
  }

  py::tuple step(const py::array& actions) {
    const int n = num_envs();
    const int adim = envs_[0].env().action_dim();
    const auto a = as_action(actions, {n, adim}, "VectorEnv.step: actions");
    const Busy busy(stepping_);
    const float* act = a.data();
    // Raw pointers taken with the GIL held; the loop below touches no
    // Python object.
    float* obs = obs_.mutable_data();
    float* final_obs = final_obs_.mutable_data();
    double* rew = rewards_.mutable_data();
    bool* trunc = truncated_.mutable_data();
    bool* ended = episode_end_.mutable_data();
    double* prew = physical_reward_.mutable_data();
    double* trew = twin_reward_.mutable_data();
    double* hf = hfqoe_.mutable_data();
    std::int64_t* slot = slot_.mutable_data();
    std::int64_t* round = round_.mutable_data();
    bool* del = delivered_.mutable_data();
    double* lat = latency_.mutable_data();
    double* qoe = qoe_.mutable_data();
    const int s = envs_[0].env().state_dim();
    const int k = envs_[0].env().params().users();
    {
      py::gil_scoped_release release;
      for (int i = 0; i < n; ++i) {
        EnvCore& e = envs_[i];
        const env::StepResult r =
            e.step(std::span<const float>(act + static_cast<std::ptrdiff_t>(i) * adim, adim));
        const env::StepInfo& in = *r.info;
        rew[i] = r.reward;
        prew[i] = in.physical_reward;
        trew[i] = in.twin_reward;
        hf[i] = in.physical_hfqoe;
        slot[i] = in.slot;
        round[i] = in.round;
        for (int u = 0; u < k; ++u) {
          const model::UserOutcome& o = in.physical->users[u];
          del[i * k + u] = o.delivered;
          lat[i * k + u] = o.t_total_s;
          qoe[i * k + u] = o.qoe;
        }
        ended[i] = e.at_end();
        trunc[i] = r.truncated || ended[i];
        float* o = obs + static_cast<std::ptrdiff_t>(i) * s;
        std::memcpy(o, r.state.data(), static_cast<std::size_t>(s) * sizeof(float));
        if (trunc[i])
          std::memcpy(final_obs + static_cast<std::ptrdiff_t>(i) * s, o,
                      static_cast<std::size_t>(s) * sizeof(float));
        if (ended[i]) {
          // The next episode: the next seed of this environment's sequence
          // (seed + num_envs, so that no two environments share one).
          e.reset(e.seed() + static_cast<std::uint64_t>(n));
          std::memcpy(o, e.env().observation().data(), static_cast<std::size_t>(s) * sizeof(float));
        }
      }
    }
    return py::make_tuple(obs_, rewards_, terminated_, truncated_, info_);
  }

  int num_envs() const { return static_cast<int>(envs_.size()); }
  EnvCore& core(int i) { return envs_.at(i); }

private:
  static void write_obs(FloatArray& arr, int i, std::span<const float> s) {
    std::memcpy(
        arr.mutable_data() + static_cast<std::ptrdiff_t>(i) * static_cast<std::ptrdiff_t>(s.size()),
        s.data(), s.size() * sizeof(float));
  }
  /// step() runs without the GIL: a second thread calling step() or
  /// reset() on the same VectorEnv meanwhile is refused, not raced.
  class Busy {
  public:
    explicit Busy(bool& flag) : flag_(flag) {
      if (flag_) throw std::runtime_error("VectorEnv: step() is running in another thread");
      flag_ = true;  // set and tested with the GIL held
    }
    ~Busy() { flag_ = false; }
    Busy(const Busy&) = delete;
    Busy& operator=(const Busy&) = delete;

  private:
    bool& flag_;
  };
  bool stepping_ = false;
  std::vector<EnvCore> envs_;
  FloatArray obs_, final_obs_;
  DoubleArray rewards_, physical_reward_, twin_reward_, hfqoe_, latency_, qoe_;
  BoolArray terminated_, truncated_, episode_end_, delivered_;
  py::array_t<std::int64_t> slot_, round_;
  py::dict info_;
};

policy::PolicyOptions policy_options(const Config& config, const std::string& profile,
                                     std::uint64_t seed, int rounds, std::string_view name) {
  const int users = config.system.users;
  return {profile, seed, env::DtecEnv::state_dim_for(users), env::DtecEnv::action_dim_for(users),
          experiment::transitions_stored(name, config, profile, rounds)};
}

std::unique_ptr<policy::Policy> make_callable(const policy::PolicyInfo& self, const Config&,
                                              const policy::PolicyOptions& o);

/// check_policy_name, and no row that a Python callable's run registered:
/// such a row calls the last callable run under its name.
void check_builtin_name(const std::string& name) {
  experiment::check_policy_name(name);
  if (experiment::policy_info(name).make == &make_callable) {
    throw InputError("'" + name +
                     "' is a Python policy (a callable's run): pass the callable "
                     "itself with name=\"" +
                     name + "\"");
  }
}

/// A registry policy driving a Python Env.
class PyPolicy {
public:
  PyPolicy(const std::string& name, PyEnv& env, const std::string& profile_in) : env_(env) {
    check_builtin_name(name);
    EnvCore& c = env.core();
    const std::string profile = profile_in.empty() ? c.config().agent.default_profile : profile_in;
    policy_ = experiment::make_policy(
        name, c.config(), policy_options(c.config(), profile, c.seed(), c.rounds(), name), c.env());
    policy_->prepare(c.config(), c.trace(), c.seed());
    allocation_.resize(c.env().params().users());
  }
  /// The allocation for the environment's current slot.
  model::Allocation decide() {
    policy_->decide(env_.core().env(), allocation_);
    return allocation_;
  }
  /// decide() as an actor output (DtecEnv::action_of: exact on
  /// map_action's image, close elsewhere).
  FloatArray action() { return env_.action_of(decide()); }
  /// One slot through the policy's own step (learners act, store, train).
  py::tuple step() {
    if (env_.core().at_end()) env_.core().step_allocation(allocation_);  // throws the message
    return step_tuple(env_.core(), policy_->step(env_.core().env()));
  }
  std::string name() const { return std::string(policy_->name()); }

private:
  PyEnv& env_;
  std::unique_ptr<policy::Policy> policy_;
  model::Allocation allocation_;
};

/// The registry is not thread-safe (register_policy: "register before runs
/// start"): runs of registry policies, which run without the GIL, hold this
/// shared; registering a Python policy's row holds it exclusively.
std::shared_mutex& registry_mutex() {
  static auto* m = new std::shared_mutex();
  return *m;
}

/// The Python callables behind registry rows registered from Python, by
/// name. Never destroyed: the interpreter may be gone at static destruction.
std::map<std::string, py::object>& callables() {
  static auto* m = new std::map<std::string, py::object>();
  return *m;
}

/// A Python callable as a Policy: callable(obs) -> action, mapped like an
/// actor's output. The run loop and the metrics are the C++ ones.
class CallablePolicy final : public policy::Policy {
public:
  CallablePolicy(std::string name, py::object fn, int action_dim)
      : name_(std::move(name)),
        what_(name_ + ": the policy's action"),
        fn_(std::move(fn)),
        action_dim_(action_dim) {}
  std::string_view name() const override { return name_; }
  void decide(const policy::DecisionContext& context, model::Allocation& out) override {
    py::gil_scoped_acquire gil;
    const py::object result = fn_(copy_obs(context.observation()));
    const py::array arr = py::array::ensure(result);
    if (!arr)
      throw py::value_error(name_ + ": the policy must return an array of " +
                            std::to_string(action_dim_) + " floats");
    const auto a = as_action(arr, {action_dim_}, what_);
    context.map_action(std::span<const float>(a.data(), a.size()), out);
  }

private:
  std::string name_, what_;
  py::object fn_;
  int action_dim_;
};

std::unique_ptr<policy::Policy> make_callable(const policy::PolicyInfo& self, const Config&,
                                              const policy::PolicyOptions& o) {
  return std::make_unique<CallablePolicy>(self.name, callables().at(self.name), o.action_dim);
}
double callable_cost(double users) { return users / 4; }

/// The registry row of a Python policy called `name` (added on first use).
void register_callable(const std::string& name, py::object fn) {
  const policy::PolicyInfo* row = experiment::find_policy(name);
  if (row && row->make != &make_callable) {
    throw InputError("name: '" + name +
                     "' is a built-in algorithm; give the Python policy another name");
  }
  if (!std::regex_match(name, std::regex("[a-z0-9-]+"))) {
    throw InputError("name: '" + name + "': expected lower-case letters, digits and '-'");
  }
  callables()[name] = std::move(fn);
  if (!row) {
    const std::unique_lock lock(registry_mutex());
    policy::PolicyInfo r;
    r.name = name;
    r.display_name = name;
    r.make = &make_callable;
    r.round_cost = &callable_cost;
    experiment::register_policy(std::move(r));
  }
}

std::string run(const std::string& config_path, py::object policy, int rounds, std::uint64_t seed,
                const std::string& out, const std::vector<std::string>& overrides,
                const std::string& profile, bool force, const std::string& name,
                int checkpoint_every) {
  if (rounds < 1) throw InputError("--rounds is required: a positive number of rounds");
  const Config config = make_config(config_path, overrides);
  experiment::RunSpec spec;
  const bool is_name = py::isinstance<py::str>(policy);
  if (is_name) {
    spec.algorithm = policy.cast<std::string>();
    check_builtin_name(spec.algorithm);
  } else {
    if (name.empty())
      throw InputError(
          "name: a run of a Python callable needs name=\"...\" (its algorithm in run.json)");
    register_callable(name, policy);
    spec.algorithm = name;
  }
  spec.profile = profile.empty() ? config.agent.default_profile : profile;
  spec.rounds = rounds;
  spec.seed = seed;
  spec.checkpoint_every = checkpoint_every;
  const std::string dir =
      out.empty() ? "out/" + spec.algorithm + "-seed" + std::to_string(seed) : out;
  if (is_name) {
    py::gil_scoped_release release;
    const std::shared_lock lock(registry_mutex());  // released before the GIL is taken back
    experiment::start_run(config, spec, dir, force, false);
  } else {
    // The callable needs the GIL at every slot: keep it. Afterwards the row
    // keeps its name but not the callable (nor what it holds, a network).
    struct Forget {
      const std::string& name;
      ~Forget() { callables().erase(name); }
    } forget{name};
    experiment::start_run(config, spec, dir, force, false);
  }
  return dir;
}

}  // namespace

PYBIND11_MODULE(_dtec, m) {
  m.doc() = "dtec: the digital-twin edge-computing VR simulator (compiled part)";
  // Same text as the CLI's "dtec: error: ..." line; a ValueError to Python.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    }
  });
  py::register_exception<RunFailure>(m, "RunFailure", PyExc_RuntimeError);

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

  py::class_<PyVectorEnv>(m, "_VectorEnv")
      .def(py::init<int, const std::string&, const std::vector<std::uint64_t>&,
                    const std::vector<std::string>&, int>(),
           py::arg("num_envs"), py::arg("config"), py::arg("seeds"), py::arg("overrides"),
           py::arg("rounds"))
      .def("reset", &PyVectorEnv::reset, py::arg("seeds") = py::none())
      .def("step", &PyVectorEnv::step, py::arg("actions"))
      .def_property_readonly("num_envs", &PyVectorEnv::num_envs)
      .def_property_readonly("state_dim",
                             [](PyVectorEnv& v) { return v.core(0).env().state_dim(); })
      .def_property_readonly("action_dim",
                             [](PyVectorEnv& v) { return v.core(0).env().action_dim(); })
      .def_property_readonly("seeds", [](PyVectorEnv& v) {
        std::vector<std::uint64_t> s;
        for (int i = 0; i < v.num_envs(); ++i) s.push_back(v.core(i).seed());
        return s;
      });

  py::class_<PyPolicy>(m, "_Policy")
      .def(py::init<const std::string&, PyEnv&, const std::string&>(), py::arg("name"),
           py::arg("env"), py::arg("profile"), py::keep_alive<1, 3>())
      .def("__call__", &PyPolicy::decide, "The allocation for the environment's current slot")
      .def("decide", &PyPolicy::decide)
      .def("action", &PyPolicy::action)
      .def("step", &PyPolicy::step)
      .def_property_readonly("name", &PyPolicy::name);

  m.def("_run", &run, py::arg("config"), py::arg("policy"), py::arg("rounds"), py::arg("seed"),
        py::arg("out"), py::arg("overrides"), py::arg("profile"), py::arg("force"), py::arg("name"),
        py::arg("checkpoint_every"));
  m.def("policy_names", [] { return experiment::policy_names(); });
}
