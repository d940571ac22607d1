// Policies for Python: a trained checkpoint (or a named policy of `aerl rollout`) as a callable
// from observations to actions in the environment's box.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/checkpoint.h"
#include "envs/policy_factory.h"
#include "envs/registry.h"
#include "experiment/run_dir.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace aerl::python {
namespace {

/// A Policy and the sizes of the environment it acts in.
class PyPolicy {
 public:
  PyPolicy(std::unique_ptr<Policy> policy, std::string env_id, std::size_t obs_size,
           std::size_t act_size)
      : policy_(std::move(policy)),
        env_id_(std::move(env_id)),
        obs_size_(obs_size),
        act_size_(act_size) {}

  [[nodiscard]] const std::string& env_id() const { return env_id_; }

  void reset(std::uint64_t seed) { policy_->reset(seed); }

  py::array_t<float> act(const FloatArray& observations) {
    const auto obs = static_cast<py::ssize_t>(obs_size_), act = static_cast<py::ssize_t>(act_size_);
    const bool batch = observations.ndim() == 2;
    if ((observations.ndim() != 1 && !batch) ||
        observations.shape(observations.ndim() - 1) != obs) {
      throw std::invalid_argument(env_id_ + " policy: observations have shape " +
                                  shape_string(observations) + ", expected (" +
                                  std::to_string(obs) + ",) or (N, " + std::to_string(obs) + ")");
    }
    const py::ssize_t rows = batch ? observations.shape(0) : 1;
    py::array_t<float> actions = batch ? new_array<float>({rows, act}) : new_array<float>({act});
    const float* in = observations.data();
    float* out = actions.mutable_data();
    {
      py::gil_scoped_release release;
      for (py::ssize_t r = 0; r < rows; ++r) {
        policy_->act({in + r * obs, obs_size_}, {out + r * act, act_size_});
      }
    }
    return actions;
  }

 private:
  std::unique_ptr<Policy> policy_;
  std::string env_id_;
  std::size_t obs_size_, act_size_;
};

/// The env a checkpoint records (version 2 and later), else the one of the run directory that
/// holds it.
std::string env_of_checkpoint(const std::string& name) {
  if (name == "zero" || name == "random" || name == "heuristic") {
    throw std::invalid_argument("load_policy('" + name + "'): pass env=ID, the env it acts in");
  }
  if (!std::filesystem::exists(name)) {
    throw std::invalid_argument("load_policy: policy file '" + name + "' not found");
  }
  const std::string recorded = load_checkpoint(name).env_id;
  if (!recorded.empty()) return recorded;
  const std::filesystem::path dir = std::filesystem::path(name).parent_path();
  if (!holds_run(dir.empty() ? "." : dir)) {
    throw std::invalid_argument("load_policy('" + name +
                                "'): a version-1 checkpoint records no env and no run directory "
                                "holds it; pass env=ID");
  }
  return read_run(dir.empty() ? "." : dir).env;
}

PyPolicy load_policy(const std::string& name, const std::string& env_id, bool force) {
  const EnvEntry& entry = find_env(env_id.empty() ? env_of_checkpoint(name) : env_id);
  const auto spec = entry.spec();
  return {make_policy(name, entry, force, "force=True"), entry.id, spec->observation_space.size(),
          spec->action_space.size()};
}

}  // namespace

void bind_policy(py::module_& m) {
  py::class_<PyPolicy>(m, "Policy",
                       "A policy acting in one environment's action box (not thread-safe).")
      .def_property_readonly("env_id", &PyPolicy::env_id, "The environment it acts in.")
      .def("reset", &PyPolicy::reset, py::arg("seed"),
           "Starts an episode (the random policy reseeds from `seed`; heuristics restart their "
           "gait).")
      .def("__call__", &PyPolicy::act, py::arg("observations"),
           "The action (float32, in the env's box) for one observation, or one row per row of a "
           "batch.");
  m.def("load_policy", &load_policy, py::arg("name"), py::arg("env_id"), py::arg("force") = false,
        "A checkpoint file (or 'zero', 'random', 'heuristic') acting in `env_id`; with env_id '' "
        "the env the checkpoint records. `force` uses a checkpoint of another env.");
}

}  // namespace aerl::python
