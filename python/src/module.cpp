// _musco: the compiled half of the Python package `musco` (python/musco/__init__.py).
#include "bindings.hpp"

PYBIND11_MODULE(_musco, m) {
  m.doc() =
      "musco's C++ library (tables, models, the muscle redundancy problem). Use the package "
      "`musco`, which wraps this module in pandas DataFrames.";
  m.attr("__version__") = MUSCO_VERSION;
  musco::python::bindErrors(m);
  musco::python::bindTables(m);
  musco::python::bindModel(m);
  musco::python::bindInverse(m);
  musco::python::bindVerify(m);
  musco::python::bindAnalysis(m);
  musco::python::bindStaticOptimization(m);
  musco::python::bindSolve(m);
  musco::python::bindTrack(m);
  musco::python::bindCalibrate(m);
}
