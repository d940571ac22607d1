#pragma once
/// @file The pieces of the `aerl._aerl` extension module, one function per concept, called by
/// module.cc.

#include <pybind11/pybind11.h>

#include "core/env.h"

namespace aerl::python {

/// `spec` as a Python dict: id, engine, observation_low/high and action_low/high (float32 arrays),
/// max_episode_steps, reward_threshold (None when the task has none), out_of_box_actions.
pybind11::dict spec_dict(const EnvSpec& spec);

/// Adds `env_specs()` (every registered env's spec dict, in `aerl envs` order).
void bind_registry(pybind11::module_& m);
/// Adds `data_dir()` and `set_default_data_dir(path)` (core/data_dir).
void bind_data_dir(pybind11::module_& m);
/// Adds class `Env`: one environment, reset(seed) and step(action) on float32 arrays.
void bind_env(pybind11::module_& m);
/// Adds class `VectorEnv`: N environments stepped in OpenMP threads without the GIL.
void bind_vector_env(pybind11::module_& m);
/// Adds class `Policy` and `load_policy(name, env_id)`.
void bind_policy(pybind11::module_& m);

}  // namespace aerl::python
