#include "model/geometry_batch.hpp"

#include "common/error.hpp"
#include "model/simbody_model.hpp"

namespace musco {

MuscleGeometry::MuscleGeometry(const ModelSpec& spec, MomentArmDefinition definition)
    : numCoordinates_(static_cast<int>(spec.coordinates.size())),
      numBodies_(static_cast<int>(spec.bodies.size())),
      definition_(definition) {
  for (const MuscleSpec& m : spec.muscles) {
    if (m.functionBasedPath) {
      slots_.push_back({true, static_cast<int>(functionPaths_.size())});
      functionPaths_.emplace_back(spec, *m.functionBasedPath, m.name);
    } else {
      slots_.push_back({false, static_cast<int>(paths_.size())});
      paths_.emplace_back(spec, m.path, m.name);
    }
  }
}

const PathGeometry& MuscleGeometry::path(int muscle) const {
  MUSCO_ASSERT(!slots_[muscle].functionBased);
  return paths_[slots_[muscle].index];
}

const FunctionBasedPath& MuscleGeometry::functionPath(int muscle) const {
  MUSCO_ASSERT(slots_[muscle].functionBased);
  return functionPaths_[slots_[muscle].index];
}

MuscleGeometry::Workspace MuscleGeometry::makeWorkspace() const {
  Workspace ws;
  for (const PathGeometry& p : paths_) ws.paths.push_back(p.makeWorkspace());
  for (const FunctionBasedPath& p : functionPaths_) ws.functionPaths.push_back(p.makeWorkspace());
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
    const int i = slots_[m].index;
    if (slots_[m].functionBased) {
      FunctionBasedPath::Workspace& fws = ws.functionPaths[i];
      lengths[m] = functionPaths_[i].calcFrame(kin, fws, speeds[m]);
      if (momentArms) momentArms->col(m).noalias() = coupling.transpose() * fws.unitTensionForce;
      continue;
    }
    const PathGeometry& path = paths_[i];
    PathGeometry::Workspace& pws = ws.paths[i];
    lengths[m] = path.calcLength(kin, pws);
    speeds[m] = path.calcLengtheningSpeed(kin, pws);
    if (momentArms && definition_ == MomentArmDefinition::LengthDerivative) {
      path.calcLengthDerivativeMomentArms(kin, pws, momentArms->col(m), &coupling,
                                          &ws.frameJacobians);
    } else if (momentArms) {
      path.calcUnitTensionForce(kin, pws, ws.tau);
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
