#include "dynamics/musculoskeletal_problem.hpp"

#include <limits>

#include "common/error.hpp"
#include "dynamics/multibody_explicit_dynamics.hpp"
#include "dynamics/multibody_implicit_residual.hpp"
#include "dynamics/muscle_dynamics_function.hpp"
#include "dynamics/muscle_equilibrium_function.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/stacked_function.hpp"

namespace musco {
namespace {

constexpr double kSpeedBound = 50.0;           // Moco's MocoPhase default_speed_bounds
constexpr double kAccelerationBound = 1000.0;  // Moco's implicit-mode acceleration bounds
constexpr double kTendonForceBound = 5.0;      // DeGrooteFregly2016Muscle's F̃T bounds
constexpr double kTendonDerivativeBound = 1000.0;

Bounds controlBounds(const ActuatorSpec& a) {
  const double inf = std::numeric_limits<double>::infinity();
  return {a.minControl <= -1e300 ? -inf : a.minControl, a.maxControl >= 1e300 ? inf : a.maxControl};
}

}  // namespace

VariableInfo* MusculoskeletalVariables::find(const std::string& name) {
  for (std::vector<VariableInfo>* list : {&states, &controls, &algebraic})
    for (VariableInfo& v : *list)
      if (v.name == name) return &v;
  return nullptr;
}

MusculoskeletalProblem::MusculoskeletalProblem(MusculoskeletalModel model, bool implicit)
    : model_(std::move(model)), implicit_(implicit) {
  if (!model_.spec || !model_.model) throw Error("musculoskeletal problem: no model");
  if (!model_.muscles.empty() && !model_.geometry)
    throw Error("musculoskeletal problem: muscles without a geometry");
  if (model_.muscles.size() != model_.muscleIndices.size())
    throw Error("musculoskeletal problem: one ModelSpec index per muscle expected");
  const int n = numCoordinates(), M = static_cast<int>(model_.muscles.size());
  const int A = static_cast<int>(model_.actuators.size());
  // The layout of z (header): states, controls, algebraic.
  int col = 2 * n;
  for (int m = 0; m < M; ++m) {
    MuscleColumns c;
    c.activationIsState = !model_.muscles[m].ignoresActivationDynamics();
    if (c.activationIsState) c.activation = col++;
    layout_.muscles.push_back(c);
  }
  for (int m = 0; m < M; ++m)
    if (!model_.muscles[m].isTendonRigid()) layout_.muscles[m].normTendonForce = col++;
  layout_.numStates = col;
  for (int a = 0; a < A; ++a) layout_.actuatorColumns.push_back(col++);
  for (int m = 0; m < M; ++m) {
    layout_.muscles[m].excitation = col++;
    if (!layout_.muscles[m].activationIsState)
      layout_.muscles[m].activation = layout_.muscles[m].excitation;
  }
  layout_.numControls = col - layout_.numStates;
  if (implicit_) col += n;  // υ
  for (int m = 0; m < M; ++m)
    if (!model_.muscles[m].isTendonRigid()) layout_.muscles[m].tendonForceDerivative = col++;
  layout_.numAlgebraic = col - layout_.numStates - layout_.numControls;
  const ModelSpec& spec = *model_.spec;
  locked_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(spec.coordinates.size()));
  for (size_t j = 0; j < spec.coordinates.size(); ++j)
    locked_[static_cast<Eigen::Index>(j)] = spec.coordinates[j].defaultValue;
}

MusculoskeletalVariables MusculoskeletalProblem::defaultVariables() const {
  const ModelSpec& spec = *model_.spec;
  MusculoskeletalVariables v;
  for (int c : model_.coordinates) {
    const CoordinateSpec& coord = spec.coordinates[c];
    v.states.push_back({coordinatePath(spec, c) + "/value", {coord.range[0], coord.range[1]}});
    v.states.push_back({coordinatePath(spec, c) + "/speed", {-kSpeedBound, kSpeedBound}});
  }
  auto muscleBounds = [](const DeGrooteFregly2016Muscle& mu) {
    return Bounds{mu.getMinControl(), mu.getMaxControl()};
  };
  for (const DeGrooteFregly2016Muscle& mu : model_.muscles)
    if (!mu.ignoresActivationDynamics())
      v.states.push_back({"/forceset/" + mu.getName() + "/activation", muscleBounds(mu)});
  for (const DeGrooteFregly2016Muscle& mu : model_.muscles)
    if (!mu.isTendonRigid())
      v.states.push_back(
          {"/forceset/" + mu.getName() + "/normalized_tendon_force", {0.0, kTendonForceBound}});
  for (int a : model_.actuators)
    v.controls.push_back({"/forceset/" + spec.actuators[a].name, controlBounds(spec.actuators[a])});
  for (const DeGrooteFregly2016Muscle& mu : model_.muscles)
    v.controls.push_back({"/forceset/" + mu.getName(), muscleBounds(mu)});
  if (implicit_)
    for (int c : model_.coordinates)
      v.algebraic.push_back(
          {coordinatePath(spec, c) + "/accel", {-kAccelerationBound, kAccelerationBound}});
  for (const DeGrooteFregly2016Muscle& mu : model_.muscles)
    if (!mu.isTendonRigid())
      v.algebraic.push_back({"/forceset/" + mu.getName() + "/implicitderiv_normalized_tendon_force",
                             {-kTendonDerivativeBound, kTendonDerivativeBound}});
  return v;
}

