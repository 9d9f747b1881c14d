#include "model/actuator_unit_forces.hpp"

namespace musco {
namespace {

Eigen::Vector3d toEigen(const Vec3d& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Vector3d unit(const Vec3d& v) {
  const Eigen::Vector3d e = toEigen(v);
  const double n = e.norm();
  return n > 0 ? Eigen::Vector3d(e / n) : Eigen::Vector3d::Zero();
}

// J_ω(body)ᵀ T for a torque T in ground (see the header).
Eigen::VectorXd bodyTorqueForces(const BodyKinematics& kin, int body, const Eigen::Vector3d& T) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(kin.numCoordinates());
  if (body == 0) return tau;  // ground does not move
  const Eigen::Matrix3d R = kin.poseInGround(body).linear();
  const Eigen::Matrix3Xd J0 = kin.stationJacobian(body, Eigen::Vector3d::Zero());
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d r = R.col(i);
    tau +=
        (kin.stationJacobian(body, Eigen::Vector3d::Unit(i)) - J0).transpose() * (0.5 * T.cross(r));
  }
  return tau;
}

}  // namespace

void calcActuatorUnitForces(const ModelSpec& spec, const std::vector<int>& actuators,
                            const BodyKinematics& kin, Eigen::MatrixXd& out) {
  const int nc = kin.numCoordinates();
  out.setZero(nc, static_cast<Eigen::Index>(actuators.size()));
  for (std::size_t a = 0; a < actuators.size(); ++a) {
    const ActuatorSpec& act = spec.actuators[actuators[a]];
    const auto col = static_cast<Eigen::Index>(a);
    switch (act.type) {
      case ActuatorSpec::Type::Coordinate:
        out(act.coordinate, col) = act.optimalForce;
        break;
      case ActuatorSpec::Type::Point: {
        if (act.body == 0) break;
        const Eigen::Isometry3d X = kin.poseInGround(act.body);
        const Eigen::Vector3d p = act.pointIsGlobal
                                      ? Eigen::Vector3d(X.inverse() * toEigen(act.point))
                                      : toEigen(act.point);
        const Eigen::Vector3d d = act.forceIsGlobal
                                      ? unit(act.direction)
                                      : Eigen::Vector3d(X.linear() * unit(act.direction));
        out.col(col) = act.optimalForce * (kin.stationJacobian(act.body, p).transpose() * d);
        break;
      }
      case ActuatorSpec::Type::Torque: {
        const Eigen::Vector3d axis =
            act.torqueIsGlobal
                ? unit(act.axis)
                : Eigen::Vector3d(kin.poseInGround(act.bodyA).linear() * unit(act.axis));
        out.col(col) = act.optimalForce * (bodyTorqueForces(kin, act.bodyA, axis) -
                                           bodyTorqueForces(kin, act.bodyB, axis));
        break;
      }
    }
  }
}

}  // namespace musco
