#include "model/applied_loads.hpp"

#include <algorithm>
#include <string>

#include "common/error.hpp"

namespace musco {

namespace {

int bodyIndex(const ModelSpec& model, const std::string& name) {
  for (std::size_t b = 0; b < model.bodies.size(); ++b)
    if (model.bodies[b].name == name) return static_cast<int>(b);
  if (name == "ground") return 0;
  return -1;
}

std::array<int, 3> toColumns(const std::array<Eigen::Index, 3>& c) {
  return {static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2])};
}

}  // namespace

AppliedLoads::AppliedLoads(const ExternalLoads& loads, const ModelSpec& model) {
  ExternalLoads resolved = loads;
  std::vector<std::string> names;
  for (std::size_t b = 1; b < model.bodies.size(); ++b) names.push_back(model.bodies[b].name);
  validateBodies(resolved, names);
  for (const ExternalForceSpec& spec : resolved.forces) {
    if (!spec.appliesForce) continue;
    Force f;
    f.appliedBody = bodyIndex(model, spec.appliedToBody);
    f.forceFrame = std::max(0, bodyIndex(model, spec.forceExpressedInBody));
    f.pointFrame = std::max(0, bodyIndex(model, spec.pointExpressedInBody));
    if (f.appliedBody < 0)
      throw InputError(loads.sourceFile, spec.line,
                       "ExternalForce '" + spec.name + "': applied_to_body '" + spec.appliedToBody +
                           "' is not a body of the model");
    f.force = toColumns(spec.forceColumns);
    f.point = toColumns(spec.pointColumns);
    f.torque = toColumns(spec.torqueColumns);
    forces_.push_back(f);
  }
  const Table& data = resolved.data;
  time_ = data.time;
  if (time_.empty()) throw InputError(resolved.dataFile, 0, "the external loads table has no rows");
  if (time_.size() == 1) {
    constant_ = data.data;
  } else {
    const int degree = interpolatingDegree(3, static_cast<int>(time_.size()));
    splines_ = SplineSet(degree, time_, data.data, resolved.dataFile);
  }
}

double AppliedLoads::calcColumn(int column, double t, int order) const {
  if (constant_.size() > 0) return order == 0 ? constant_(0, column) : 0.0;
  return splines_.calcDerivative(order, column, t);
}

Eigen::Vector3d AppliedLoads::calcVector(const std::array<int, 3>& columns, double t) const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (columns[0] < 0) return v;
  for (int i = 0; i < 3; ++i) v[i] = calcColumn(columns[i], t);
  return v;
}

void AppliedLoads::calcBodyLoads(double t, const BodyKinematics& kinematics,
                                 std::vector<BodyLoad>& out) const {
  out.resize(forces_.size());
  for (std::size_t i = 0; i < forces_.size(); ++i) {
    const Force& f = forces_[i];
    BodyLoad& load = out[i];
    load.body = f.appliedBody;
    const Eigen::Matrix3d R_GF = kinematics.poseInGround(f.forceFrame).linear();
    load.forceInGround = R_GF * calcVector(f.force, t);
    load.torqueInGround = R_GF * calcVector(f.torque, t);
    load.stationInBody.setZero();
    if (f.point[0] >= 0) {
      const Eigen::Vector3d p_G = kinematics.poseInGround(f.pointFrame) * calcVector(f.point, t);
      load.stationInBody = kinematics.poseInGround(f.appliedBody).inverse() * p_G;
    }
  }
}

}  // namespace musco
