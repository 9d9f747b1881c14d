#include "model/path_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace musco {

using Eigen::Vector3d;

namespace {
Vector3d toVector(const Vec3d& v) { return Vector3d(v[0], v[1], v[2]); }

using DualPose = PathGeometry::DualPose;
using Vector3L = Vector3T<DualL>;

// Poses in the evaluation's scalar: Isometry3d for double (the operations of the original
// double code, so lengths are bit for bit unchanged), DualPose for DualL.
Vector3d apply(const Eigen::Isometry3d& X, const Vector3d& v) { return X * v; }
Vector3L apply(const DualPose& X, const Vector3L& v) { return X.R * v + X.p; }
Vector3L apply(const Eigen::Isometry3d& X, const Vector3L& v) {
  return X.linear().cast<DualL>() * v + X.translation().cast<DualL>();
}
Eigen::Isometry3d compose(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) { return A * B; }
DualPose compose(const DualPose& A, const Eigen::Isometry3d& B) {
  DualPose X;
  X.R = A.R * B.linear().cast<DualL>();
  X.p = A.R * B.translation().cast<DualL>() + A.p;
  return X;
}
Eigen::Isometry3d inverse(const Eigen::Isometry3d& X) { return X.inverse(); }
DualPose inverse(const DualPose& X) {
  DualPose Y;
  Y.R = X.R.transpose();
  Y.p = -(Y.R * X.p);
  return Y;
}

// f(q) of a moving point's function in the evaluation's scalar.
double evalFunction(const CompiledFunction& f, double q) { return f.calcValue(q); }
DualL evalFunction(const CompiledFunction& f, const DualL& q) {
  return q.chain(f.calcValue(q.v), f.calcDerivative(1, q.v));
}

// What an evaluation reads of the state: poses and coordinates (conditional points decide on
// the double coordinates of kin in either scalar).
struct DoubleSource {
  using Scalar = double;
  const BodyKinematics& kin;
  Eigen::Isometry3d pose(int body) const { return kin.poseInGround(body); }
  double coordinate(int k) const { return kin.coordinateValue(k); }
};
struct DualSource {
  using Scalar = DualL;
  const BodyKinematics& kin;
  const std::vector<DualPose>& poses;
  const std::vector<DualL>& coordinates;
  const DualPose& pose(int body) const { return poses[body]; }
  const DualL& coordinate(int k) const { return coordinates[k]; }
};
}  // namespace

