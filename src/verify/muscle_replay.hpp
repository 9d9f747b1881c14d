#pragma once
// Muscle replay under prescribed kinematics (problem.md §3, first item): integrate every
// muscle's activation dynamics and (compliant tendon) tendon dynamics forward from the
// solution's initial state, driven by the solution's excitations, and sample the result at the
// solution's grid times t_k, so it can be compared with the collocation solution point by point.
//
//   CVODES, explicit tendon mode:  ȧ = f_act(e(t), a),  ẋ = g(lMT(t), vMT(t), a, x)
//   IDAS, implicit form:           ȧ − f_act(e(t), a) = 0,  R(lMT(t), vMT(t), a, x, ẋ) = 0
// (x = F̃T; equations and exact Jacobians in muscle_replay_systems.hpp). Initial state:
// a(t0), x(t0) of the solution; a muscle without activation dynamics uses a = e(t), a rigid
// tendon has no x state (its normalized tendon force F_T(a)/Fmax is then computed from a).
// Inputs (grid_interpolation.hpp): e(t) is the transcription's control interpolant (linear per
// interval for trapezoidal, the quadratic through mesh point, midpoint, mesh point for
// Hermite–Simpson); lMT(t), vMT(t) the Hermite interpolant of lMT with vMT as its slope.
//
// Choice: each muscle is integrated as its own system of 1 or 2 states (the muscles are
// uncoupled under prescribed kinematics: the Jacobian is block diagonal), with its own step
// sizes and error test, so one stiff or failing muscle neither slows nor hides the others, and
// the statistics and failures are per muscle. Dense 1×1 / 2×2 LU.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "inverse/muscle_redundancy_problem.hpp"
#include "transcription/mesh.hpp"
#include "verify/integrator_settings.hpp"
#include "verify/verify_export.hpp"

namespace musco {

enum class ReplayIntegrator { Cvodes, Idas };
MUSCO_VERIFY_API const char* toString(ReplayIntegrator integrator);

/// Every muscle's activation and normalized tendon force at the grid points (G × M).
struct MuscleStates {
  Eigen::MatrixXd activation, normTendonForce;
};

/// The solution's own muscle states from its trajectory (G × n_z, the problem's layout).
MUSCO_VERIFY_API MuscleStates extractMuscleStates(const MuscleRedundancyProblem& problem,
                                                  const Eigen::MatrixXd& trajectory);

struct MuscleReplay {
  ReplayIntegrator integrator = ReplayIntegrator::Cvodes;
  MuscleStates states;  ///< replayed, at the grid times; NaN after a failure
  std::vector<IntegratorStatistics> statistics;  ///< per muscle (zero: nothing to integrate)
  IntegratorStatistics total;
  std::vector<std::string> failures;  ///< per muscle: empty, or why the integration stopped
  double worstInitialResidual = 0;    ///< IDAS: max |F(t0, y0, ẏ0)| over the muscles

  bool succeeded() const {
    for (const std::string& f : failures)
      if (!f.empty()) return false;
    return true;
  }
};

/// Throws Error when the trajectory's size does not match the problem's grid and layout, or
/// the grid does not fit `scheme`. Integration failures are reported, not thrown.
MUSCO_VERIFY_API MuscleReplay replayMuscles(const MuscleRedundancyProblem& problem,
                                            const Eigen::MatrixXd& trajectory, Scheme scheme,
                                            ReplayIntegrator integrator,
                                            const IntegratorTolerances& tolerances = {});

}  // namespace musco
