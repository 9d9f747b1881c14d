#include "io/model_summary.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace musco {

namespace {

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string vec(const Vec3d& v) {
  return "(" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + ")";
}

}  // namespace

const char* jointTypeName(JointSpec::Type type) {
  switch (type) {
    case JointSpec::Type::Custom:
      return "CustomJoint";
    case JointSpec::Type::Pin:
      return "PinJoint";
    case JointSpec::Type::Weld:
      return "WeldJoint";
    case JointSpec::Type::Universal:
      return "UniversalJoint";
    case JointSpec::Type::Ball:
      return "BallJoint";
    case JointSpec::Type::Planar:
      return "PlanarJoint";
    case JointSpec::Type::Slider:
      return "SliderJoint";
    case JointSpec::Type::Free:
      return "FreeJoint";
  }
  return "?";
}

const char* motionTypeName(CoordinateSpec::MotionType type) {
  switch (type) {
    case CoordinateSpec::MotionType::Rotational:
      return "rotational";
    case CoordinateSpec::MotionType::Translational:
      return "translational";
    case CoordinateSpec::MotionType::Coupled:
      return "coupled";
  }
  return "?";
}

const char* muscleTypeName(MuscleSpec::Type type) {
  switch (type) {
    case MuscleSpec::Type::Millard2012Equilibrium:
      return "Millard2012EquilibriumMuscle";
    case MuscleSpec::Type::Thelen2003:
      return "Thelen2003Muscle";
    case MuscleSpec::Type::DeGrooteFregly2016:
      return "DeGrooteFregly2016Muscle";
  }
  return "?";
}

const char* actuatorTypeName(ActuatorSpec::Type type) {
  switch (type) {
    case ActuatorSpec::Type::Coordinate:
      return "CoordinateActuator";
    case ActuatorSpec::Type::Point:
      return "PointActuator";
    case ActuatorSpec::Type::Torque:
      return "TorqueActuator";
  }
  return "?";
}

const char* wrapTypeName(WrapObjectSpec::Type type) {
  switch (type) {
    case WrapObjectSpec::Type::Cylinder:
      return "WrapCylinder";
    case WrapObjectSpec::Type::Sphere:
      return "WrapSphere";
    case WrapObjectSpec::Type::Ellipsoid:
      return "WrapEllipsoid";
    case WrapObjectSpec::Type::Torus:
      return "WrapTorus";
  }
  return "?";
}

