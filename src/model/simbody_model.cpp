// SimbodyModel: construction of the Simbody system from a ModelSpec and the per-state queries.
#include "model/simbody_model.hpp"

#include <Simbody.h>

#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "common/error.hpp"
#include "model/applied_loads.hpp"
#include "model/coupled_coordinates.hpp"
#include "model/joint_transform.hpp"
#include "model/simbody_function.hpp"

namespace musco {

namespace {

SimTK::Vec3 toVec3(const Vec3d& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

SimTK::Transform toTransform(const FrameOffsetSpec& f) {
  const SimTK::Rotation R(SimTK::BodyRotationSequence, f.orientation[0], SimTK::XAxis,
                          f.orientation[1], SimTK::YAxis, f.orientation[2], SimTK::ZAxis);
  return SimTK::Transform(R, toVec3(f.translation));
}

Eigen::Isometry3d toIsometry(const SimTK::Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const SimTK::Mat33& R = X.R().asMat33();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = R(r, c);
    out.translation()[r] = X.p()[r];
  }
  return out;
}

/// Mass properties about the body origin, as OpenSim's Body::getMassProperties.
SimTK::Body::Rigid toSimbodyBody(const ModelSpec& spec, const BodySpec& b) {
  const SimTK::Vec3 com = toVec3(b.massCenter);
  const auto& I = b.inertia;
  try {
    SimTK::Inertia Ib(SimTK::Vec3(I[0], I[1], I[2]), SimTK::Vec3(I[3], I[4], I[5]));
    if (com.norm() > SimTK::Eps) Ib = Ib.shiftFromMassCenter(com, b.mass);
    return SimTK::Body::Rigid(SimTK::MassProperties(b.mass, com, Ib));
  } catch (const std::exception& e) {
    throw InputError(
        spec.file, "Body '" + b.name + "'",
        std::string("invalid mass properties (mass, mass_center, inertia): ") + e.what());
  }
}

}  // namespace

struct CoordinateSlot {
  SimTK::MobilizedBodyIndex mobod;
  int mobility = 0;
  SimTK::QIndex q;
  SimTK::UIndex u;
};

struct SimbodyModel::Impl {
  ModelSpec spec;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravity;  ///< the only Force: calcInverseDynamics reads it directly
  std::vector<SimTK::MobilizedBodyIndex> bodyMobod;  ///< per ModelSpec body
  std::vector<CoordinateSlot> slots;                 ///< per ModelSpec coordinate
  SimTK::State defaultState;
  CoordinateCouplers couplers;

