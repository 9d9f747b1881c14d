#include "inverse/tendon_equilibrium_function.hpp"

#include <algorithm>

namespace musco {

TendonEquilibriumFunction::TendonEquilibriumFunction(
    const std::vector<DeGrooteFregly2016Muscle>& muscles, const MuscleLayout& layout,
    const MuscleRedundancyData& data)
    : OcpFunction("tendon equilibrium", layout.numPointVariables(),
                  static_cast<int>(std::count_if(
                      layout.muscles.begin(), layout.muscles.end(),
                      [](const MuscleColumns& c) { return c.normTendonForce >= 0; }))),
      data_(data) {
  SparsityPattern jacobian, hessian;
  for (size_t m = 0; m < muscles.size(); ++m) {
    const MuscleColumns& c = layout.muscles[m];
    if (c.normTendonForce < 0) continue;
    Row row{&muscles[m],
            static_cast<int>(m),
            muscles[m].getMaxIsometricForce(),
            {c.activation, c.normTendonForce, c.tendonForceDerivative},
            {}};
    const int r = static_cast<int>(rows_.size());
    for (int i = 0; i < 3; ++i) jacobian.push_back({r, row.cols[i]});
    int n = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) {
        const int hi = std::max(row.cols[i], row.cols[j]), lo = std::min(row.cols[i], row.cols[j]);
        hessian.push_back({hi, lo});
        row.hessian[i][j] = row.hessian[j][i] = n++;
      }
    rows_.push_back(row);
  }
  setSparsity(std::move(jacobian), std::move(hessian));
}

void TendonEquilibriumFunction::calc(const PointContext& ctx, const double* z,
                                     double* values) const {
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    values[r] = row.scale *
                row.muscle->calcEquilibriumResidual(data_.muscleLengths(ctx.grid, row.muscleIndex),
                                                    data_.muscleSpeeds(ctx.grid, row.muscleIndex),
                                                    z[row.cols[0]], z[row.cols[1]], z[row.cols[2]]);
  }
}

void TendonEquilibriumFunction::calcPartials(const PointContext& ctx, const double* z,
                                             const Row& row, Eigen::Vector3d& gradient,
                                             Eigen::Matrix3d& hessian) const {
  double residual;
  row.muscle->calcEquilibriumResidualWithPartials(
      data_.muscleLengths(ctx.grid, row.muscleIndex), data_.muscleSpeeds(ctx.grid, row.muscleIndex),
      z[row.cols[0]], z[row.cols[1]], z[row.cols[2]], residual, gradient, hessian);
}

void TendonEquilibriumFunction::calcJacobian(const PointContext& ctx, const double* z,
                                             double* jacobian) const {
  Eigen::Vector3d gradient;
  Eigen::Matrix3d hessian;
  for (size_t r = 0; r < rows_.size(); ++r) {
    calcPartials(ctx, z, rows_[r], gradient, hessian);
    for (int i = 0; i < 3; ++i) jacobian[3 * r + i] = rows_[r].scale * gradient[i];
  }
}

void TendonEquilibriumFunction::calcHessian(const PointContext& ctx, const double* z,
                                            const double* weights, double* out) const {
  Eigen::Vector3d gradient;
  Eigen::Matrix3d hessian;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    calcPartials(ctx, z, row, gradient, hessian);
    double* block = out + 6 * r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j)
        block[row.hessian[i][j]] = row.scale * weights[r] * hessian(i, j);
  }
}

}  // namespace musco
