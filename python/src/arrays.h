#pragma once
/// @file NumPy arrays at the module's boundary: the accepted input form and shape messages.

#include <pybind11/numpy.h>

#include <string>
#include <vector>

namespace aerl::python {

/// What the module accepts for actions and observations: a C-contiguous float32 array, converted
/// (copied) by pybind11 only when the caller's array is of another type or layout.
using FloatArray = pybind11::array_t<float, pybind11::array::c_style | pybind11::array::forcecast>;

/// A new C-contiguous array of `shape`, its strides given explicitly: pybind11 before 2.12
/// (Debian 12 ships 2.10) derives default strides from the dtype's element size read at NumPy 1's
/// offset in the descriptor struct, which NumPy 2 moved, and would make every stride 0.
template <typename T>
pybind11::array_t<T> new_array(std::vector<pybind11::ssize_t> shape) {
  std::vector<pybind11::ssize_t> strides(shape.size());
  pybind11::ssize_t stride = sizeof(T);
  for (std::size_t d = shape.size(); d-- > 0;) {
    strides[d] = stride;
    stride *= shape[d];
  }
  return pybind11::array_t<T>(std::move(shape), std::move(strides));
}

/// "(2, 3)", "(4,)" or "()": `a`'s shape as NumPy prints it, for error messages.
std::string shape_string(const pybind11::array& a);

}  // namespace aerl::python
