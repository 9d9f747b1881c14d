#include "model/inverse_dynamics.hpp"

namespace musco {

std::string generalizedForceLabel(const CoordinateSpec& coordinate) {
  return coordinate.name +
         (coordinate.motionType == CoordinateSpec::MotionType::Rotational ? "_moment" : "_force");
}

Table solveInverseDynamics(const SimbodyModel& model, const PrescribedKinematics& kinematics,
                           const AppliedLoads* loads, const std::vector<int>& frames) {
  const ModelSpec& spec = model.spec();
  Table out;
  out.name = "Inverse Dynamics Generalized Forces";
  for (const CoordinateSpec& c : spec.coordinates) out.labels.push_back(generalizedForceLabel(c));
  out.data.resize(static_cast<Eigen::Index>(frames.size()), model.numCoordinates());
  auto ws = model.makeWorkspace();
  Eigen::VectorXd q, u, udot;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double t = kinematics.rowTimes().at(frames[i]);
    kinematics.calc(t, q, u, udot);
    out.time.push_back(t);
    out.data.row(static_cast<Eigen::Index>(i)) =
        model.calcInverseDynamics(ws, t, q, u, udot, loads).transpose();
  }
  return out;
}

}  // namespace musco
