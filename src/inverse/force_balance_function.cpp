#include "inverse/force_balance_function.hpp"

#include <cmath>

namespace musco {

ForceBalanceFunction::ForceBalanceFunction(const std::vector<DeGrooteFregly2016Muscle>& muscles,
                                           const MuscleLayout& layout,
                                           const MuscleRedundancyData& data)
    : OcpFunction("force balance", layout.numPointVariables(), data.numCoordinates()),
      coordinateNames_(data.coordinateNames) {
  const int G = data.numGridPoints(), E = data.numCoordinates();
  const int M = static_cast<int>(muscles.size());
  const int A = static_cast<int>(layout.actuatorColumns.size());

  // Per entry: which muscle (m >= 0) or actuator (−1 − a) it belongs to.
  std::vector<int> owner;
  SparsityPattern jacobian;
  for (int e = 0; e < E; ++e) {
    for (int m = 0; m < M; ++m) {
      bool spans = false;
      for (int k = 0; k < G && !spans; ++k) spans = data.momentArms[k](e, m) != 0.0;
      if (!spans) continue;
      const MuscleColumns& c = layout.muscles[m];
      const int col = c.normTendonForce >= 0 ? c.normTendonForce : c.activation;
      jacobian.push_back({e, col});
      owner.push_back(m);
    }
    for (int a = 0; a < A; ++a) {
      bool acts = false;
      for (int k = 0; k < G && !acts; ++k) acts = data.actuatorGains[k](e, a) != 0.0;
      if (!acts) continue;
      jacobian.push_back({e, layout.actuatorColumns[a]});
      owner.push_back(-1 - a);
    }
  }
  numEntries_ = static_cast<int>(jacobian.size());
  for (const SparsityEntry& s : jacobian) {
    rows_.push_back(s.row);
    cols_.push_back(s.col);
  }

  coefficients_.assign(static_cast<size_t>(G) * numEntries_, 0.0);
  offsets_.assign(static_cast<size_t>(G) * E, 0.0);
  std::vector<RigidTendonForce> rigid(M);
  for (int k = 0; k < G; ++k) {
    for (int m = 0; m < M; ++m)
      if (muscles[m].isTendonRigid())
        rigid[m] = muscles[m].calcRigidTendonForceCoefficients(data.muscleLengths(k, m),
                                                               data.muscleSpeeds(k, m));
    double* offset = &offsets_[static_cast<size_t>(k) * E];
    for (int e = 0; e < E; ++e) offset[e] = -data.netForces(k, e);
    double* coefficient = &coefficients_[static_cast<size_t>(k) * numEntries_];
    for (int j = 0; j < numEntries_; ++j) {
      const int e = rows_[j];
      if (owner[j] >= 0) {
        const int m = owner[j];
        const double r = data.momentArms[k](e, m);
        if (muscles[m].isTendonRigid()) {
          coefficient[j] = r * rigid[m].slope;
          offset[e] += r * rigid[m].offset;
        } else {
          coefficient[j] = r * muscles[m].getMaxIsometricForce();
        }
      } else {
        coefficient[j] = data.actuatorGains[k](e, -1 - owner[j]);
      }
    }
  }
  setSparsity(std::move(jacobian), {});
}

void ForceBalanceFunction::calc(const PointContext& ctx, const double* z, double* values) const {
  const int E = numOutputs();
  const double* offset = &offsets_[static_cast<size_t>(ctx.grid) * E];
  const double* coefficient = &coefficients_[static_cast<size_t>(ctx.grid) * numEntries_];
  for (int e = 0; e < E; ++e) values[e] = offset[e];
  for (int j = 0; j < numEntries_; ++j) values[rows_[j]] += coefficient[j] * z[cols_[j]];
}

void ForceBalanceFunction::calcJacobian(const PointContext& ctx, const double*,
                                        double* jacobian) const {
  const double* coefficient = &coefficients_[static_cast<size_t>(ctx.grid) * numEntries_];
  for (int j = 0; j < numEntries_; ++j) jacobian[j] = coefficient[j];
}

}  // namespace musco
