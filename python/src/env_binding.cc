// One environment for Python: reset and step on float32 NumPy arrays, the GIL released while the
// simulation runs.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "core/episode_seed.h"
#include "envs/registry.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace aerl::python {
namespace {

/// An Env and its sizes; each observation goes into a new array that the env writes directly.
class PyEnv {
 public:
  explicit PyEnv(const std::string& id) : env_(make_env(id)) {}

  [[nodiscard]] const EnvSpec& spec() const { return env_->spec(); }

  py::array_t<float> reset(std::uint64_t seed) {
    py::array_t<float> obs =
        new_array<float>({static_cast<py::ssize_t>(spec().observation_space.size())});
    const std::span<float> out(obs.mutable_data(), static_cast<std::size_t>(obs.size()));
    {
      py::gil_scoped_release release;
      env_->reset(seed, out);
    }
    return obs;
  }

  py::tuple step(const FloatArray& action) {
    if (action.ndim() != 1) {
      throw std::invalid_argument(spec().id + ": action has shape " + shape_string(action) +
                                  ", expected (" + std::to_string(spec().action_space.size()) +
                                  ",) in " + spec().action_space.describe());
    }
    py::array_t<float> obs =
        new_array<float>({static_cast<py::ssize_t>(spec().observation_space.size())});
    const std::span<const float> in(action.data(), static_cast<std::size_t>(action.size()));
    const std::span<float> out(obs.mutable_data(), static_cast<std::size_t>(obs.size()));
    StepResult r;
    {
      py::gil_scoped_release release;
      r = env_->step(in, out);
    }
    return py::make_tuple(std::move(obs), r.reward, r.terminated, r.truncated,
                          r.truncated ? to_string(r.truncation) : "");
  }

 private:
  std::unique_ptr<Env> env_;
};

}  // namespace

void bind_env(py::module_& m) {
  py::class_<PyEnv>(m, "Env", "One environment of the suite (not thread-safe).")
      .def(py::init<const std::string&>(), py::arg("id"),
           "A fresh instance of environment `id`; ValueError naming the known ids for an unknown "
           "one.")
      .def_property_readonly(
          "spec", [](const PyEnv& e) { return spec_dict(e.spec()); },
          "The environment's spec (a dict).")
      .def("reset", &PyEnv::reset, py::arg("seed"),
           "Starts an episode from `seed`; returns the first observation (float32 array).")
      .def("step", &PyEnv::step, py::arg("action"),
           "Applies `action` (converted to float32); returns (observation, reward, terminated, "
           "truncated, truncation cause or ''). ValueError for a wrong shape or a NaN or infinite "
           "element, RuntimeError when no episode is running.");
  m.def("next_episode_seed", &next_episode_seed, py::arg("seed"),
        "The seed of the episode after one seeded `seed` where none is given (unrelated for "
        "nearby seeds, so that envs seeded s and s + 1 do not replay each other's episodes).");
}

}  // namespace aerl::python
