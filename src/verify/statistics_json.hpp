#pragma once
// internal, private to libmusco_verify.so's sources: the JSON form of IntegratorStatistics, one
// key per counter, shared by the verify report and the forward-simulation report so both name
// SUNDIALS' counters alike.
#include <nlohmann/json.hpp>

#include "verify/integrator_settings.hpp"

namespace musco::internal {

inline nlohmann::ordered_json statisticsJson(const IntegratorStatistics& s) {
  return nlohmann::ordered_json{{"steps", s.steps},
                                {"function_evaluations", s.functionEvaluations},
                                {"jacobian_evaluations", s.jacobianEvaluations},
                                {"finite_difference_evaluations", s.finiteDifferenceEvaluations},
                                {"error_test_failures", s.errorTestFailures},
                                {"nonlinear_iterations", s.nonlinearIterations},
                                {"nonlinear_convergence_failures", s.nonlinearConvergenceFailures}};
}

}  // namespace musco::internal
