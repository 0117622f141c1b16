// dtec.VectorEnv (docs/python.md): N environments stepped in one call on
// preallocated arrays, without the GIL.
#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "env.hpp"

namespace dtec::python {
namespace {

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

}  // namespace

void bind_vector_env(py::module_& m) {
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
}

}  // namespace dtec::python
