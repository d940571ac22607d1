// The `aerl._aerl` extension module: the suite's environments, vector env and policies for the
// Python package `aerl` (python/aerl/), which wraps them in Gymnasium's API.

#include <pybind11/pybind11.h>

#include "python/src/bindings.h"

PYBIND11_MODULE(_aerl, m) {
  m.doc() =
      "The AERL suite's C++ environments, vector environment and policies (see the aerl package).";
  aerl::python::bind_registry(m);
  aerl::python::bind_data_dir(m);
  aerl::python::bind_env(m);
  aerl::python::bind_vector_env(m);
  aerl::python::bind_policy(m);
}
