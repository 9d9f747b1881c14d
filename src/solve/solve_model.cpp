#include "solve/solve_model.hpp"

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/log.hpp"
#include "io/model_edits.hpp"
#include "io/osim_reader.hpp"
#include "model/joint_welds.hpp"
#include "model/simbody_model.hpp"

namespace musco {

SolveModel::SolveModel() = default;
SolveModel::~SolveModel() = default;

std::string coordinatePath(const ModelSpec& spec, int c) {
  const CoordinateSpec& coord = spec.coordinates[c];
  return "/jointset/" + spec.joints[coord.joint].name + "/" + coord.name;
}

namespace {

void checkSupported(const ModelSpec& spec, const std::string& file) {
  for (const MuscleSpec& m : spec.muscles)
    if (m.appliesForce)
      throw InputError(file, "muscle '" + m.name + "'",
                       "musco solve's dynamics do not model muscles yet: set "
                       "model.remove-muscles = true to solve without them");
  for (const ActuatorSpec& a : spec.actuators)
    if (a.appliesForce && a.type != ActuatorSpec::Type::Coordinate)
      throw InputError(file, "actuator '" + a.name + "'",
                       "only CoordinateActuators are supported by musco solve's dynamics yet");
  for (const CoordinateLimitForceSpec& f : spec.limitForces)
    if (f.appliesForce)
      throw InputError(file, "CoordinateLimitForce '" + f.name + "'",
                       "not applied by musco solve's dynamics yet: remove it from the model");
}

}  // namespace

std::unique_ptr<SolveModel> loadSolveModel(const ProblemFile& p) {
  auto m = std::make_unique<SolveModel>();
  ModelSpec& spec = m->spec;
  spec = readOsim(p.model);
  if (!p.actuators.empty()) appendActuators(spec, p.actuators);
  if (!p.weld.empty()) weldJoints(spec, p.weld);
  if (p.reserves) {
    const ReservesAdded reserves = addReserveActuators(spec, *p.reserves, p.reserveBound);
    m->notes.push_back(describeReserves(reserves, *p.reserves));
  }
  if (p.removeMuscles && !spec.muscles.empty()) {
    std::vector<std::string> names;
    for (const MuscleSpec& muscle : spec.muscles) names.push_back(muscle.name);
    removeMuscles(spec, names);
    m->notes.push_back(fmt::format("{} muscles removed (model.remove-muscles)", names.size()));
  }
  checkSupported(spec, p.model);
  for (const std::string& s : spec.skipped) warning("{}: not modelled: {}", p.model, s);

  std::vector<bool> dependent(spec.coordinates.size(), false);
  for (const CouplerSpec& c : spec.couplers)
    if (c.enforced) dependent[c.dependentCoordinate] = true;
  for (size_t c = 0; c < spec.coordinates.size(); ++c) {
    const CoordinateSpec& coord = spec.coordinates[c];
    if (coord.locked || dependent[c]) continue;
    if (coord.prescribed && coord.prescribedFunction)
      throw InputError(p.model, "coordinate '" + coord.name + "'",
                       "prescribed coordinates are not supported by musco solve yet: unset "
                       "<prescribed> or lock the coordinate");
    const JointSpec::Type type = spec.joints[coord.joint].type;
    if (type == JointSpec::Type::Ball || type == JointSpec::Type::Free)
      throw InputError(p.model, "joint '" + spec.joints[coord.joint].name + "'",
                       "Ball and Free joints (angular velocities as speeds) are not supported by "
                       "musco solve yet");
    m->coordinates.push_back(static_cast<int>(c));
    m->stateNames.push_back(coordinatePath(spec, static_cast<int>(c)) + "/value");
    m->stateNames.push_back(coordinatePath(spec, static_cast<int>(c)) + "/speed");
  }
  if (m->coordinates.empty())
    throw InputError(p.model, 0, "has no unlocked, independent coordinate: nothing to solve for");
  for (size_t a = 0; a < spec.actuators.size(); ++a) {
    if (!spec.actuators[a].appliesForce) continue;
    m->actuators.push_back(static_cast<int>(a));
    m->controlNames.push_back("/forceset/" + spec.actuators[a].name);
  }
  m->model = std::make_unique<SimbodyModel>(spec);
  return m;
}

}  // namespace musco
