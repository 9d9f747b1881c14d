#pragma once
// The pieces of the _musco extension module (python/musco wraps them in Python): each bind*()
// adds one group of functions and classes. Only this folder includes pybind11.
#include <pybind11/pybind11.h>

namespace musco::python {

void bindErrors(pybind11::module_& m);
void bindTables(pybind11::module_& m);
void bindModel(pybind11::module_& m);
void bindInverse(pybind11::module_& m);
void bindVerify(pybind11::module_& m);
void bindAnalysis(pybind11::module_& m);
void bindStaticOptimization(pybind11::module_& m);
void bindSolve(pybind11::module_& m);
void bindTrack(pybind11::module_& m);
void bindCalibrate(pybind11::module_& m);

}  // namespace musco::python