PathGeometry::PathGeometry(const ModelSpec& model, const GeometryPathSpec& path,
                           const std::string& name)
    : name_(name), file_(model.file), numCoordinates_(static_cast<int>(model.coordinates.size())) {
  const int nBodies = static_cast<int>(model.bodies.size());
  const std::string muscle = "muscle '" + name + "'";
  for (const PathPointSpec& spec : path.points) {
    const std::string element = muscle + " path point '" + spec.name + "'";
    if (spec.body < 0 || spec.body >= nBodies)
      throw InputError(file_, element, "expected a body of the model");
    Point p;
    p.type = spec.type;
    p.body = spec.body;
    p.location = toVector(spec.location);
    if (spec.type == PathPointSpec::Type::Conditional) {
      p.coordinate = spec.coordinate;
      p.lo = spec.range[0];
      p.hi = spec.range[1];
      if (p.coordinate >= numCoordinates_)
        throw InputError(file_, element, "expected a coordinate of the model");
    } else if (spec.type == PathPointSpec::Type::Moving) {
      for (int k = 0; k < 3; ++k) {
        const int c = spec.movingCoordinate[k];
        if (c >= numCoordinates_)
          throw InputError(file_, element, "expected a coordinate of the model");
        if (c >= 0) {
          if (p.coordinate >= 0 && p.coordinate != c)
            throw InputError(file_, element,
                             "expected x_coordinate, y_coordinate and z_coordinate to name the "
                             "same coordinate");
          p.coordinate = c;
          p.componentHasCoordinate[k] = true;
        }
        const std::string what = element + " " + std::string(1, char('x' + k)) + "_location";
        try {
          p.functions[k] = CompiledFunction(spec.movingFunction[k], what);
        } catch (const InputError&) {
          throw;
        } catch (const Error& e) {
          throw InputError(file_, what, e.what());
        }
      }
      if (p.coordinate >= 0) {
        p.lo = model.coordinates[p.coordinate].range[0];
        p.hi = model.coordinates[p.coordinate].range[1];
      }
    }
    points_.push_back(std::move(p));
  }
  const int nPoints = static_cast<int>(points_.size());
  if (nPoints < 2) throw InputError(file_, muscle, "expected a path with at least 2 points");
  for (const PathWrapSpec& spec : path.wraps) {
    if (spec.wrapObject < 0 || spec.wrapObject >= static_cast<int>(model.wrapObjects.size()))
      throw InputError(file_, muscle, "expected each PathWrap to name a wrap object of the model");
    Wrap w;
    // One WrapObject per distinct model wrap object used by this path.
    const std::string& objName = model.wrapObjects[spec.wrapObject].name;
    auto it = std::find_if(objects_.begin(), objects_.end(),
                           [&](const WrapObject& o) { return o.name() == objName; });
    if (it == objects_.end()) {
      objects_.emplace_back(model.wrapObjects[spec.wrapObject], file_);
      w.object = static_cast<int>(objects_.size()) - 1;
    } else {
      w.object = static_cast<int>(it - objects_.begin());
    }
    if (objects_[w.object].body() < 0 || objects_[w.object].body() >= nBodies)
      throw InputError(file_, "wrap object '" + objName + "'", "expected a body of the model");
    // 1-based, inclusive; < 1 means the first or last point.
    w.rangeStart = spec.range[0] < 1 ? 0 : spec.range[0] - 1;
    w.rangeEnd = spec.range[1] < 1 ? nPoints - 1 : spec.range[1] - 1;
    w.rangeStart = std::min(w.rangeStart, nPoints - 1);
    w.rangeEnd = std::min(w.rangeEnd, nPoints - 1);
    w.method = parseWrapMethod(spec.method, file_, muscle);  // used by ellipsoids only
    wraps_.push_back(w);
  }
  numBodies_ = nBodies;
  for (const Point& p : points_) bodies_.push_back(p.body);
  for (const WrapObject& o : objects_) bodies_.push_back(o.body());
  std::sort(bodies_.begin(), bodies_.end());
  bodies_.erase(std::unique(bodies_.begin(), bodies_.end()), bodies_.end());
}

PathGeometry::Workspace PathGeometry::makeWorkspace() const {
  Workspace ws;
  ws.path.reserve(points_.size() + 2 * wraps_.size());
  ws.order.reserve(wraps_.size());
  ws.codes.reserve(wraps_.size());
  ws.jacobianA.resize(3, numCoordinates_);
  ws.jacobianB.resize(3, numCoordinates_);
  ws.jacobians.resize(ws.path.capacity(), Eigen::Matrix3Xd(3, numCoordinates_));
  ws.hasJacobian.reserve(ws.path.capacity());
  ws.qdot.resize(numCoordinates_);
  ws.tau.resize(numCoordinates_);
  ws.dual.path.reserve(ws.path.capacity());
  ws.bodyJacobians.resize(bodies_.size());
  ws.dualPoses.resize(numBodies_);
  ws.dualCoordinates.resize(numCoordinates_);
  ws.lanes.reserve(kDualLanes);
  return ws;
}

bool PathGeometry::isActive(const Point& p, const BodyKinematics& kin) const {
  if (p.type != PathPointSpec::Type::Conditional) return true;
  if (p.coordinate < 0) return false;
  const double q = kin.coordinateValue(p.coordinate);
  return p.lo - 1e-5 <= q && q <= p.hi + 1e-5;
}

template <class Source>
Vector3T<typename Source::Scalar> PathGeometry::localPosition(const Point& p,
                                                              const Source& src) const {
  using T = typename Source::Scalar;
  using std::max;
  using std::min;
  if (p.type != PathPointSpec::Type::Moving) return p.location.cast<T>();
  T q = 0.0;
  // A clamped q has no derivative: min/max pick the bound, a constant.
  if (p.coordinate >= 0) q = min(max(T(src.coordinate(p.coordinate)), T(p.lo)), T(p.hi));
  Vector3T<T> v;
  for (int k = 0; k < 3; ++k)
    v[k] = evalFunction(p.functions[k], p.componentHasCoordinate[k] ? q : T(0.0));
  return v;
}

