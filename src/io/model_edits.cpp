#include "io/model_edits.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>
#include <map>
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

ReservesAdded addReserveActuators(ModelSpec& spec, double optimalForce, std::optional<double> bound,
                                  ReserveRule rule) {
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
  std::map<int, std::string> actuated;  // coordinate → its first CoordinateActuator
  for (const ActuatorSpec& a : spec.actuators) {
    names.insert(a.name);
    if (a.type == ActuatorSpec::Type::Coordinate) actuated.emplace(a.coordinate, a.name);
  }
  const double inf = std::numeric_limits<double>::infinity();
  ReservesAdded report;
  for (int c = 0; c < static_cast<int>(spec.coordinates.size()); ++c) {
    const std::string& coordinate = spec.coordinates[c].name;
    if (spec.coordinates[c].locked) {
      report.skipped.push_back({coordinate, "locked"});
      continue;
    }
    if (dependent.count(c)) {
      report.skipped.push_back({coordinate, "follows a coupler"});
      continue;
    }
    if (spec.coordinates[c].prescribed) {
      report.skipped.push_back({coordinate, "prescribed"});
      continue;
    }
    if (rule == ReserveRule::SkipActuatedCoordinates && actuated.count(c)) {
      report.skipped.push_back({coordinate, "has CoordinateActuator '" + actuated[c] + "'"});
      continue;
    }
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
    report.added.push_back(coordinate);
  }
  return report;
}

std::string describeReserves(const ReservesAdded& r, double optimalForce) {
  std::string text =
      fmt::format("{} reserve actuators of optimal force {} added", r.added.size(), optimalForce);
  if (!r.added.empty()) text += fmt::format(" ({})", fmt::join(r.added, ", "));
  // Skipped coordinates grouped by reason, in first-appearance order.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const auto& [coordinate, reason] : r.skipped) {
    const std::string kind = reason.substr(0, reason.find(" '"));
    const std::string item =
        kind == reason ? coordinate : coordinate + " (" + reason.substr(kind.size() + 2);
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == kind; });
    if (it == groups.end()) it = groups.insert(groups.end(), {kind, {}});
    it->second.push_back(kind == reason ? item : item.substr(0, item.size() - 1) + ")");
  }
  for (const auto& [kind, items] : groups)
    text += fmt::format("; none on {} ({})", fmt::join(items, ", "), kind);
  return text;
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
