#include "solve/solve_model.hpp"

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/log.hpp"
#include "io/model_edits.hpp"
#include "io/osim_reader.hpp"
#include "model/geometry_batch.hpp"
#include "model/joint_welds.hpp"
#include "model/simbody_model.hpp"
#include "muscle/muscle_conversion.hpp"

namespace musco {

SolveModel::SolveModel() = default;
SolveModel::~SolveModel() = default;

namespace {

void checkSupported(const ModelSpec& spec, const std::string& file) {
  for (const ActuatorSpec& a : spec.actuators)
    if (a.appliesForce && a.type != ActuatorSpec::Type::Coordinate)
      throw InputError(file, "actuator '" + a.name + "'",
                       "only CoordinateActuators are supported by musco solve's dynamics yet");
  for (const CoordinateLimitForceSpec& f : spec.limitForces)
    if (f.appliesForce)
      throw InputError(file, "CoordinateLimitForce '" + f.name + "'",
                       "not applied by musco solve's dynamics yet: remove it from the model");
}

/// The enabled muscles as DeGrooteFregly2016 (tendon as model.tendon says), their geometry and
/// variable names.
void addMuscles(const ProblemFile& p, SolveModel& m) {
  DeGrooteFregly2016Overrides overrides;
  if (p.tendon != "model") overrides.ignoreTendonCompliance = p.tendon == "rigid";
  overrides.tendonDynamicsMode = TendonDynamicsMode::Implicit;
  if (p.ignorePassive) overrides.ignorePassiveFiberForce = true;
  for (size_t i = 0; i < m.spec.muscles.size(); ++i) {
    const MuscleSpec& spec = m.spec.muscles[i];
    if (!spec.appliesForce) continue;
    m.muscleIndices.push_back(static_cast<int>(i));
    try {
      m.muscles.emplace_back(convertToDeGrooteFregly2016(spec, overrides));
    } catch (const InputError& e) {  // the muscle model names the muscle; add the model file
      if (!e.file().empty()) throw;
      throw InputError(p.model, 0, e.what());
    }
  }
  if (m.muscles.empty()) return;
  m.geometry = std::make_unique<MuscleGeometry>(m.spec);
  int compliant = 0;
  for (const DeGrooteFregly2016Muscle& muscle : m.muscles)
    if (!muscle.ignoresActivationDynamics())
      m.stateNames.push_back("/forceset/" + muscle.getName() + "/activation");
  for (const DeGrooteFregly2016Muscle& muscle : m.muscles)
    if (!muscle.isTendonRigid()) {
      m.stateNames.push_back("/forceset/" + muscle.getName() + "/normalized_tendon_force");
      m.algebraicNames.push_back("/forceset/" + muscle.getName() +
                                 "/implicitderiv_normalized_tendon_force");
      ++compliant;
    }
  for (const DeGrooteFregly2016Muscle& muscle : m.muscles)
    m.controlNames.push_back("/forceset/" + muscle.getName());
  m.notes.push_back(fmt::format(
      "{} muscles as DeGrooteFregly2016 ({} compliant tendons in implicit mode, {} rigid){}",
      m.muscles.size(), compliant, m.muscles.size() - compliant,
      p.ignorePassive ? ", passive fiber force ignored" : ""));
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
  warnNotModelled(spec);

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
  addMuscles(p, *m);
  m->model = std::make_unique<SimbodyModel>(spec);
  return m;
}

}  // namespace musco