Vector3d PathGeometry::localDerivative(const Point& p, const BodyKinematics& kin) const {
  Vector3d d = Vector3d::Zero();
  if (p.type != PathPointSpec::Type::Moving || p.coordinate < 0) return d;
  const double q = kin.coordinateValue(p.coordinate);  // unclamped, as OpenSim
  for (int k = 0; k < 3; ++k)
    if (p.componentHasCoordinate[k]) d[k] = p.functions[k].calcDerivative(1, q);
  return d;
}

template <class T>
bool PathGeometry::sameWrapObject(const EntryT<T>& a, const EntryT<T>& b) const {
  return a.pathWrap >= 0 && b.pathWrap >= 0 &&
         wraps_[a.pathWrap].object == wraps_[b.pathWrap].object;
}

template <class T>
const Vector3T<T>& PathGeometry::reportedGround(PathStateT<T>& st, const EntryT<T>& e) const {
  if (e.slot < 0) return e.ground;
  if (!st.reported[e.slot]) {
    st.reported[e.slot] = 1;
    st.reportedGround[e.slot] = e.ground;
  }
  return st.reportedGround[e.slot];
}

template <class T>
T PathGeometry::pathLength(PathStateT<T>& st) const {
  T L = 0.0;
  for (size_t i = 0; i + 1 < st.path.size(); ++i) {
    const EntryT<T>& a = st.path[i];
    const EntryT<T>& b = st.path[i + 1];
    if (sameWrapObject(a, b))
      L += b.arc;
    else
      L += (reportedGround(st, b) - reportedGround(st, a)).norm();
  }
  return L;
}

template <class Source>
typename Source::Scalar PathGeometry::evaluateLength(
    const Source& src, PathStateT<typename Source::Scalar>& st) const {
  using T = typename Source::Scalar;
  st.path.clear();
  for (int i = 0; i < static_cast<int>(points_.size()); ++i) {
    const Point& p = points_[i];
    if (!isActive(p, src.kin)) continue;
    EntryT<T> e;
    e.point = i;
    e.body = p.body;
    e.local = localPosition(p, src);
    e.ground = apply(src.pose(p.body), e.local);
    st.path.push_back(e);
  }
  applyWrapObjects(src, st);
  return pathLength(st);
}

double PathGeometry::calcLength(const BodyKinematics& kin, Workspace& ws) const {
  const double L = evaluateLength(DoubleSource{kin}, ws);
  ws.hasJacobian.assign(ws.path.size(), 0);
  if (ws.jacobians.size() < ws.path.size()) ws.jacobians.resize(ws.path.size());
  return L;
}

const Eigen::Matrix3Xd& PathGeometry::entryJacobian(const BodyKinematics& kin, Workspace& ws,
                                                    size_t i) const {
  MUSCO_ASSERT(ws.hasJacobian.size() == ws.path.size());  // calcLength first
  if (!ws.hasJacobian[i]) {
    ws.jacobians[i] = kin.stationJacobian(ws.path[i].body, ws.path[i].local);
    ws.hasJacobian[i] = 1;
  }
  return ws.jacobians[i];
}

