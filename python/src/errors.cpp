// musco's C++ exceptions as the Python exceptions of python/musco/errors.py:
//   musco::InputError → musco.InputError(message, file, line, element)
//   musco::Error      → musco.MuscoError(message)
// (musco.SolverError is raised in Python, where the failed solution is at hand.)
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "common/error.hpp"

namespace py = pybind11;

namespace musco::python {

void bindErrors(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const py::object type = py::module_::import("musco.errors").attr("InputError");
      const py::object error = type(e.what(), e.file(), e.line(), e.element());
      PyErr_SetObject(type.ptr(), error.ptr());
    } catch (const Error& e) {
      const py::object type = py::module_::import("musco.errors").attr("MuscoError");
      PyErr_SetObject(type.ptr(), type(e.what()).ptr());
    }
  });
}

}  // namespace musco::python
