#include "dynamics/point_on_line.hpp"

namespace musco {

int numConstraintRows(const std::vector<PointOnLine>& constraints) {
  int rows = 0;
  for (const PointOnLine& c : constraints) rows += static_cast<int>(c.normals.cols());
  return rows;
}

void calcConstraintErrors(const std::vector<PointOnLine>& constraints, const BodyKinematics& k,
                          Eigen::Ref<Eigen::VectorXd> phi) {
  int row = 0;
  for (const PointOnLine& c : constraints) {
    const Eigen::Vector3d p = k.poseInGround(c.body) * c.station;
    const int m = static_cast<int>(c.normals.cols());
    phi.segment(row, m) = c.normals.transpose() * (p - c.point);
    row += m;
  }
}

void calcConstraintAccelerationBias(const std::vector<PointOnLine>& constraints,
                                    const BodyKinematics& k, const Eigen::VectorXd& dependentBias,
                                    Eigen::Ref<Eigen::VectorXd> bias) {
  int row = 0;
  for (const PointOnLine& c : constraints) {
    const Eigen::Vector3d a = k.stationJacobian(c.body, c.station) * dependentBias +
                              k.stationAccelerationBias(c.body, c.station);
    const int m = static_cast<int>(c.normals.cols());
    bias.segment(row, m) = c.normals.transpose() * a;
    row += m;
  }
}

void calcConstraintJacobian(const std::vector<PointOnLine>& constraints, const BodyKinematics& k,
                            const Eigen::MatrixXd& couplingI, Eigen::Ref<Eigen::MatrixXd> G) {
  int row = 0;
  for (const PointOnLine& c : constraints) {
    const Eigen::Matrix3Xd J = k.stationJacobian(c.body, c.station);
    const int m = static_cast<int>(c.normals.cols());
    G.middleRows(row, m).noalias() = c.normals.transpose() * J * couplingI;
    row += m;
  }
}

}  // namespace musco