  explicit Impl(const ModelSpec& s) : spec(s), couplers(spec) {}
  void build();
  SimTK::MobilizedBody addJoint(const JointSpec& joint);
};

namespace {

class SimbodyKinematics final : public BodyKinematics {
 public:
  SimbodyKinematics(const SimbodyModel::Impl& model, const SimTK::State& state)
      : model_(model), state_(state) {}
  int numCoordinates() const override { return static_cast<int>(model_.slots.size()); }
  double coordinateValue(int coord) const override {
    return state_.getQ()[model_.slots.at(coord).q];
  }
  double coordinateSpeed(int coord) const override {
    return state_.getU()[model_.slots.at(coord).u];
  }
  Eigen::Isometry3d poseInGround(int body) const override {
    const auto& mobod = model_.matter.getMobilizedBody(model_.bodyMobod.at(body));
    return toIsometry(mobod.getBodyTransform(state_));
  }
  // ∂p_G/∂q_k = v_k + ω_k × (R_GB s), columns of the body's frame Jacobian (about its origin),
  // which is computed once per body and State (invalidate()): path geometry asks for several
  // stations per body per frame, and Simbody's calcStationJacobian costs three Jᵀ passes over
  // the tree per station. Equal to calcStationJacobian to rounding.
  Eigen::Matrix3Xd stationJacobian(int body, const Eigen::Vector3d& s) const override {
    const Eigen::Matrix<double, 6, Eigen::Dynamic>& F = cachedFrameJacobian(body);
    const SimTK::Vec3 p_G =
        model_.matter.getMobilizedBody(model_.bodyMobod.at(body)).getBodyRotation(state_) *
        SimTK::Vec3(s[0], s[1], s[2]);
    const Eigen::Vector3d p(p_G[0], p_G[1], p_G[2]);
    Eigen::Matrix3Xd J(3, F.cols());
    for (Eigen::Index k = 0; k < F.cols(); ++k)
      J.col(k) = F.block<3, 1>(3, k) + F.block<3, 1>(0, k).cross(p);
    return J;
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(int body) const override {
    return cachedFrameJacobian(body);
  }
  Eigen::Vector3d stationAccelerationBias(int body, const Eigen::Vector3d& s) const override {
    const SimTK::Vec3 a = model_.matter.calcBiasForStationJacobian(
        state_, model_.bodyMobod.at(body), SimTK::Vec3(s[0], s[1], s[2]));
    return {a[0], a[1], a[2]};
  }
  Eigen::MatrixXd coordinateCoupling() const override {
    const int n = numCoordinates();
    Eigen::VectorXd q(n);
    for (int k = 0; k < n; ++k) q[k] = coordinateValue(k);
    return model_.couplers.calcCoupling(q);
  }

 private:
  /// Rows 0–2 angular, 3–5 linear velocity of the body (origin) per unit speed of each
  /// coordinate, in ModelSpec coordinate order. Taken from Simbody's system Jacobian (every
  /// body's frame Jacobian about its origin, nb × n spatial vectors), computed once per State
  /// on the first request: one O(n·nb) pass instead of calcFrameJacobian's six Jᵀ passes over
  /// the tree per body, which muscle moment arms at every perturbed state of the
  /// full-dynamics Jacobians made a fifth of `musco track`'s time.
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& cachedFrameJacobian(int body) const {
    if (frameCached_.size() != model_.bodyMobod.size()) {
      frameCached_.assign(model_.bodyMobod.size(), 0);
      frames_.resize(model_.bodyMobod.size());
    }
    Eigen::Matrix<double, 6, Eigen::Dynamic>& J = frames_.at(body);
    if (!frameCached_[body]) {
      if (!systemCached_) {
        model_.matter.calcSystemJacobian(state_, system_);
        systemCached_ = true;
      }
      const int n = numCoordinates();
      const int row = 6 * static_cast<int>(model_.bodyMobod.at(body));
      J.resize(6, n);
      for (int k = 0; k < n; ++k)
        for (int r = 0; r < 6; ++r) J(r, k) = system_(row + r, model_.slots[k].u);
      frameCached_[body] = 1;
    }
    return J;
  }

 public:
  /// The State changed (SimbodyModel::setState): forget the frame Jacobians.
  void invalidate() {
    std::fill(frameCached_.begin(), frameCached_.end(), 0);
    systemCached_ = false;
  }

 private:
  const SimbodyModel::Impl& model_;
  const SimTK::State& state_;
  mutable SimTK::Matrix system_;  ///< 6·nb × nu, Simbody's mobilized-body order
  mutable bool systemCached_ = false;
  mutable std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> frames_;  ///< per ModelSpec body
  mutable std::vector<char> frameCached_;
};

}  // namespace

struct SimbodyModel::Workspace::Impl {
  explicit Impl(const SimbodyModel::Impl& model)
      : state(model.defaultState), kinematics(model, state) {}
  SimTK::State state;
  SimbodyKinematics kinematics;
  SimTK::Vector_<SimTK::SpatialVec> bodyForces;
  SimTK::Vector mobilityForces, udot, residual;
  std::vector<BodyLoad> loads;
};

SimTK::MobilizedBody SimbodyModel::Impl::addJoint(const JointSpec& joint) {
  using namespace SimTK;
  const std::string where = "joint '" + joint.name + "'";
  if (joint.childBody <= 0 || joint.childBody >= static_cast<int>(spec.bodies.size()))
    throw InputError(spec.file, where, "the child body must be a body other than ground");
  if (bodyMobod[joint.childBody].isValid())
    throw InputError(spec.file, where,
                     "body '" + spec.bodies[joint.childBody].name +
                         "' already has a parent joint (closed loops are not supported)");
  MobilizedBody& parent = matter.updMobilizedBody(bodyMobod[joint.parentBody]);
  const Transform X_PF = toTransform(joint.parentOffset);
  const Transform X_BM = toTransform(joint.childOffset);
  const Body::Rigid body = toSimbodyBody(spec, spec.bodies[joint.childBody]);
  checkJointCoordinates(spec, joint);
  switch (joint.type) {
    case JointSpec::Type::Weld:
      return MobilizedBody::Weld(parent, X_PF, body, X_BM);
    case JointSpec::Type::Pin:
      return MobilizedBody::Pin(parent, X_PF, body, X_BM);
    case JointSpec::Type::Slider:
      return MobilizedBody::Slider(parent, X_PF, body, X_BM);
    case JointSpec::Type::Universal:
      return MobilizedBody::Universal(parent, X_PF, body, X_BM);
    case JointSpec::Type::Ball:
      return MobilizedBody::Ball(parent, X_PF, body, X_BM);
    case JointSpec::Type::Planar:
      return MobilizedBody::Planar(parent, X_PF, body, X_BM);
    case JointSpec::Type::Free:
      return MobilizedBody::Free(parent, X_PF, body, X_BM);
    case JointSpec::Type::Custom:
      break;
  }
  const int nc = static_cast<int>(joint.coordinates.size());
  const std::array<int, 6> mobility = customAxisMobilities(spec, joint);
  const std::array<::Eigen::Vector3d, 6> unitAxes = calcCustomJointAxes(spec, joint);
  std::vector<const SimTK::Function*> functions;
  std::vector<std::vector<int>> coordIndices(6);
  std::vector<Vec3> axes(6);
  for (int i = 0; i < 6; ++i) {
    if (mobility[i] >= 0) coordIndices[i].push_back(mobility[i]);
    axes[i] = Vec3(unitAxes[i][0], unitAxes[i][1], unitAxes[i][2]);
    const std::string what = where + " TransformAxis " + std::to_string(i + 1);
    try {
      functions.push_back(new internal::SpecFunction(
          joint.spatialTransform[i].function, static_cast<int>(coordIndices[i].size()), what));
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      throw InputError(spec.file, what, e.what());
    }
  }
  return MobilizedBody::FunctionBased(parent, X_PF, body, X_BM, nc, functions, coordIndices, axes);
}

void SimbodyModel::Impl::build() {
  using namespace SimTK;
  if (spec.bodies.empty()) throw InputError(spec.file, 0, "the model has no ground body");
  const int nb = static_cast<int>(spec.bodies.size());
  const int nc = static_cast<int>(spec.coordinates.size());
  bodyMobod.assign(nb, MobilizedBodyIndex());
  bodyMobod[0] = GroundIndex;
  std::vector<int> coordinateMobility(nc, -1);
  std::vector<int> coordinateJoint(nc, -1);
  // Parents before children; the reader already emits tree order, this only guards.
  std::vector<bool> placed(spec.joints.size(), false);
  for (std::size_t pass = 0, done = 0; done < spec.joints.size(); ++pass) {
    const std::size_t before = done;
    for (std::size_t j = 0; j < spec.joints.size(); ++j) {
      const JointSpec& joint = spec.joints[j];
      if (placed[j]) continue;
      if (joint.parentBody < 0 || joint.parentBody >= nb)
        throw InputError(spec.file, "joint '" + joint.name + "'", "unknown parent body");
      if (!bodyMobod[joint.parentBody].isValid()) continue;
      MobilizedBody mobod = addJoint(joint);
      bodyMobod[joint.childBody] = mobod.getMobilizedBodyIndex();
      for (std::size_t m = 0; m < joint.coordinates.size(); ++m) {
        const int c = joint.coordinates[m];
        if (c < 0 || c >= nc || coordinateJoint[c] >= 0)
          throw InputError(spec.file, "joint '" + joint.name + "'",
                           "coordinate index out of range or shared by two joints");
        coordinateJoint[c] = static_cast<int>(j);
        coordinateMobility[c] = static_cast<int>(m);
      }
      placed[j] = true;
      ++done;
    }
    if (done == before)
      throw InputError(spec.file, "JointSet", "some joints are not connected to ground");
  }
  for (int b = 1; b < nb; ++b)
    if (!bodyMobod[b].isValid())
      throw InputError(spec.file, "Body '" + spec.bodies[b].name + "'",
                       "the body has no joint connecting it to the model");
  for (int c = 0; c < nc; ++c)
    if (coordinateJoint[c] < 0)
      throw InputError(spec.file, "Coordinate '" + spec.coordinates[c].name + "'",
                       "the coordinate belongs to no joint");

  gravity = Force::Gravity(forces, matter, toVec3(spec.gravity));
  for (const CouplerSpec& c : spec.couplers) {
    if (!c.enforced) continue;
    const int i = c.independentCoordinates[0];
    const int d = c.dependentCoordinate;
    const auto& ji = spec.joints[coordinateJoint[i]];
    const auto& jd = spec.joints[coordinateJoint[d]];
    Array_<MobilizedBodyIndex> bodies{bodyMobod[ji.childBody], bodyMobod[jd.childBody]};
    Array_<MobilizerQIndex> qs{MobilizerQIndex(coordinateMobility[i]),
                               MobilizerQIndex(coordinateMobility[d])};
    Constraint::CoordinateCoupler(
        matter, new internal::CouplerFunction(c.function, c.scaleFactor, c.name), bodies, qs);
  }

  State s = system.realizeTopology();
  // OpenSim represents Ball and Free rotations by body-fixed X-Y-Z angles, not quaternions.
  matter.setUseEulerAngles(s, true);
  system.realizeModel(s);
  slots.resize(nc);
  for (int c = 0; c < nc; ++c) {
    const auto& joint = spec.joints[coordinateJoint[c]];
    CoordinateSlot& slot = slots[c];
    slot.mobod = bodyMobod[joint.childBody];
    slot.mobility = coordinateMobility[c];
    const MobilizedBody& mobod = matter.getMobilizedBody(slot.mobod);
    slot.q = QIndex(mobod.getFirstQIndex(s) + slot.mobility);
    slot.u = UIndex(mobod.getFirstUIndex(s) + slot.mobility);
    s.updQ()[slot.q] = spec.coordinates[c].defaultValue;
    s.updU()[slot.u] = spec.coordinates[c].defaultSpeed;
  }
  system.realize(s, Stage::Velocity);
  defaultState = s;
}

SimbodyModel::SimbodyModel(const ModelSpec& spec) : impl_(std::make_unique<Impl>(spec)) {
  impl_->build();
}
SimbodyModel::~SimbodyModel() = default;

const ModelSpec& SimbodyModel::spec() const { return impl_->spec; }
int SimbodyModel::numCoordinates() const { return static_cast<int>(impl_->slots.size()); }
int SimbodyModel::numBodies() const { return static_cast<int>(impl_->bodyMobod.size()); }

SimbodyModel::Workspace::Workspace(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimbodyModel::Workspace::Workspace(Workspace&&) noexcept = default;
SimbodyModel::Workspace& SimbodyModel::Workspace::operator=(Workspace&&) noexcept = default;
SimbodyModel::Workspace::~Workspace() = default;

SimbodyModel::Workspace SimbodyModel::makeWorkspace() const {
  return Workspace(std::make_unique<Workspace::Impl>(*impl_));
}

void SimbodyModel::setState(Workspace& ws, double t, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& u) const {
  const int n = numCoordinates();
  MUSCO_ASSERT(q.size() == n && u.size() == n);
  SimTK::State& s = ws.impl_->state;
  // Only what changed is written: Simbody then keeps the realized stages that still hold (a
  // speed-only change, as in the u columns of the full-dynamics Jacobians, or the same state set
  // again by calcInverseDynamics, skips the position kinematics). Every stage is a function of
  // the state alone, so the results are the same bits either way.
  const bool sameTime = s.getTime() == t;
  bool sameQ = true, sameU = true;
  for (int k = 0; k < n && (sameQ || sameU); ++k) {
    sameQ = sameQ && s.getQ()[impl_->slots[k].q] == q[k];
    sameU = sameU && s.getU()[impl_->slots[k].u] == u[k];
  }
  if (!sameTime) s.setTime(t);
  if (!sameQ) {
    SimTK::Vector& Q = s.updQ();
    for (int k = 0; k < n; ++k) Q[impl_->slots[k].q] = q[k];
  }
  if (!sameU) {
    SimTK::Vector& U = s.updU();
    for (int k = 0; k < n; ++k) U[impl_->slots[k].u] = u[k];
  }
  impl_->system.realize(s, SimTK::Stage::Velocity);
  if (!sameQ || !sameTime) ws.impl_->kinematics.invalidate();
}

void SimbodyModel::completeCoupledCoordinates(Eigen::VectorXd& q, Eigen::VectorXd* u,
                                              Eigen::VectorXd* udot) const {
  impl_->couplers.complete(q, u, udot);
}

Eigen::VectorXd SimbodyModel::calcInverseDynamics(Workspace& ws, double t, const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& u,
                                                  const Eigen::VectorXd& udot,
                                                  const AppliedLoads* loads) const {
  const int n = numCoordinates();
  MUSCO_ASSERT(udot.size() == n);
  setState(ws, t, q, u);
  Workspace::Impl& w = *ws.impl_;
  const SimTK::State& s = w.state;
  if (s.getNU() == 0) return Eigen::VectorXd(0);  // Simbody's residual rejects empty vectors
  // Gravity is the system's only Force, so F_body starts as its body forces (a Position-stage
  // cache in the State) and f_mob = 0. Realizing Dynamics instead would race between threads:
  // Simbody's GeneralForceSubsystem evaluates forces through a ParallelExecutor task object
  // owned by the subsystem, which holds the State and output arrays of the call in progress, so
  // two threads realizing their own States at once can add gravity into each other's forces
  // (static-optimization frames with gravity lost or doubled: net force off by m·g).
  // calcResidualForceIgnoringConstraints needs only the Velocity stage that setState realizes.
  w.bodyForces = impl_->gravity.getBodyForces(s);
  w.mobilityForces.resize(s.getNU());
  w.mobilityForces = 0;
  if (loads != nullptr) {
    loads->calcBodyLoads(t, w.kinematics, w.loads);
    for (const BodyLoad& load : w.loads) {
      const SimTK::MobilizedBodyIndex mobod = impl_->bodyMobod.at(load.body);
      const auto& p = load.stationInBody;
      const auto& f = load.forceInGround;
      const auto& m = load.torqueInGround;
      impl_->matter.addInStationForce(s, mobod, SimTK::Vec3(p[0], p[1], p[2]),
                                      SimTK::Vec3(f[0], f[1], f[2]), w.bodyForces);
      impl_->matter.addInBodyTorque(s, mobod, SimTK::Vec3(m[0], m[1], m[2]), w.bodyForces);
    }
  }
  w.udot.resize(s.getNU());
  w.udot = 0;
  for (int k = 0; k < n; ++k) w.udot[impl_->slots[k].u] = udot[k];
  impl_->matter.calcResidualForceIgnoringConstraints(s, w.mobilityForces, w.bodyForces, w.udot,
                                                     w.residual);
  Eigen::VectorXd tau(n);
  for (int k = 0; k < n; ++k) tau[k] = w.residual[impl_->slots[k].u];
  return tau;
}

const BodyKinematics& SimbodyModel::kinematics(const Workspace& ws) const {
  return ws.impl_->kinematics;
}

}  // namespace musco
