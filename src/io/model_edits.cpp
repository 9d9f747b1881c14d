#include "io/model_edits.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "common/error.hpp"
#include "common/log.hpp"
#include "io/force_set_reader.hpp"
#include "io/model_summary.hpp"

namespace musco {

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

std::vector<std::string> appendActuators(ModelSpec& spec, const std::string& forceSetXmlPath) {
  std::vector<ActuatorSpec> added = readForceSetActuators(forceSetXmlPath, spec, spec.skipped);
  std::set<std::string> names;
  for (const ActuatorSpec& a : spec.actuators) names.insert(a.name);
  std::vector<std::string> kept;
  for (const ActuatorSpec& a : added) {
    if (!names.insert(a.name).second) {
      kept.push_back(a.name);
      continue;
    }
    spec.actuators.push_back(a);
  }
  if (!kept.empty()) {
    std::string list;
    for (const std::string& n : kept) list += (list.empty() ? "" : ", ") + n;
    warning("{}: the model already has actuators named {}: kept the model's (as OpenSim does)",
            forceSetXmlPath, list);
  }
  return kept;
}

}  // namespace musco
