#include "model/path_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace musco {

using Eigen::Vector3d;

namespace {
Vector3d toVector(const Vec3d& v) { return Vector3d(v[0], v[1], v[2]); }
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
  return ws;
}

bool PathGeometry::isActive(const Point& p, const BodyKinematics& kin) const {
  if (p.type != PathPointSpec::Type::Conditional) return true;
  if (p.coordinate < 0) return false;
  const double q = kin.coordinateValue(p.coordinate);
  return p.lo - 1e-5 <= q && q <= p.hi + 1e-5;
}

Vector3d PathGeometry::localPosition(const Point& p, const BodyKinematics& kin) const {
  if (p.type != PathPointSpec::Type::Moving) return p.location;
  double q = 0.0;
  if (p.coordinate >= 0) q = std::min(std::max(kin.coordinateValue(p.coordinate), p.lo), p.hi);
  Vector3d v;
  for (int k = 0; k < 3; ++k)
    v[k] = p.functions[k].calcValue(p.componentHasCoordinate[k] ? q : 0.0);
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

bool PathGeometry::sameWrapObject(const Entry& a, const Entry& b) const {
  return a.pathWrap >= 0 && b.pathWrap >= 0 &&
         wraps_[a.pathWrap].object == wraps_[b.pathWrap].object;
}

const Vector3d& PathGeometry::reportedGround(Workspace& ws, const Entry& e) const {
  if (e.slot < 0) return e.ground;
  if (!ws.reported[e.slot]) {
    ws.reported[e.slot] = 1;
    ws.reportedGround[e.slot] = e.ground;
  }
  return ws.reportedGround[e.slot];
}

double PathGeometry::pathLength(Workspace& ws) const {
  double L = 0.0;
  for (size_t i = 0; i + 1 < ws.path.size(); ++i) {
    const Entry& a = ws.path[i];
    const Entry& b = ws.path[i + 1];
    if (sameWrapObject(a, b))
      L += b.arc;
    else
      L += (reportedGround(ws, b) - reportedGround(ws, a)).norm();
  }
  return L;
}

double PathGeometry::calcLength(const BodyKinematics& kin, Workspace& ws) const {
  ws.path.clear();
  for (int i = 0; i < static_cast<int>(points_.size()); ++i) {
    const Point& p = points_[i];
    if (!isActive(p, kin)) continue;
    Entry e;
    e.point = i;
    e.body = p.body;
    e.local = localPosition(p, kin);
    e.ground = kin.poseInGround(p.body) * e.local;
    ws.path.push_back(e);
  }
  applyWrapObjects(kin, ws);
  ws.hasJacobian.assign(ws.path.size(), 0);
  if (ws.jacobians.size() < ws.path.size()) ws.jacobians.resize(ws.path.size());
  return pathLength(ws);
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

void PathGeometry::applyWrapObjects(const BodyKinematics& kin, Workspace& ws) const {
  const int W = static_cast<int>(wraps_.size());
  if (W == 0) return;
  ws.order.resize(W);
  ws.codes.assign(W, WrapCode::noWrap);
  ws.reportedGround.resize(2 * W);
  ws.reported.assign(2 * W, 0);
  for (int i = 0; i < W; ++i) ws.order[i] = i;
  const int maxIter = W < 2 ? 1 : 8;
  const bool singleWrap = W == 1;
  double lastLength = std::numeric_limits<double>::infinity();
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

      const Eigen::Isometry3d X_GB = kin.poseInGround(obj.body());
      const Eigen::Isometry3d X_GW = X_GB * obj.poseInBody();
      const Eigen::Isometry3d X_WG = X_GW.inverse();
      WrapResult best;
      int bestSegment = -1;
      double minExtra = std::numeric_limits<double>::infinity();
      for (int j = js; j < je; ++j) {
        const Entry& a = ws.path[j];
        const Entry& b = ws.path[j + 1];
        if (sameWrapObject(a, b)) continue;
        const WrapResult res = obj.wrapLine(X_WG * a.ground, X_WG * b.ground, singleWrap, w.method);
        ws.codes[i] = res.code;
        if (res.code == WrapCode::mandatoryWrap) {
          best = res;
          bestSegment = j;
          break;
        }
        if (res.code == WrapCode::wrapped) {
          // _calc_path_length_change: the segment ends as getLocationInGround reports them.
          const Vector3d r1 = X_GW * res.r1, r2 = X_GW * res.r2;
          const Vector3d pa = reportedGround(ws, a), pb = reportedGround(ws, b);
          const double extra = (pa - r1).norm() + res.arc + (r2 - pb).norm() - (pa - pb).norm();
          if (extra < minExtra) {
            minExtra = extra;
            best = res;
            bestSegment = j;
          }
        }
      }
      if (bestSegment < 0 || !best.hasSurface) continue;
      Entry e1, e2;
      e1.pathWrap = e2.pathWrap = wi;
      e1.body = e2.body = obj.body();
      e1.local = obj.poseInBody() * best.r1;
      e2.local = obj.poseInBody() * best.r2;
      e1.ground = X_GB * e1.local;
      e2.ground = X_GB * e2.local;
      e2.arc = best.arc;
      e1.slot = 2 * wi;
      e2.slot = 2 * wi + 1;
      ws.path.insert(ws.path.begin() + bestSegment + 1, {e1, e2});
    }

    const double L = pathLength(ws);
    if (std::abs(L - lastLength) < 0.0005) return;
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

}  // namespace musco
