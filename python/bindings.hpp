// The parts of the Python module, one per file: the scene, the continuum side, the runs.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "core/error.hpp"

namespace granflux::python {

namespace py = pybind11;

// A KeyboardInterrupt raised inside a Python callable that the C++ side called (a PythonClosure):
// it ends the computation as an input error would and reaches Python again as KeyboardInterrupt.
struct PythonInterrupt : InputError {
  using InputError::InputError;
};

void bind_scene(py::module_& m);
void bind_continuum(py::module_& m);
void bind_runs(py::module_& m);

inline py::array_t<double> to_numpy(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace granflux::python
