// Environment specs and the registry's id list, as Python dicts.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "envs/registry.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace aerl::python {
namespace {

py::array_t<float> to_array(const std::vector<float>& values) {
  py::array_t<float> a = new_array<float>({static_cast<py::ssize_t>(values.size())});
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

}  // namespace

py::dict spec_dict(const EnvSpec& spec) {
  py::dict d;
  d["id"] = spec.id;
  d["engine"] = spec.engine;
  d["observation_low"] = to_array(spec.observation_space.low);
  d["observation_high"] = to_array(spec.observation_space.high);
  d["action_low"] = to_array(spec.action_space.low);
  d["action_high"] = to_array(spec.action_space.high);
  d["max_episode_steps"] = spec.max_episode_steps;
  d["reward_threshold"] =
      spec.reward_threshold ? py::object(py::float_(*spec.reward_threshold)) : py::none();
  d["out_of_box_actions"] = spec.out_of_box_actions;
  return d;
}

void bind_registry(py::module_& m) {
  m.def(
      "env_specs",
      [] {
        py::list specs;
        for (const EnvEntry& entry : env_entries()) specs.append(spec_dict(*entry.spec()));
        return specs;
      },
      "Every registered environment's spec (a dict), in the order `aerl envs` lists them.");
}

}  // namespace aerl::python
