#include "dynamics/muscle_dynamics_function.hpp"

namespace musco {

MuscleDynamicsFunction::MuscleDynamicsFunction(const std::vector<DeGrooteFregly2016Muscle>& muscles,
                                               const MuscleLayout& layout)
    : OcpFunction("muscle dynamics", layout.numPointVariables(), layout.numStates) {
  SparsityPattern jacobian, hessian;
  for (size_t m = 0; m < muscles.size(); ++m) {
    const MuscleColumns& c = layout.muscles[m];
    if (!c.activationIsState) continue;
    const int row = c.activation;  // states come first in z: the state's column is its row
    activation_.push_back({&muscles[m].getActivationDynamics(), row, c.excitation, c.activation,
                           c.excitation > c.activation});
    jacobian.push_back({row, c.excitation});
    jacobian.push_back({row, c.activation});
    const int hi = std::max(c.excitation, c.activation), lo = std::min(c.excitation, c.activation);
    hessian.push_back({c.excitation, c.excitation});
    hessian.push_back({hi, lo});
    hessian.push_back({c.activation, c.activation});
  }
  for (const MuscleColumns& c : layout.muscles) {
    if (c.normTendonForce < 0) continue;
    derivative_.push_back({c.normTendonForce, c.tendonForceDerivative});
    jacobian.push_back({c.normTendonForce, c.tendonForceDerivative});
  }
  // The same (row, col) never repeats and the Hessian entries of different muscles are
  // disjoint, but several rows share no Hessian entry: setSparsity validates.
  setSparsity(std::move(jacobian), std::move(hessian));
}

void MuscleDynamicsFunction::calc(const PointContext&, const double* z, double* values) const {
  for (const ActivationRow& r : activation_)
    values[r.row] = r.dynamics->calcDerivative(z[r.excitation], z[r.activation]);
  for (const DerivativeRow& r : derivative_) values[r.row] = z[r.derivative];
}

void MuscleDynamicsFunction::calcJacobian(const PointContext&, const double* z,
                                          double* jacobian) const {
  int k = 0;
  Eigen::Vector2d gradient;
  Eigen::Matrix2d hessian;
  double value;
  for (const ActivationRow& r : activation_) {
    r.dynamics->calcDerivativeWithPartials(z[r.excitation], z[r.activation], value, gradient,
                                           hessian);
    jacobian[k++] = gradient[0];
    jacobian[k++] = gradient[1];
  }
  for (size_t i = 0; i < derivative_.size(); ++i) jacobian[k++] = 1.0;
}

void MuscleDynamicsFunction::calcHessian(const PointContext&, const double* z,
                                         const double* weights, double* out) const {
  int k = 0;
  Eigen::Vector2d gradient;
  Eigen::Matrix2d hessian;
  double value;
  for (const ActivationRow& r : activation_) {
    r.dynamics->calcDerivativeWithPartials(z[r.excitation], z[r.activation], value, gradient,
                                           hessian);
    const double w = weights[r.row];
    out[k++] = w * hessian(0, 0);
    out[k++] = w * hessian(0, 1);
    out[k++] = w * hessian(1, 1);
  }
}

}  // namespace musco