void printModelSummary(const ModelSpec& spec, std::ostream& out) {
  const auto bodyName = [&](int b) { return spec.bodies.at(b).name; };
  const auto coordName = [&](int c) {
    return c < 0 ? std::string("-") : spec.coordinates.at(c).name;
  };
  out << "Model '" << spec.name << "' (" << spec.file << ", document version "
      << spec.documentVersion << ")\n";
  out << "gravity " << vec(spec.gravity) << " m/s^2\n";

  out << "\nBodies (" << spec.bodies.size() << "):\n";
  for (const BodySpec& b : spec.bodies) {
    out << "  " << b.name << "  mass " << num(b.mass) << " kg";
    if (!b.inertiaNote.empty()) out << "  " << b.inertiaNote;
    out << "\n";
  }

  out << "\nJoints (" << spec.joints.size() << ", tree order):\n";
  for (const JointSpec& j : spec.joints)
    out << "  " << j.name << "  " << jointTypeName(j.type) << "  " << bodyName(j.parentBody)
        << " -> " << bodyName(j.childBody) << "\n";

  out << "\nCoordinates (" << spec.coordinates.size() << ", tree order):\n";
  for (const CoordinateSpec& q : spec.coordinates) {
    const char* unit = q.motionType == CoordinateSpec::MotionType::Rotational ? "rad" : "m";
    out << "  " << q.name << "  " << motionTypeName(q.motionType) << " (" << unit << ")  default "
        << num(q.defaultValue) << "  range [" << num(q.range[0]) << ", " << num(q.range[1]) << "]";
    if (q.locked) out << "  locked";
    if (q.clamped) out << "  clamped";
    if (q.prescribed) out << "  prescribed";
    out << "  joint " << spec.joints.at(q.joint).name << "\n";
  }

  out << "\nMuscles (" << spec.muscles.size() << "):\n";
  for (const MuscleSpec& m : spec.muscles) {
    out << "  " << m.name << "  " << muscleTypeName(m.type) << "  Fmax " << num(m.maxIsometricForce)
        << " N  lopt " << num(m.optimalFiberLength) << " m  lTs " << num(m.tendonSlackLength)
        << " m  tendon " << (m.ignoreTendonCompliance ? "rigid" : "compliant") << "  pennation "
        << num(m.pennationAngleAtOptimal) << " rad  ";
    if (m.functionBasedPath) {
      const FunctionBasedPathSpec& f = *m.functionBasedPath;
      out << "FunctionBasedPath: polynomial of order " << f.length.order << " in";
      for (std::size_t i = 0; i < f.coordinates.size(); ++i)
        out << (i == 0 ? " " : ", ")
            << (f.coordinates[i] >= 0 ? coordName(f.coordinates[i])
                                      : "(welded) " + num(f.frozenValues[i]));
    } else {
      out << "GeometryPath " << m.path.points.size() << " points, " << m.path.wraps.size()
          << " wraps";
    }
    out << "  controls [" << num(m.minControl) << ", " << num(m.maxControl) << "]";
    if (!m.appliesForce) out << "  disabled";
    out << "\n";
  }

  out << "\nActuators (" << spec.actuators.size() << "):\n";
  for (const ActuatorSpec& a : spec.actuators) {
    out << "  " << a.name << "  " << actuatorTypeName(a.type);
    if (a.type == ActuatorSpec::Type::Coordinate) out << " on " << coordName(a.coordinate);
    if (a.type == ActuatorSpec::Type::Point) out << " on " << bodyName(a.body);
    if (a.type == ActuatorSpec::Type::Torque)
      out << " " << bodyName(a.bodyA) << "/" << bodyName(a.bodyB);
    out << "  optimal force " << num(a.optimalForce) << "  controls [" << num(a.minControl) << ", "
        << num(a.maxControl) << "]";
    if (!a.appliesForce) out << "  disabled";
    out << "\n";
  }
  for (const CoordinateLimitForceSpec& f : spec.limitForces)
    out << "  " << f.name << "  CoordinateLimitForce on " << coordName(f.coordinate) << "  limits ["
        << num(f.lowerLimit) << ", " << num(f.upperLimit) << "] (user units)\n";

  out << "\nConstraints (" << spec.couplers.size() << "):\n";
  for (const CouplerSpec& c : spec.couplers) {
    out << "  " << c.name << "  CoordinateCouplerConstraint  " << coordName(c.dependentCoordinate)
        << " = " << num(c.scaleFactor) << " * f(";
    for (std::size_t i = 0; i < c.independentCoordinates.size(); ++i)
      out << (i ? ", " : "") << coordName(c.independentCoordinates[i]);
    out << ")" << (c.enforced ? "" : "  disabled") << "\n";
  }

  out << "\nWrap objects (" << spec.wrapObjects.size() << "):\n";
  for (const WrapObjectSpec& w : spec.wrapObjects) {
    out << "  " << w.name << "  " << wrapTypeName(w.type) << " on " << bodyName(w.body);
    switch (w.type) {
      case WrapObjectSpec::Type::Cylinder:
        out << "  radius " << num(w.radius) << "  length " << num(w.length);
        break;
      case WrapObjectSpec::Type::Sphere:
        out << "  radius " << num(w.radius);
        break;
      case WrapObjectSpec::Type::Ellipsoid:
        out << "  dimensions " << vec(w.dimensions);
        break;
      case WrapObjectSpec::Type::Torus:
        out << "  radii " << num(w.innerRadius) << ", " << num(w.outerRadius);
        break;
    }
    out << "  quadrant " << w.quadrant << (w.active ? "" : "  inactive") << "\n";
  }

  out << "\nSkipped (" << spec.skipped.size() << "):\n";
  for (const std::string& s : spec.skipped) out << "  " << s << "\n";
}

}  // namespace musco
