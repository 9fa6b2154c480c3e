// The Python module granflux._core: the library's objects (scene, steady solution, closures, runs)
// bound with pybind11; python/granflux/__init__.py is the documented face of it.
#include <pybind11/pybind11.h>

#include "core/error.hpp"
#include "granflux/version.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "granflux C++ core (use the granflux package)";
  m.attr("__version__") = granflux::kVersion;
  static py::exception<granflux::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<granflux::ComputeError> no_solution(m, "NoSolution", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const granflux::python::PythonInterrupt&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const granflux::InputError& e) {
      input_error(e.what());
    } catch (const granflux::ComputeError& e) {
      no_solution(e.what());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "granflux: out of memory");
    }
  });
  granflux::python::bind_scene(m);
  granflux::python::bind_continuum(m);
  granflux::python::bind_runs(m);
}
