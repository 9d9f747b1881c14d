#pragma once
// The ForwardProblem (forward_problem.hpp) of an inverse solution: the case's model, muscles
// (activation and compliant-tendon states as the problem has them) and actuators, driven by the
// solution's excitations and actuator controls on the problem's grid, from the prescribed q, u
// at t0 and the solution's muscle states at its first grid point; the reference is the
// prescribed kinematics (the splines the inverse problem was computed from) with their
// accelerations, so the forward model is also checked against the force balance.
#include <Eigen/Core>

#include "verify/forward_problem.hpp"
#include "verify/verify_export.hpp"

namespace musco {

struct InverseCase;

/// `trajectory`: G × n_z at the problem's grid (InverseSolution::trajectory); throws Error when
/// its size does not match. The case must outlive the result.
MUSCO_VERIFY_API ForwardProblem makeInverseForwardProblem(const InverseCase& inverseCase,
                                                          const Eigen::MatrixXd& trajectory);

}  // namespace musco
