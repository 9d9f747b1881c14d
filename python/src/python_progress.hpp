#pragma once
// The Ipopt iteration callback the solve bindings pass to the library (nlp/ipopt_solver.hpp):
// it runs on the solving thread with the GIL released, takes the GIL back briefly, checks for
// signals (Ctrl-C) and calls the Python callback with a dict of the iteration's figures. An
// exception there stops Ipopt at that iterate and is kept, to be raised by rethrowIfStopped()
// once the solve has returned.
#include <pybind11/pybind11.h>

#include <exception>

#include "nlp/ipopt_solver.hpp"

namespace musco::python {

class PythonProgress {
 public:
  /// `callback`: None or a callable taking one dict.
  explicit PythonProgress(pybind11::object callback) : callback_(std::move(callback)) {}
  /// Valid while this object lives.
  IterationCallback callback();
  /// Call with the GIL held, after the solve.
  void rethrowIfStopped();

 private:
  pybind11::object callback_;
  std::exception_ptr stopped_;
};

}  // namespace musco::python
