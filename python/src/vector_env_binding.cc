// The vector environment for Python: batched float32 arrays in and out, the GIL released while
// the OpenMP threads step.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "python/src/arrays.h"
#include "python/src/bindings.h"
#include "python/src/vector_env.h"

namespace py = pybind11;

namespace aerl::python {
namespace {

py::array_t<float> observation_array(const VectorEnv& v) {
  return new_array<float>({static_cast<py::ssize_t>(v.num_envs()),
                           static_cast<py::ssize_t>(v.spec().observation_space.size())});
}

template <typename T>
std::span<T> span_of(py::array_t<T>& a) {
  return {a.mutable_data(), static_cast<std::size_t>(a.size())};
}

py::array_t<float> reset(VectorEnv& v, const std::vector<std::uint64_t>& seeds) {
  py::array_t<float> obs = observation_array(v);
  const std::span<float> out = span_of(obs);
  {
    py::gil_scoped_release release;
    v.reset(seeds, out);
  }
  return obs;
}

py::tuple step(VectorEnv& v, const FloatArray& actions) {
  const auto n = static_cast<py::ssize_t>(v.num_envs());
  const auto act = static_cast<py::ssize_t>(v.spec().action_space.size());
  if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != act) {
    throw std::invalid_argument(v.spec().id + ": actions have shape " + shape_string(actions) +
                                ", expected (" + std::to_string(n) + ", " + std::to_string(act) +
                                ") in " + v.spec().action_space.describe());
  }
  py::array_t<float> obs = observation_array(v);
  py::array_t<double> rewards = new_array<double>({n});
  py::array_t<bool> terminated = new_array<bool>({n}), truncated = new_array<bool>({n});
  const std::span<const float> in(actions.data(), static_cast<std::size_t>(actions.size()));
  const std::span<float> obs_out = span_of(obs);
  const std::span<double> rewards_out = span_of(rewards);
  const std::span<bool> terminated_out = span_of(terminated), truncated_out = span_of(truncated);
  {
    py::gil_scoped_release release;
    v.step(in, obs_out, rewards_out, terminated_out, truncated_out);
  }
  return py::make_tuple(std::move(obs), std::move(rewards), std::move(terminated),
                        std::move(truncated));
}

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<VectorEnv>(
      m, "VectorEnv",
      "N instances of one environment stepped in OpenMP threads, with NEXT_STEP autoreset.")
      .def(py::init<std::string_view, int, int>(), py::arg("id"), py::arg("num_envs"),
           py::arg("num_threads"),
           "`num_envs` instances of `id` stepped by up to `num_threads` threads.")
      .def_property_readonly("num_envs", &VectorEnv::num_envs, "Number of sub-environments.")
      .def_property_readonly("num_threads", &VectorEnv::num_threads, "Threads a step uses at most.")
      .def_property_readonly(
          "seeds",
          [](const VectorEnv& v) {
            const std::vector<std::uint64_t> seeds = v.seeds();
            py::list out;
            for (int i = 0; i < v.num_envs(); ++i) {
              out.append(seeds.empty() ? py::object(py::none()) : py::object(py::int_(seeds[i])));
            }
            return out;
          },
          "Each sub-env's current episode seed (None before the first reset).")
      .def_property_readonly(
          "spec", [](const VectorEnv& v) { return spec_dict(v.spec()); },
          "The sub-environments' spec (a dict).")
      .def("reset", &reset, py::arg("seeds"),
           "Resets sub-env i from seeds[i]; returns the observations, shape (num_envs, obs_size).")
      .def("step", &step, py::arg("actions"),
           "Steps every sub-env with its row of `actions` (num_envs, act_size); returns "
           "(observations, rewards, terminated, truncated). A sub-env whose episode ended at the "
           "previous step is reset from next_episode_seed(its seed) instead (its action ignored, "
           "reward 0, no end).");
}

}  // namespace aerl::python