template <class Source>
void PathGeometry::applyWrapObjects(const Source& src,
                                    PathStateT<typename Source::Scalar>& ws) const {
  using T = typename Source::Scalar;
  using std::abs;
  const BodyKinematics& kin = src.kin;
  const int W = static_cast<int>(wraps_.size());
  if (W == 0) return;
  ws.order.resize(W);
  ws.codes.assign(W, WrapCode::noWrap);
  ws.reportedGround.resize(2 * W);
  ws.reported.assign(2 * W, 0);
  for (int i = 0; i < W; ++i) ws.order[i] = i;
  const int maxIter = W < 2 ? 1 : 8;
  const bool singleWrap = W == 1;
  T lastLength = std::numeric_limits<double>::infinity();
  auto removeWrapPoints = [&ws](int pathWrap) {
    for (size_t j = 0; j < ws.path.size(); ++j)
      if (ws.path[j].pathWrap == pathWrap) {
        ws.path.erase(ws.path.begin() + j, ws.path.begin() + std::min(j + 2, ws.path.size()));
        return;
      }
  };
  auto findPoint = [&ws](int point) {
    for (size_t j = 0; j < ws.path.size(); ++j)
      if (ws.path[j].point == point) return static_cast<int>(j);
    return -1;
  };

  for (int kk = 0; kk < maxIter; ++kk) {
    for (int i = 0; i < W; ++i) {
      const int wi = ws.order[i];
      const Wrap& w = wraps_[wi];
      const WrapObject& obj = objects_[w.object];
      ws.codes[i] = WrapCode::noWrap;
      removeWrapPoints(wi);
      if (!obj.active()) continue;

      int first = -1, last = -1;
      for (int k = w.rangeStart; k <= w.rangeEnd; ++k)
        if (isActive(points_[k], kin)) {
          first = k;
          break;
        }
      for (int k = w.rangeEnd; k >= w.rangeStart; --k)
        if (isActive(points_[k], kin)) {
          last = k;
          break;
        }
      if (first < 0 || last < 0) return;  // OpenSim returns from applyWrapObjects here
      const int js = findPoint(first), je = findPoint(last);

      const auto X_GB = src.pose(obj.body());
      const auto X_GW = compose(X_GB, obj.poseInBody());
      const auto X_WG = inverse(X_GW);
      WrapResultT<T> best;
      int bestSegment = -1;
      T minExtra = std::numeric_limits<double>::infinity();
      for (int j = js; j < je; ++j) {
        const EntryT<T>& a = ws.path[j];
        const EntryT<T>& b = ws.path[j + 1];
        if (sameWrapObject(a, b)) continue;
        const WrapResultT<T> res = obj.template wrapLine<T>(
            apply(X_WG, a.ground), apply(X_WG, b.ground), singleWrap, w.method);
        ws.codes[i] = res.code;
        if (res.code == WrapCode::mandatoryWrap) {
          best = res;
          bestSegment = j;
          break;
        }
        if (res.code == WrapCode::wrapped) {
          // _calc_path_length_change: the segment ends as getLocationInGround reports them.
          const Vector3T<T> r1 = apply(X_GW, res.r1), r2 = apply(X_GW, res.r2);
          const Vector3T<T> pa = reportedGround(ws, a), pb = reportedGround(ws, b);
          const T extra = (pa - r1).norm() + res.arc + (r2 - pb).norm() - (pa - pb).norm();
          if (extra < minExtra) {
            minExtra = extra;
            best = res;
            bestSegment = j;
          }
        }
      }
      if (bestSegment < 0 || !best.hasSurface) continue;
      EntryT<T> e1, e2;
      e1.pathWrap = e2.pathWrap = wi;
      e1.body = e2.body = obj.body();
      e1.local = apply(obj.poseInBody(), best.r1);
      e2.local = apply(obj.poseInBody(), best.r2);
      e1.ground = apply(X_GB, e1.local);
      e2.ground = apply(X_GB, e2.local);
      e2.arc = best.arc;
      e1.slot = 2 * wi;
      e2.slot = 2 * wi + 1;
      ws.path.insert(ws.path.begin() + bestSegment + 1, {e1, e2});
    }

    const T L = pathLength(ws);
    if (abs(L - lastLength) < 0.0005) return;
    lastLength = L;

    if (kk == 0 && W > 1 && ws.codes[0] == WrapCode::noWrap &&
        ws.codes[1] == WrapCode::insideRadius) {
      ws.order[0] = 1;
      ws.order[1] = 0;
      removeWrapPoints(0);
    }
  }
}

double PathGeometry::calcLengtheningSpeed(const BodyKinematics& kin, Workspace& ws) const {
  const int n = numCoordinates_;
  Eigen::VectorXd& qdot = ws.qdot;
  qdot.resize(n);
  for (int k = 0; k < n; ++k) qdot[k] = kin.coordinateSpeed(k);
  auto velocity = [&](size_t i) -> Vector3d {
    const Entry& e = ws.path[i];
    Vector3d v = entryJacobian(kin, ws, i) * qdot;
    if (e.point >= 0) {
      const Point& p = points_[e.point];
      if (p.type == PathPointSpec::Type::Moving && p.coordinate >= 0)
        v += kin.poseInGround(e.body).linear() * localDerivative(p, kin) * qdot[p.coordinate];
    }
    return v;
  };
  double speed = 0.0;
  if (ws.path.empty()) return speed;
  Vector3d va = velocity(0);
  for (size_t i = 0; i + 1 < ws.path.size(); ++i) {
    const Vector3d vb = velocity(i + 1);
    const Vector3d d = reportedGround(ws, ws.path[i]) - reportedGround(ws, ws.path[i + 1]);
    const double dist = d.norm();
    if (dist < 2.2e-16)
      speed += (va - vb).norm();
    else
      speed += (va - vb).dot(d) / dist;
    va = vb;
  }
  return speed;
}

