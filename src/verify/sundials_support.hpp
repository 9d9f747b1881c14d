#pragma once
// internal, private to libmusco_verify.so's sources (includes SUNDIALS; never include it from a
// public header): what the CVODES and IDAS wrappers share.
//   - callbacks return SUNDIALS' convention: 0 success, > 0 recoverable (the integrator retries
//     with a smaller step: values not finite or not computable), < 0 fatal (an exception,
//     whose message is kept for the failure report);
//   - the error handler keeps SUNDIALS' last message instead of printing it to stderr;
//   - one failure sentence: solver, time reached, flag name, message, callback exception;
//   - the objects each owns besides its solver memory (context, vectors, dense matrix and
//     linear solver), and the reading of its counters, whose getters differ only in name.
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Core>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "verify/integrator_settings.hpp"

namespace musco::internal {

/// `body` returns true on success; exceptions are stored in `error` and become fatal.
template <class Body>
int guardedCallback(std::string& error, Body&& body) {
  try {
    return body() ? 0 : 1;
  } catch (const std::exception& e) {
    error = e.what();
    return -1;
  }
}

/// SUNDIALS error handler; `data` is the std::string receiving the message.
inline void keepErrorMessage(int, const char* module, const char* function, char* message,
                             void* data) {
  *static_cast<std::string*>(data) = fmt::format("{}: {}: {}", module, function, message);
}

inline void checkFlag(const char* solver, int flag, const char* call) {
  if (flag < 0) throw Error(fmt::format("{}: {} failed with flag {}", solver, call, flag));
}

/// `flagName` is the malloc'ed string of CVodeGetReturnFlagName / IDAGetReturnFlagName.
inline std::string describeFailure(const char* solver, double reached, char* flagName,
                                   const std::string& message, const std::string& callbackError) {
  std::string out = fmt::format("{} stopped at t = {} with {}{}{}", solver, reached, flagName,
                                message.empty() ? "" : ": " + message,
                                callbackError.empty() ? "" : " (" + callbackError + ")");
  std::free(flagName);
  return out;
}

/// The SUNDIALS objects an integrator owns besides its solver memory: the context, serial
/// vectors, and a dense n×n matrix with SUNDIALS' direct (LU) linear solver (the systems are
/// small and give exact dense Jacobians). The solver memory uses all of them, so its owner
/// frees it before release(); the context goes last, after everything created in it.
class DenseWorkspace {
 public:
  DenseWorkspace() = default;
  DenseWorkspace(const DenseWorkspace&) = delete;
  DenseWorkspace& operator=(const DenseWorkspace&) = delete;
  ~DenseWorkspace() { release(); }

  void release() {
    if (solver_) SUNLinSolFree(solver_);
    if (matrix_) SUNMatDestroy(matrix_);
    for (N_Vector v : vectors_) N_VDestroy(v);
    if (context_) SUNContext_Free(&context_);
    solver_ = nullptr;
    matrix_ = nullptr;
    vectors_.clear();
    context_ = nullptr;
  }
  /// Starts afresh (release()) with a new context; `solver` names the integrator in errors.
  void create(const char* solver) {
    release();
    checkFlag(solver, SUNContext_Create(nullptr, &context_), "SUNContext_Create");
  }
  /// A serial vector holding `values`, owned by the workspace.
  N_Vector newVector(const Eigen::VectorXd& values) {
    const int n = static_cast<int>(values.size());
    N_Vector v = N_VNew_Serial(n, context_);
    vectors_.push_back(v);
    for (int i = 0; i < n; ++i) NV_Ith_S(v, i) = values[i];
    return v;
  }
  /// The dense matrix and linear solver for vectors like `y` (n entries), to be attached with
  /// CVodeSetLinearSolver / IDASetLinearSolver.
  void createDenseSolver(N_Vector y, int n) {
    matrix_ = SUNDenseMatrix(n, n, context_);
    solver_ = SUNLinSol_Dense(y, matrix_, context_);
  }
  SUNContext context() const { return context_; }
  SUNMatrix matrix() const { return matrix_; }
  SUNLinearSolver solver() const { return solver_; }

 private:
  SUNContext context_ = nullptr;
  std::vector<N_Vector> vectors_;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
};

/// One solver's counter getters, in the order of IntegratorStatistics' fields: CVODES and IDAS
/// name them differently (CVodeGetNumRhsEvals / IDAGetNumResEvals, …), with one signature.
struct StatisticsGetters {
  using Getter = int (*)(void*, long*);
  Getter steps, functionEvaluations, jacobianEvaluations, finiteDifferenceEvaluations,
      errorTestFailures, nonlinearIterations, nonlinearConvergenceFailures;
};

/// The counters of solver memory `memory` (all zero when it is null).
inline IntegratorStatistics readStatistics(void* memory, const StatisticsGetters& get) {
  IntegratorStatistics s;
  if (!memory) return s;
  auto read = [memory](StatisticsGetters::Getter getter) {
    long v = 0;
    getter(memory, &v);
    return v;
  };
  s.steps = read(get.steps);
  s.functionEvaluations = read(get.functionEvaluations);
  s.jacobianEvaluations = read(get.jacobianEvaluations);
  s.finiteDifferenceEvaluations = read(get.finiteDifferenceEvaluations);
  s.errorTestFailures = read(get.errorTestFailures);
  s.nonlinearIterations = read(get.nonlinearIterations);
  s.nonlinearConvergenceFailures = read(get.nonlinearConvergenceFailures);
  return s;
}

/// advanceTo's preconditions: initialize() has created the solver memory and `t` lies after
/// the time reached so far.
inline void checkAdvance(const char* solver, const void* memory, double t, double time) {
  if (!memory) throw Error(fmt::format("{}: advanceTo before initialize", solver));
  if (!(t > time)) throw Error(fmt::format("{}: output time {} is not after {}", solver, t, time));
}

}  // namespace musco::internal
