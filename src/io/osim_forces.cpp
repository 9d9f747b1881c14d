// ForceSet entries: CoordinateActuator, PointActuator, TorqueActuator, CoordinateLimitForce;
// muscles are in osim_muscles.cpp. Anything else is listed in ModelSpec::skipped (a force is
// never dropped silently). Defaults (OpenSim's constructProperties): optimal_force 1,
// min/max_control ±∞; PointActuator point 0, point_is_global false, direction (−1, 0, 0),
// force_is_global false; TorqueActuator torque_is_global true; CoordinateLimitForce upper and
// lower stiffness 1, limits 0, damping 0.001, transition 0.1.
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "io/osim_context.hpp"

namespace musco::internal {

bool readMuscle(const OsimContext& ctx, pugi::xml_node element, MuscleSpec& out);  // osim_muscles

namespace {

void readControls(const OsimContext& ctx, pugi::xml_node a, double& minControl,
                  double& maxControl) {
  minControl = ctx.xml.getDouble(a, "min_control", minControl);
  maxControl = ctx.xml.getDouble(a, "max_control", maxControl);
  if (std::isnan(minControl) || std::isnan(maxControl))
    ctx.xml.fail(a, "min_control and max_control must be numbers");
  if (minControl > maxControl) ctx.xml.fail(a, "min_control exceeds max_control");
}

/// 4.x `socket_<name>` or the property `<name>` naming a body.
int bodyProperty(const OsimContext& ctx, pugi::xml_node a, const std::string& name) {
  pugi::xml_node n = a.child(("socket_" + name).c_str());
  if (!n) n = a.child(name.c_str());
  if (!n) ctx.xml.fail(a, "missing <" + name + ">");
  return ctx.body(a, textOf(n), name);
}

CoordinateLimitForceSpec readLimitForce(const OsimContext& ctx, pugi::xml_node f) {
  const XmlFile& xml = ctx.xml;
  CoordinateLimitForceSpec s;
  s.name = f.attribute("name").value();
  s.appliesForce = ctx.enabled(f, "appliesForce");
  pugi::xml_node c = f.child("coordinate");
  if (!c) c = f.child("socket_coordinate");
  if (!c) xml.fail(f, "missing <coordinate>");
  s.coordinate = ctx.coordinate(f, textOf(c), c.name());
  if (s.coordinate < 0) xml.fail(f, "<coordinate> is empty: expected a coordinate name");
  s.upperStiffness = xml.getDouble(f, "upper_stiffness", s.upperStiffness);
  s.upperLimit = xml.getDouble(f, "upper_limit", s.upperLimit);
  s.lowerStiffness = xml.getDouble(f, "lower_stiffness", s.lowerStiffness);
  s.lowerLimit = xml.getDouble(f, "lower_limit", s.lowerLimit);
  s.damping = xml.getDouble(f, "damping", s.damping);
  s.transition = xml.getDouble(f, "transition", s.transition);
  s.computeDissipationEnergy =
      xml.getBool(f, "compute_dissipation_energy", s.computeDissipationEnergy);
  return s;
}

}  // namespace

bool readActuator(const OsimContext& ctx, pugi::xml_node a, ActuatorSpec& out) {
  const XmlFile& xml = ctx.xml;
  const std::string tag = a.name();
  ActuatorSpec s;
  s.name = a.attribute("name").value();
  if (tag == "CoordinateActuator") {
    s.type = ActuatorSpec::Type::Coordinate;
    pugi::xml_node c = a.child("coordinate");
    if (!c) c = a.child("socket_coordinate");
    if (!c) xml.fail(a, "missing <coordinate>");
    s.coordinate = ctx.coordinate(a, textOf(c), c.name());
    if (s.coordinate < 0) xml.fail(a, "<coordinate> is empty: expected a coordinate name");
  } else if (tag == "PointActuator") {
    s.type = ActuatorSpec::Type::Point;
    s.body = bodyProperty(ctx, a, "body");
    s.point = xml.getVec3(a, "point", {0, 0, 0});
    s.pointIsGlobal = xml.getBool(a, "point_is_global", false);
    s.direction = xml.getVec3(a, "direction", {-1, 0, 0});
    s.forceIsGlobal = xml.getBool(a, "force_is_global", false);
  } else if (tag == "TorqueActuator") {
    s.type = ActuatorSpec::Type::Torque;
    s.bodyA = bodyProperty(ctx, a, "bodyA");
    s.bodyB = bodyProperty(ctx, a, "bodyB");
    s.axis = xml.getVec3(a, "axis", s.axis);
    s.torqueIsGlobal = xml.getBool(a, "torque_is_global", true);
  } else {
    return false;
  }
  if (s.name.empty()) xml.fail(a, "an actuator needs a name");
  s.appliesForce = ctx.enabled(a, "appliesForce");
  s.optimalForce = xml.getDouble(a, "optimal_force", 1.0);
  s.minControl = -std::numeric_limits<double>::infinity();
  s.maxControl = std::numeric_limits<double>::infinity();
  readControls(ctx, a, s.minControl, s.maxControl);
  out = s;
  return true;
}

void readForces(OsimContext& ctx, pugi::xml_node model) {
  ModelSpec& spec = ctx.spec;
  std::map<std::string, int> names;  // name → line: output columns and reserves key on names
  for (pugi::xml_node f : objectsOf(model.child("ForceSet"))) {
    const std::string tag = f.name();
    if (const std::string name = f.attribute("name").value(); !name.empty()) {
      const auto [it, inserted] = names.emplace(name, ctx.xml.lineOf(f));
      if (!inserted)
        ctx.xml.fail(f, "duplicate force name '" + name + "' (first at line " +
                            std::to_string(it->second) + ")");
    }
    MuscleSpec muscle;
    ActuatorSpec actuator;
    if (readMuscle(ctx, f, muscle)) {
      spec.muscles.push_back(std::move(muscle));
    } else if (readActuator(ctx, f, actuator)) {
      spec.actuators.push_back(actuator);
    } else if (tag == "CoordinateLimitForce") {
      spec.limitForces.push_back(readLimitForce(ctx, f));
    } else {
      ctx.skip(f, "ForceSet");
    }
  }
}

}  // namespace musco::internal