void PathGeometry::calcUnitTensionForce(const BodyKinematics& kin, Workspace& ws,
                                        Eigen::Ref<Eigen::VectorXd> tau) const {
  MUSCO_ASSERT(tau.size() == numCoordinates_);
  tau.setZero();
  for (size_t i = 0; i + 1 < ws.path.size(); ++i) {
    const Entry& a = ws.path[i];
    const Entry& b = ws.path[i + 1];
    if (a.body == b.body) continue;  // OpenSim skips these, moving-point terms included
    // The direction from the reported positions, the forces at the current stations.
    const Vector3d d = reportedGround(ws, b) - reportedGround(ws, a);
    const double dist = d.norm();
    const Vector3d e = dist < 1.8e-14 ? Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())
                                      : Vector3d(d / dist);
    tau.noalias() += (entryJacobian(kin, ws, i) - entryJacobian(kin, ws, i + 1)).transpose() * e;
    if (a.point >= 0) {
      const Point& p = points_[a.point];
      if (p.type == PathPointSpec::Type::Moving && p.coordinate >= 0)
        tau[p.coordinate] += (kin.poseInGround(a.body).linear() * localDerivative(p, kin)).dot(e);
    }
    if (b.point >= 0) {
      const Point& p = points_[b.point];
      if (p.type == PathPointSpec::Type::Moving && p.coordinate >= 0)
        tau[p.coordinate] -= (kin.poseInGround(b.body).linear() * localDerivative(p, kin)).dot(e);
    }
  }
}

void PathGeometry::calcMomentArms(const BodyKinematics& kin, Workspace& ws,
                                  Eigen::Ref<Eigen::VectorXd> r,
                                  const Eigen::MatrixXd* coupling) const {
  Eigen::VectorXd& tau = ws.tau;
  tau.resize(numCoordinates_);
  calcUnitTensionForce(kin, ws, tau);
  if (coupling) {
    r.noalias() = coupling->transpose() * tau;
  } else {
    const Eigen::MatrixXd C = kin.coordinateCoupling();
    r.noalias() = C.transpose() * tau;
  }
}

bool PathGeometry::isRigidMotion(Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& dq) const {
  for (const Point& p : points_)
    if (p.type == PathPointSpec::Type::Moving && p.coordinate >= 0 && dq[p.coordinate] != 0.0)
      return false;
  // relativeFields · δq: the differences of the rigid fields (ω_b, v0_b) from the first body's;
  // the bound is far below any moment arm of interest and far above the Jacobians' rounding.
  constexpr double kTolerance = 1e-12;
  ws.relativeField.setZero(ws.relativeFields.rows());
  for (Eigen::Index k = 0; k < dq.size(); ++k)
    if (dq[k] != 0.0) ws.relativeField.noalias() += dq[k] * ws.relativeFields.col(k);
  return ws.relativeField.size() == 0 || ws.relativeField.cwiseAbs().maxCoeff() <= kTolerance;
}