void MusculoskeletalProblem::addVariables(OcpProblem& ocp,
                                          const MusculoskeletalVariables& vars) const {
  if (ocp.numStates() + ocp.numControls() + ocp.numAlgebraic() != 0)
    throw Error("musculoskeletal problem: the OcpProblem already has variables");
  if (static_cast<int>(vars.states.size()) != layout_.numStates ||
      static_cast<int>(vars.controls.size()) != layout_.numControls ||
      static_cast<int>(vars.algebraic.size()) != layout_.numAlgebraic)
    throw Error("musculoskeletal problem: the variables do not match the model's");
  for (const VariableInfo& v : vars.states) ocp.addState(v);
  for (const VariableInfo& v : vars.controls) ocp.addControl(v);
  for (const VariableInfo& v : vars.algebraic) ocp.addAlgebraic(v);
}

MultibodyEvaluator MusculoskeletalProblem::makeEvaluator(const OcpProblem& ocp,
                                                         const Extras& extras,
                                                         bool withConstraints) const {
  const int nz = ocp.numPointVariables(), n = numCoordinates();
  const ModelSpec& spec = *model_.spec;
  MultibodyColumns columns;
  for (int i = 0; i < n; ++i) {
    columns.q.push_back(qColumn(i));
    columns.u.push_back(uColumn(i));
    columns.qdotRows.push_back(qColumn(i));  // the states are interleaved
    columns.udotRows.push_back(uColumn(i));
  }
  std::vector<CoordinateActuation> actuation;
  for (size_t a = 0; a < model_.actuators.size(); ++a) {
    const ActuatorSpec& act = spec.actuators[model_.actuators[a]];
    if (act.type != ActuatorSpec::Type::Coordinate)
      throw Error("musculoskeletal problem: actuator '" + act.name + "' is no CoordinateActuator");
    actuation.push_back({act.coordinate, act.optimalForce, layout_.actuatorColumns[a]});
  }
  MultibodyEvaluator e(*model_.model, model_.coordinates, locked_, nz, columns, actuation,
                       model_.loads,
                       withConstraints ? extras.constraints : std::vector<PointOnLine>{});
  if (!model_.muscles.empty()) {
    std::vector<MuscleActuation> muscles;
    for (size_t m = 0; m < model_.muscles.size(); ++m) {
      const MuscleColumns& c = layout_.muscles[m];
      muscles.push_back(
          {model_.muscles[m], model_.muscleIndices[m], c.activation, c.normTendonForce});
    }
    e.setMuscles(*model_.geometry, std::move(muscles));
  }
  if (!extras.masses.empty())
    e.setBodyMasses(std::make_shared<BodyMassParameters>(*model_.model, model_.coordinates, locked_,
                                                         model_.loads, extras.masses));
  e.setDifferencedCurvature(extras.curvature);
  return e;
}

void MusculoskeletalProblem::addDynamics(OcpProblem& ocp) const { addDynamics(ocp, Extras()); }

void MusculoskeletalProblem::addDynamics(OcpProblem& ocp, const Extras& extras) const {
  const int nz = ocp.numPointVariables(), n = numCoordinates();
  if (!implicit_ && !extras.constraints.empty())
    throw Error("musculoskeletal problem: kinematic constraints need the implicit mode");
  std::shared_ptr<const OcpFunction> multibody;
  if (!implicit_) {
    multibody = std::make_shared<MultibodyExplicitDynamics>(makeEvaluator(ocp, extras, false), nz);
  } else {
    std::vector<int> accelerations;
    std::vector<LinearTerm> rates;
    for (int i = 0; i < n; ++i) {
      const int a = accelerationColumn(ocp, i);
      accelerations.push_back(a);
      rates.push_back({qColumn(i), uColumn(i), 1.0});
      rates.push_back({uColumn(i), a, 1.0});
    }
    multibody = std::make_shared<LinearFunction>("q' = u, u' = udot", nz, 2 * n, std::move(rates));
    ocp.addPathConstraint(
        std::make_shared<MultibodyImplicitResidual>(makeEvaluator(ocp, extras, true), nz,
                                                    accelerations, extras.multipliers),
        /*atMidpoints=*/true);
  }
  if (model_.muscles.empty()) {
    ocp.setDynamics(multibody);
    return;
  }
  std::vector<int> multibodyRows(2 * n), muscleRows(ocp.numStates(), -1);
  for (int r = 0; r < 2 * n; ++r) multibodyRows[r] = r;
  for (int r = 2 * n; r < ocp.numStates(); ++r) muscleRows[r] = r;
  MuscleLayout layout = layout_;  // multipliers and parameters follow the algebraic variables
  layout.numAlgebraic = nz - layout.numStates - layout.numControls;
  auto muscleDynamics = std::make_shared<MuscleDynamicsFunction>(model_.muscles, layout);
  ocp.setDynamics(std::make_shared<StackedFunction>(
      "multibody and muscle dynamics", ocp.numStates(),
      std::vector<StackedFunction::Part>{{multibody, multibodyRows},
                                         {muscleDynamics, muscleRows}}));
  std::vector<int> zetas;
  for (const MuscleColumns& c : layout_.muscles)
    if (c.tendonForceDerivative >= 0) zetas.push_back(c.tendonForceDerivative);
  if (!zetas.empty())
    ocp.addPathConstraint(
        std::make_shared<MuscleEquilibriumFunction>(
            makeEvaluator(ocp, Extras{{}, {}, {}, extras.curvature}, false), nz, zetas),
        /*atMidpoints=*/true);
}

}  // namespace musco
