#include "model/geometry_batch.hpp"

#include "common/error.hpp"
#include "model/simbody_model.hpp"

namespace musco {

MuscleGeometry::MuscleGeometry(const ModelSpec& spec, MomentArmDefinition definition)
    : numCoordinates_(static_cast<int>(spec.coordinates.size())),
      numBodies_(static_cast<int>(spec.bodies.size())),
      definition_(definition) {
  paths_.reserve(spec.muscles.size());
  for (const MuscleSpec& m : spec.muscles) paths_.emplace_back(spec, m.path, m.name);
}

MuscleGeometry::Workspace MuscleGeometry::makeWorkspace() const {
  Workspace ws;
  for (const PathGeometry& p : paths_) ws.paths.push_back(p.makeWorkspace());
  ws.tau.resize(numCoordinates_);
  return ws;
}

void MuscleGeometry::calcFrame(const BodyKinematics& kin, Workspace& ws,
                               Eigen::Ref<Eigen::VectorXd> lengths,
                               Eigen::Ref<Eigen::VectorXd> speeds,
                               Eigen::MatrixXd* momentArms) const {
  MUSCO_ASSERT(lengths.size() == numMuscles() && speeds.size() == numMuscles());
  Eigen::MatrixXd coupling;
  if (momentArms) {
    coupling = kin.coordinateCoupling();
    momentArms->resize(numCoordinates_, numMuscles());
    ws.frameJacobians.reset(numBodies_);
  }
  for (int m = 0; m < numMuscles(); ++m) {
    lengths[m] = paths_[m].calcLength(kin, ws.paths[m]);
    speeds[m] = paths_[m].calcLengtheningSpeed(kin, ws.paths[m]);
    if (momentArms && definition_ == MomentArmDefinition::LengthDerivative) {
      paths_[m].calcLengthDerivativeMomentArms(kin, ws.paths[m], momentArms->col(m), &coupling,
                                               &ws.frameJacobians);
    } else if (momentArms) {
      paths_[m].calcUnitTensionForce(kin, ws.paths[m], ws.tau);
      momentArms->col(m).noalias() = coupling.transpose() * ws.tau;
    }
  }
}

MuscleGeometryFrames calcMuscleGeometry(const SimbodyModel& model, const MuscleGeometry& geometry,
                                        const std::vector<double>& time, const Eigen::MatrixXd& q,
                                        const Eigen::MatrixXd& u, bool withMomentArms) {
  const int nf = static_cast<int>(time.size());
  const int nc = geometry.numCoordinates(), nm = geometry.numMuscles();
  MUSCO_ASSERT(q.rows() == nf && q.cols() == nc);
  MUSCO_ASSERT(u.size() == 0 || (u.rows() == nf && u.cols() == nc));
  MuscleGeometryFrames out;
  out.time = time;
  out.length.resize(nf, nm);
  out.speed.resize(nf, nm);
  if (withMomentArms) out.momentArms.assign(nm, Eigen::MatrixXd(nf, nc));
  SimbodyModel::Workspace sws = model.makeWorkspace();
  MuscleGeometry::Workspace gws = geometry.makeWorkspace();
  Eigen::VectorXd qi(nc), ui = Eigen::VectorXd::Zero(nc), lengths(nm), speeds(nm);
  Eigen::MatrixXd arms;
  for (int i = 0; i < nf; ++i) {
    qi = q.row(i).transpose();
    if (u.size() != 0) ui = u.row(i).transpose();
    model.setState(sws, time[i], qi, ui);
    geometry.calcFrame(model.kinematics(sws), gws, lengths, speeds,
                       withMomentArms ? &arms : nullptr);
    out.length.row(i) = lengths.transpose();
    out.speed.row(i) = speeds.transpose();
    if (withMomentArms)
      for (int m = 0; m < nm; ++m) out.momentArms[m].row(i) = arms.col(m).transpose();
  }
  return out;
}

}  // namespace musco