void PathGeometry::calcLengthDerivatives(const BodyKinematics& kin, Workspace& ws,
                                         const Eigen::MatrixXd& directions,
                                         Eigen::Ref<Eigen::VectorXd> dL,
                                         FrameJacobianCache* shared) const {
  MUSCO_ASSERT(directions.rows() == numCoordinates_ && dL.size() == directions.cols());
  FrameJacobianCache& cache = shared ? *shared : ws.frameJacobians;
  if (!shared) cache.reset(numBodies_);
  ws.bodyJacobians.resize(bodies_.size());
  ws.dualPoses.resize(numBodies_);
  ws.dualCoordinates.resize(numCoordinates_);
  // The motion of body b is the rigid field v(x) = v0_b + ω_b × x, v0_b = v_b + p_b × ω_b the
  // velocity of the point at G's origin; the path moves as one body iff all (ω_b, v0_b) agree.
  ws.relativeFields.resize(6 * (static_cast<Eigen::Index>(bodies_.size()) - 1), numCoordinates_);
  Eigen::Matrix<double, 6, Eigen::Dynamic> first, field(6, numCoordinates_);
  for (size_t i = 0; i < bodies_.size(); ++i) {
    ws.bodyJacobians[i] = &cache.get(kin, bodies_[i]);
    const FrameJacobianCache::Jacobian& J = *ws.bodyJacobians[i];
    const Eigen::Vector3d p = kin.poseInGround(bodies_[i]).translation();
    field.topRows<3>() = J.topRows<3>();
    for (int k = 0; k < numCoordinates_; ++k)
      field.block<3, 1>(3, k) = J.block<3, 1>(3, k) + p.cross(J.block<3, 1>(0, k));
    if (i == 0)
      first = field;
    else
      ws.relativeFields.middleRows<6>(6 * (i - 1)) = field - first;
  }
  dL.setZero();
  const auto evaluateLanes = [&] {
    // X_GB(ε) = (R + Σ_l ε_l [ω_l]× R, p + Σ_l ε_l v_l), q(ε) = q + Σ_l ε_l δq_l.
    for (size_t i = 0; i < bodies_.size(); ++i) {
      const int b = bodies_[i];
      const Eigen::Isometry3d X = kin.poseInGround(b);
      DualPose& P = ws.dualPoses[b];
      P.R = X.linear().cast<DualL>();
      P.p = X.translation().cast<DualL>();
      for (size_t l = 0; l < ws.lanes.size(); ++l) {
        const Eigen::Matrix<double, 6, 1> V = *ws.bodyJacobians[i] * directions.col(ws.lanes[l]);
        Eigen::Matrix3d W;  // [ω]×
        W << 0, -V[2], V[1], V[2], 0, -V[0], -V[1], V[0], 0;
        const Eigen::Matrix3d dR = W * X.linear();
        for (int r = 0; r < 3; ++r) {
          P.p[r].d[l] = V[3 + r];
          for (int c = 0; c < 3; ++c) P.R(r, c).d[l] = dR(r, c);
        }
      }
    }
    for (int k = 0; k < numCoordinates_; ++k) {
      DualL& q = ws.dualCoordinates[k];
      q = DualL(kin.coordinateValue(k));
      for (size_t l = 0; l < ws.lanes.size(); ++l) q.d[l] = directions(k, ws.lanes[l]);
    }
    const DualL L = evaluateLength(DualSource{kin, ws.dualPoses, ws.dualCoordinates}, ws.dual);
    for (size_t l = 0; l < ws.lanes.size(); ++l) dL[ws.lanes[l]] = L.d[l];
    ws.lanes.clear();
  };
  ws.lanes.clear();
  for (Eigen::Index j = 0; j < directions.cols(); ++j) {
    if (directions.col(j).isZero(0.0) || isRigidMotion(ws, directions.col(j))) continue;
    ws.lanes.push_back(static_cast<int>(j));
    if (static_cast<int>(ws.lanes.size()) == kDualLanes) evaluateLanes();
  }
  if (!ws.lanes.empty()) evaluateLanes();
}

void PathGeometry::calcLengthDerivativeMomentArms(const BodyKinematics& kin, Workspace& ws,
                                                  Eigen::Ref<Eigen::VectorXd> r,
                                                  const Eigen::MatrixXd* coupling,
                                                  FrameJacobianCache* shared) const {
  MUSCO_ASSERT(r.size() == numCoordinates_);
  if (!coupling) {
    ws.directions = kin.coordinateCoupling();
    coupling = &ws.directions;
  }
  calcLengthDerivatives(kin, ws, *coupling, r, shared);
  r = -r;
}

double PathGeometry::calcLengthRate(const BodyKinematics& kin, Workspace& ws) const {
  ws.directions.resize(numCoordinates_, 1);
  for (int k = 0; k < numCoordinates_; ++k) ws.directions(k, 0) = kin.coordinateSpeed(k);
  ws.derivatives.resize(1);
  calcLengthDerivatives(kin, ws, ws.directions, ws.derivatives);
  return ws.derivatives[0];
}

}  // namespace musco
