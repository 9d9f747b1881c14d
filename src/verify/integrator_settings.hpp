#pragma once
// Settings and counters shared by the SUNDIALS integrators of this folder (CVODES for
//   ẏ = f(t, y),  and IDAS for  F(t, y, ẏ) = 0):
// the local error test is  ‖e_i / (rtol·|y_i| + atol)‖_WRMS ≤ 1  (SUNDIALS' weighted RMS norm).
#include <string>

#include "verify/verify_export.hpp"

namespace musco {

struct IntegratorTolerances {
  double relative = 1e-8;   ///< rtol
  double absolute = 1e-10;  ///< atol, same for every state
  long maxSteps = 100000;   ///< per output interval (between two grid times)
  double maxStepSize = 0;   ///< 0: no limit (s)
};

/// Counters as SUNDIALS reports them, summed over every integration they describe.
struct IntegratorStatistics {
  long steps = 0;
  long functionEvaluations = 0;          ///< f (CVODES) or F (IDAS) evaluations, Newton included
  long jacobianEvaluations = 0;          ///< calls of the exact Jacobian
  long finiteDifferenceEvaluations = 0;  ///< f evaluations for difference-quotient Jacobians (0)
  long errorTestFailures = 0;
  long nonlinearIterations = 0;
  long nonlinearConvergenceFailures = 0;

  IntegratorStatistics& operator+=(const IntegratorStatistics& o) {
    steps += o.steps;
    functionEvaluations += o.functionEvaluations;
    jacobianEvaluations += o.jacobianEvaluations;
    finiteDifferenceEvaluations += o.finiteDifferenceEvaluations;
    errorTestFailures += o.errorTestFailures;
    nonlinearIterations += o.nonlinearIterations;
    nonlinearConvergenceFailures += o.nonlinearConvergenceFailures;
    return *this;
  }
};

}  // namespace musco
