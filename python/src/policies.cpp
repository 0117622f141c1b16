// dtec.policy and dtec.run (docs/python.md): the built-in policies on a
// Python Env, Python callables as policies, and runs through start_run.
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <string>

#include "dtec/experiment/episode.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/error.hpp"
#include "env.hpp"

namespace dtec::python {
namespace {

using experiment::kPythonArguments;
using experiment::kPythonPolicyArguments;

/// The names this process's callable runs gave their policies. Each is a
/// row of its own run's table only, so as a string it would be unknown;
/// it is refused with a message that says why. Used with the GIL held
/// (every caller is a call from Python), which serialises it.
std::set<std::string>& callable_names() {
  static std::set<std::string> names;
  return names;
}

/// Refuses the name of a callable's policy. `argument` is the caller's
/// name for the policy; an unknown name is the episode builder's to report.
void refuse_callable_name(const std::string& name, std::string_view argument) {
  if (callable_names().contains(name)) {
    throw InputError(std::string(argument) + ": '" + name +
                     "' is a Python policy (a callable's run): pass the callable "
                     "itself with name=\"" +
                     name + "\"");
  }
}

/// A built-in policy driving a Python Env.
class PyPolicy {
public:
  PyPolicy(const std::string& name, PyEnv& env, const std::string& profile) : env_(env) {
    refuse_callable_name(name, kPythonPolicyArguments.algorithm);
    EnvCore& c = env.core();
    // Built for the data the env holds now: its rounds and current seed.
    const experiment::EpisodeSpec spec{
        name, profile.empty() ? c.config().agent.default_profile : profile, c.rounds(), c.seed()};
    policy_ = experiment::build_episode_policy(registry::builtin(), c.config(), spec,
                                               kPythonPolicyArguments, c.env());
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

/// The factory of a callable's row: the callable is the row's context.
std::unique_ptr<policy::Policy> make_callable(const policy::PolicyInfo& self, const Config&,
                                              const policy::PolicyOptions& o) {
  const auto& fn = *static_cast<const py::object*>(self.context.get());
  return std::make_unique<CallablePolicy>(self.name, fn, o.action_dim);
}
double callable_cost(double users) { return users / 4; }

/// The row of a Python policy called `name`, holding the callable.
policy::PolicyInfo callable_row(const std::string& name, py::object fn) {
  if (registry::builtin().find(name)) {
    throw InputError("name: '" + name +
                     "' is a built-in algorithm; give the Python policy another name");
  }
  if (!std::regex_match(name, std::regex("[a-z0-9-]+"))) {
    throw InputError("name: '" + name + "': expected lower-case letters, digits and '-'");
  }
  policy::PolicyInfo r;
  r.name = name;
  r.display_name = name;
  r.make = &make_callable;
  r.round_cost = &callable_cost;
  // Whichever copy of the row goes last releases the callable, under the GIL.
  r.context = std::shared_ptr<const void>(new py::object(std::move(fn)), [](const void* p) {
    const py::gil_scoped_acquire gil;
    delete static_cast<const py::object*>(p);
  });
  return r;
}

std::string run(const std::string& config_path, py::object policy, int rounds, std::uint64_t seed,
                const std::string& out, const std::vector<std::string>& overrides,
                const std::string& profile, bool force, const std::string& name,
                int checkpoint_every) {
  const bool is_name = py::isinstance<py::str>(policy);
  experiment::RunSpec spec;
  spec.algorithm = is_name ? policy.cast<std::string>() : std::string();
  // Before the configuration is read, as `dtec run` checks its flags: the
  // rounds, then the name (a callable's name is refused saying why, before
  // the built-in table calls it unknown).
  experiment::check_episode_arguments(registry::builtin(), {"", "", rounds, seed},
                                      kPythonArguments);
  if (is_name) {
    refuse_callable_name(spec.algorithm, kPythonArguments.algorithm);
    experiment::check_episode_arguments(registry::builtin(), {spec.algorithm, "", rounds, seed},
                                        kPythonArguments);
  }
  const Config config = make_config(config_path, overrides);
  // A callable's run has a table of its own: the built-in one and its row.
  std::optional<registry::Registry> with_callable;
  if (!is_name) {
    if (name.empty())
      throw InputError(
          "name: a run of a Python callable needs name=\"...\" (its algorithm in run.json)");
    with_callable = registry::builtin().with(callable_row(name, policy));
    callable_names().insert(name);
    spec.algorithm = name;
  }
  spec.profile = profile.empty() ? config.agent.default_profile : profile;
  spec.rounds = rounds;
  spec.seed = seed;
  spec.checkpoint_every = checkpoint_every;
  const std::string dir =
      out.empty() ? "out/" + spec.algorithm + "-seed" + std::to_string(seed) : out;
  if (is_name) {
    // The built-in table is never changed: nothing to lock.
    py::gil_scoped_release release;
    experiment::start_run(registry::builtin(), config, spec, dir, force, false, {},
                          kPythonArguments);
  } else {
    // The callable needs the GIL at every slot: keep it. The run's table,
    // and with it the callable (and what it holds, a network), goes at the
    // end of this call.
    experiment::start_run(*with_callable, config, spec, dir, force, false, {}, kPythonArguments);
  }
  return dir;
}

}  // namespace

void bind_policies(py::module_& m) {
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
  m.def("policy_names", [] { return registry::builtin().names(); });
}

}  // namespace dtec::python
