// core/data_dir's lookup, for the package to point it at the data it ships.

#include <pybind11/pybind11.h>
#include <pybind11/stl/filesystem.h>

#include "core/data_dir.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace aerl::python {

void bind_data_dir(py::module_& m) {
  m.def("data_dir", &data_dir,
        "The data directory (models, presets, policies): $AERL_DATA_DIR when set, else the "
        "default set_default_data_dir() gave, else the build's source tree data/.");
  m.def("set_default_data_dir", &set_default_data_dir, py::arg("path"),
        "Makes `path` the data directory used when $AERL_DATA_DIR is not set.");
}

}  // namespace aerl::python
