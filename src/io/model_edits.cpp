#include "io/model_edits.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "common/error.hpp"
#include "io/force_set_reader.hpp"
#include "io/model_summary.hpp"

namespace musco {

namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 identity() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

Vec3d mul(const Mat3& a, const Vec3d& v) {
  Vec3d r{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[i] += a[i][k] * v[k];
  return r;
}

/// Rotation by `angle` about the unit vector along `axis` (Rodrigues).
Mat3 rotation(const Vec3d& axis, double angle) {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double x = axis[0] / n, y = axis[1] / n, z = axis[2] / n;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return {{{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
           {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
           {t * x * z - s * y, t * y * z + s * x, t * z * z + c}}};
}

/// Body-fixed X-Y-Z: R = Rx(a)·Ry(b)·Rz(c).
Mat3 fromXYZ(const Vec3d& e) {
  return mul(mul(rotation({1, 0, 0}, e[0]), rotation({0, 1, 0}, e[1])), rotation({0, 0, 1}, e[2]));
}

Vec3d toXYZ(const Mat3& r) {
  const double b = std::asin(std::clamp(r[0][2], -1.0, 1.0));
  return {std::atan2(-r[1][2], r[2][2]), b, std::atan2(-r[0][1], r[0][0])};
}

/// Constant, Linear, Polynomial and Multiplier of those; splines are evaluated in signal/.
std::optional<double> evalSimple(const FunctionSpec& f, double x) {
  switch (f.type) {
    case FunctionSpec::Type::Constant:
      return f.value;
    case FunctionSpec::Type::Linear:
      return f.coefficients[0] * x + f.coefficients[1];
    case FunctionSpec::Type::Polynomial: {
      double v = 0;
      for (double c : f.coefficients) v = v * x + c;
      return v;
    }
    case FunctionSpec::Type::Multiplier: {
      const std::optional<double> v = evalSimple(f.inner.at(0), x);
      return v ? std::optional<double>(f.scale * *v) : std::nullopt;
    }
    default:
      return std::nullopt;
  }
}

const char* functionName(FunctionSpec::Type t) {
  switch (t) {
    case FunctionSpec::Type::SimmSpline:
      return "SimmSpline";
    case FunctionSpec::Type::NaturalCubicSpline:
      return "NaturalCubicSpline";
    case FunctionSpec::Type::GCVSpline:
      return "GCVSpline";
    case FunctionSpec::Type::PiecewiseLinear:
      return "PiecewiseLinearFunction";
    default:
      return "function";
  }
}

/// X_FM of joint `j` at its coordinates' default values.
void transformAtDefault(const ModelSpec& spec, const JointSpec& j, Mat3& R, Vec3d& p) {
  std::vector<double> q;
  for (int c : j.coordinates) q.push_back(spec.coordinates[c].defaultValue);
  R = identity();
  p = {0, 0, 0};
  switch (j.type) {
    case JointSpec::Type::Weld:
      break;
    case JointSpec::Type::Pin:
      R = rotation({0, 0, 1}, q[0]);
      break;
    case JointSpec::Type::Slider:
      p = {q[0], 0, 0};
      break;
    case JointSpec::Type::Universal:
      R = mul(rotation({1, 0, 0}, q[0]), rotation({0, 1, 0}, q[1]));
      break;
    case JointSpec::Type::Ball:
      R = fromXYZ({q[0], q[1], q[2]});
      break;
    case JointSpec::Type::Planar:
      R = rotation({0, 0, 1}, q[0]);
      p = {q[1], q[2], 0};
      break;
    case JointSpec::Type::Free:
      R = fromXYZ({q[0], q[1], q[2]});
      p = {q[3], q[4], q[5]};
      break;
    case JointSpec::Type::Custom:
      for (int k = 0; k < 6; ++k) {
        const TransformAxisSpec& axis = j.spatialTransform[k];
        const double x =
            axis.coordinates.empty() ? 0.0 : spec.coordinates[axis.coordinates[0]].defaultValue;
        const std::optional<double> v = evalSimple(axis.function, x);
        if (!v)
          throw InputError("weldJoints: cannot weld joint '" + j.name + "': its axis " +
                           std::to_string(k + 1) + " uses a " + functionName(axis.function.type) +
                           ", which model edits cannot evaluate");
        if (*v == 0.0) continue;
        if (k < 3)
          R = mul(R, rotation(axis.axis, *v));
        else
          for (int i = 0; i < 3; ++i) p[i] += *v * axis.axis[i];
      }
      break;
  }
}

bool isIdentity(const Mat3& R, const Vec3d& p) { return R == identity() && p == Vec3d{0, 0, 0}; }

/// Freezes every reference to a removed coordinate at its default; -1 entries of `map` mark
/// removed coordinates, others give the new index.
void freezeReferences(ModelSpec& spec, const std::vector<int>& map) {
  const auto removed = [&](int c) { return c >= 0 && map[c] < 0; };
  const auto renumber = [&](int& c) {
    if (c >= 0) c = map[c];
  };
  for (MuscleSpec& m : spec.muscles) {
    for (PathPointSpec& pt : m.path.points) {
      if (pt.type == PathPointSpec::Type::Conditional && removed(pt.coordinate)) {
        const double q = spec.coordinates[pt.coordinate].defaultValue;
        const bool active = pt.range[0] - 1e-5 <= q && q <= pt.range[1] + 1e-5;
        if (active) pt.type = PathPointSpec::Type::Fixed;
        pt.coordinate = -1;  // Fixed, or a Conditional that is never active
      }
      if (pt.type == PathPointSpec::Type::Moving) {
        for (int k = 0; k < 3; ++k) {
          const int c = pt.movingCoordinate[k];
          if (!removed(c)) continue;
          const CoordinateSpec& q = spec.coordinates[c];
          const double x = std::clamp(q.defaultValue, q.range[0], q.range[1]);
          pt.movingCoordinate[k] = -1;  // evaluates at 0
          if (x == 0.0) continue;
          const std::optional<double> v = evalSimple(pt.movingFunction[k], x);
          if (!v)
            throw InputError("weldJoints: muscle '" + m.name + "' point '" + pt.name +
                             "' moves with the welded coordinate '" + q.name +
                             "' through a spline, which model edits cannot evaluate at its "
                             "default value");
          pt.movingFunction[k] = FunctionSpec{};
          pt.movingFunction[k].value = *v;
        }
      }
      renumber(pt.coordinate);
      for (int& c : pt.movingCoordinate) renumber(c);
    }
  }
  std::vector<CouplerSpec> couplers;
  for (CouplerSpec& c : spec.couplers) {
    const bool independentRemoved =
        std::any_of(c.independentCoordinates.begin(), c.independentCoordinates.end(), removed);
    if (removed(c.dependentCoordinate)) {
      spec.skipped.push_back("CoordinateCouplerConstraint '" + c.name +
                             "' (removed: its dependent coordinate was welded)");
      continue;
    }
    if (independentRemoved)
      throw InputError("weldJoints: coupler '" + c.name + "' drives '" +
                       spec.coordinates[c.dependentCoordinate].name +
                       "' from a welded coordinate; weld that joint too");
    renumber(c.dependentCoordinate);
    for (int& q : c.independentCoordinates) renumber(q);
    couplers.push_back(std::move(c));
  }
  spec.couplers = std::move(couplers);
  std::vector<ActuatorSpec> actuators;
  for (ActuatorSpec& a : spec.actuators) {
    if (a.type == ActuatorSpec::Type::Coordinate && removed(a.coordinate)) {
      spec.skipped.push_back("CoordinateActuator '" + a.name +
                             "' (removed: its coordinate was welded)");
      continue;
    }
    renumber(a.coordinate);
    actuators.push_back(a);
  }
  spec.actuators = std::move(actuators);
  std::vector<CoordinateLimitForceSpec> limits;
  for (CoordinateLimitForceSpec& f : spec.limitForces) {
    if (removed(f.coordinate)) {
      spec.skipped.push_back("CoordinateLimitForce '" + f.name +
                             "' (removed: its coordinate was welded)");
      continue;
    }
    renumber(f.coordinate);
    limits.push_back(f);
  }
  spec.limitForces = std::move(limits);
  for (JointSpec& j : spec.joints) {
    for (int& c : j.coordinates) renumber(c);
    for (TransformAxisSpec& axis : j.spatialTransform)
      for (int& c : axis.coordinates) renumber(c);
  }
}

}  // namespace

void weldJoints(ModelSpec& spec, const std::vector<std::string>& jointNames) {
  std::vector<int> map(spec.coordinates.size());
  for (std::size_t c = 0; c < map.size(); ++c) map[c] = static_cast<int>(c);
  bool any = false;
  for (const std::string& name : jointNames) {
    const auto it = std::find_if(spec.joints.begin(), spec.joints.end(),
                                 [&](const JointSpec& j) { return j.name == name; });
    if (it == spec.joints.end())
      throw InputError("weldJoints: the model has no joint named '" + name + "'");
    JointSpec& j = *it;
    if (j.type == JointSpec::Type::Weld) continue;
    Mat3 R;
    Vec3d p;
    transformAtDefault(spec, j, R, p);
    if (!isIdentity(R, p)) {
      const Mat3 RPF = fromXYZ(j.parentOffset.orientation);
      const Vec3d d = mul(RPF, p);
      for (int i = 0; i < 3; ++i) j.parentOffset.translation[i] += d[i];
      j.parentOffset.orientation = toXYZ(mul(RPF, R));
    }
    for (int c : j.coordinates) map[c] = -1;
    j.type = JointSpec::Type::Weld;
    j.coordinates.clear();
    j.spatialTransform = JointSpec{}.spatialTransform;
    any = true;
  }
  if (!any) return;
  int next = 0;
  for (int& m : map)
    if (m >= 0) m = next++;
  freezeReferences(spec, map);
  std::vector<CoordinateSpec> coordinates;
  for (std::size_t c = 0; c < map.size(); ++c)
    if (map[c] >= 0) coordinates.push_back(spec.coordinates[c]);
  spec.coordinates = std::move(coordinates);
}

void removeMuscles(ModelSpec& spec, const std::vector<std::string>& muscleNames) {
  for (const std::string& name : muscleNames) {
    const auto it = std::find_if(spec.muscles.begin(), spec.muscles.end(),
                                 [&](const MuscleSpec& m) { return m.name == name; });
    if (it == spec.muscles.end())
      throw InputError("removeMuscles: the model has no muscle named '" + name + "'");
    spec.muscles.erase(it);
  }
}

std::string reserveActuatorName(const ModelSpec& spec, int coordinate) {
  const CoordinateSpec& q = spec.coordinates.at(coordinate);
  return "reserve_jointset_" + spec.joints.at(q.joint).name + "_" + q.name;
}

void addReserveActuators(ModelSpec& spec, double optimalForce, std::optional<double> bound) {
  if (!(optimalForce > 0))
    throw InputError("addReserveActuators: the optimal force must be positive, got " +
                     std::to_string(optimalForce));
  if (bound && !(*bound > 0))
    throw InputError("addReserveActuators: the bound must be positive, got " +
                     std::to_string(*bound));
  std::set<int> dependent;
  for (const CouplerSpec& c : spec.couplers)
    if (c.enforced) dependent.insert(c.dependentCoordinate);
  std::set<std::string> names;
  for (const ActuatorSpec& a : spec.actuators) names.insert(a.name);
  const double inf = std::numeric_limits<double>::infinity();
  for (int c = 0; c < static_cast<int>(spec.coordinates.size()); ++c) {
    if (spec.coordinates[c].locked || dependent.count(c)) continue;
    ActuatorSpec a;
    a.name = reserveActuatorName(spec, c);
    if (names.count(a.name))
      throw InputError("addReserveActuators: the model already has an actuator named '" + a.name +
                       "'");
    a.type = ActuatorSpec::Type::Coordinate;
    a.coordinate = c;
    a.optimalForce = optimalForce;
    a.minControl = bound ? -*bound : -inf;
    a.maxControl = bound ? *bound : inf;
    spec.actuators.push_back(a);
  }
}

void appendActuators(ModelSpec& spec, const std::string& forceSetXmlPath) {
  std::vector<ActuatorSpec> added = readForceSetActuators(forceSetXmlPath, spec, spec.skipped);
  std::set<std::string> names;
  for (const ActuatorSpec& a : spec.actuators) names.insert(a.name);
  for (const ActuatorSpec& a : added) {
    if (!names.insert(a.name).second)
      throw InputError(forceSetXmlPath, std::string(actuatorTypeName(a.type)) + " '" + a.name + "'",
                       "the model already has an actuator of this name");
    spec.actuators.push_back(a);
  }
}

}  // namespace musco
