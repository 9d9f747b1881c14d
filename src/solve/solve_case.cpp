#include "solve/solve_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "dynamics/multibody_explicit_dynamics.hpp"
#include "dynamics/multibody_implicit_residual.hpp"
#include "dynamics/muscle_dynamics_function.hpp"
#include "dynamics/muscle_equilibrium_function.hpp"
#include "io/table_reader.hpp"
#include "model/geometry_batch.hpp"
#include "model/simbody_model.hpp"
#include "nlp/ipopt_solver.hpp"
#include "ocp/goals/final_time_goal.hpp"
#include "ocp/goals/state_tracking_goal.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/stacked_function.hpp"
#include "ocp/sum_of_squares.hpp"
#include "solve/solve_guess.hpp"
#include "solve/tracking_reference.hpp"

namespace musco {
namespace {

constexpr double kSpeedBound = 50.0;  // Moco's MocoPhase default_speed_bounds [−50, 50]

Bounds controlBounds(const ActuatorSpec& a) {
  const double inf = std::numeric_limits<double>::infinity();
  return {a.minControl <= -1e300 ? -inf : a.minControl, a.maxControl >= 1e300 ? inf : a.maxControl};
}

/// The problem's variables with their default bounds (Moco's: speeds ±50, activations and
/// excitations within the muscle's control bounds, normalized tendon forces [0, 5], their
/// implicit derivatives ±1000), then the [bounds] entries applied.
struct Variables {
  std::vector<VariableInfo> all;  ///< states, then controls, then algebraic
  size_t numStates = 0, numControls = 0;
};

Variables makeVariables(const ProblemFile& p, const SolveModel& m) {
  Variables v;
  std::vector<VariableInfo>& vars = v.all;
  for (int c : m.coordinates) {
    const CoordinateSpec& coord = m.spec.coordinates[c];
    vars.push_back(
        {coordinatePath(m.spec, c) + "/value", {coord.range[0], coord.range[1]}, {}, {}, 0.0});
    vars.push_back(
        {coordinatePath(m.spec, c) + "/speed", {-kSpeedBound, kSpeedBound}, {}, {}, 0.0});
  }
  auto muscleBounds = [](const DeGrooteFregly2016Muscle& mu) {
    return Bounds{mu.getMinControl(), mu.getMaxControl()};
  };
  for (const DeGrooteFregly2016Muscle& mu : m.muscles)
    if (!mu.ignoresActivationDynamics())
      vars.push_back({"/forceset/" + mu.getName() + "/activation", muscleBounds(mu), {}, {}, 0.0});
  for (const DeGrooteFregly2016Muscle& mu : m.muscles)
    if (!mu.isTendonRigid())
      vars.push_back(
          {"/forceset/" + mu.getName() + "/normalized_tendon_force", {0.0, 5.0}, {}, {}, 0.0});
  v.numStates = vars.size();
  for (int a : m.actuators)
    vars.push_back(
        {"/forceset/" + m.spec.actuators[a].name, controlBounds(m.spec.actuators[a]), {}, {}, 0.0});
  for (const DeGrooteFregly2016Muscle& mu : m.muscles)
    vars.push_back({"/forceset/" + mu.getName(), muscleBounds(mu), {}, {}, 0.0});
  v.numControls = vars.size() - v.numStates;
  for (const DeGrooteFregly2016Muscle& mu : m.muscles)
    if (!mu.isTendonRigid())
      vars.push_back({"/forceset/" + mu.getName() + "/implicitderiv_normalized_tendon_force",
                      {-1000.0, 1000.0},
                      {},
                      {},
                      0.0});
  for (const VariableBoundsEntry& b : p.bounds) {
    auto it = std::find_if(vars.begin(), vars.end(),
                           [&](const VariableInfo& v) { return v.name == b.path; });
    if (it == vars.end()) {
      std::string known;
      for (const VariableInfo& v : vars) known += (known.empty() ? "" : ", ") + v.name;
      std::string why = "names no variable of the problem";
      for (size_t c = 0; c < m.spec.coordinates.size(); ++c)
        if (b.path.rfind(coordinatePath(m.spec, static_cast<int>(c)) + "/", 0) == 0)
          why = "is a locked or coupled coordinate's, not a state";
      throw InputError(
          p.file, b.where.line,
          b.where.key + ": '" + b.path + "' " + why + " (the problem's: " + known + ")");
    }
    if (b.bounds) it->bounds = *b.bounds;
    if (b.initial) it->initial = *b.initial;
    if (b.final) it->final = *b.final;
  }
  return v;
}

int findControl(const SolveModel& m, const std::string& name) {
  for (size_t a = 0; a < m.controlNames.size(); ++a)
    if (m.controlNames[a] == name) return static_cast<int>(a);
  return -1;
}

/// Returns the goal name of each cost added.
std::vector<std::string> addGoals(const ProblemFile& p, const SolveModel& m,
                                  const std::vector<double>& times, OcpProblem& ocp) {
  std::vector<std::string> names;
  const int nz = ocp.numPointVariables(), nu = ocp.offsetOf(VariableKind::Control);
  for (const GoalEntry& g : p.goals) {
    if (g.mode == GoalMode::Cost) names.push_back(g.name);
    switch (g.type) {
      case GoalType::ControlEffort: {
        std::vector<SquaredTerm> terms;
        for (int a = 0; a < ocp.numControls(); ++a) terms.push_back({nu + a, 1.0, 0.0});
        for (const auto& [name, weight] : g.weights) {
          const int a = findControl(m, name);
          if (a < 0)
            throw InputError(p.file, g.weightsWhere.line,
                             g.weightsWhere.key + ": '" + name + "' names no control of the model");
          terms[a].weight = weight;
        }
        if (terms.empty())
          throw InputError(p.file, g.where.line,
                           g.where.key +
                               ": a control-effort goal needs a control (the model has "
                               "no CoordinateActuator: add model.reserves)");
        ocp.addCost(std::make_shared<SumOfSquares>(g.name, nz, std::move(terms)), g.weight);
        break;
      }
      case GoalType::FinalTime:
        if (g.mode == GoalMode::Cost) {
          ocp.addCost(std::make_shared<FinalTimeGoal>(nz), g.weight);
        } else {
          if (!ocp.hasFreeFinalTime())
            throw InputError(p.file, g.where.line,
                             g.where.key +
                                 ": the endpoint-constraint form needs a free final "
                                 "time (time.final = [lower, upper])");
          const int col = nz + ocp.offsetOf(VariableKind::Parameter) + ocp.getFinalTimeParameter();
          ocp.addEndpointConstraint(std::make_shared<LinearFunction>(
                                        g.name, 2 * nz, 1, std::vector<LinearTerm>{{0, col, 1.0}},
                                        std::vector<double>{-ocp.getInitialTime()}),
                                    {g.bounds->lower}, {g.bounds->upper});
        }
        break;
      case GoalType::StateTracking: {
        if (ocp.hasFreeFinalTime())
          throw InputError(p.file, g.where.line,
                           g.where.key +
                               ": state tracking needs a fixed final time (its "
                               "reference depends on time)");
        TrackingReference r = calcTrackingReference(g, p, m, times);
        ocp.addCost(std::make_shared<StateTrackingGoal>(g.name, nz, std::move(r.columns),
                                                        std::move(r.weights), std::move(r.values)),
                    g.weight);
        break;
      }
    }
  }
  if (ocp.getCosts().empty())
    throw InputError(p.file, 0, "no goal with mode 'cost': add one under [goals]");
  return names;
}

/// Where the muscles' variables sit in z: states after the 2n multibody states (activations,
/// then tendon forces), excitations after the actuator controls, ζ after the accelerations υ.
MuscleLayout muscleLayout(const SolveModel& m, const OcpProblem& ocp, int numAccelerations) {
  MuscleLayout layout;
  int state = static_cast<int>(2 * m.coordinates.size());
  const int controls = ocp.offsetOf(VariableKind::Control);
  int algebraic = ocp.offsetOf(VariableKind::Algebraic) + numAccelerations;
  for (size_t i = 0; i < m.muscles.size(); ++i) {
    MuscleColumns c;
    c.excitation = controls + static_cast<int>(m.actuators.size() + i);
    c.activationIsState = !m.muscles[i].ignoresActivationDynamics();
    c.activation = c.activationIsState ? state++ : c.excitation;
    layout.muscles.push_back(c);
  }
  for (size_t i = 0; i < m.muscles.size(); ++i)
    if (!m.muscles[i].isTendonRigid()) {
      layout.muscles[i].normTendonForce = state++;
      layout.muscles[i].tendonForceDerivative = algebraic++;
    }
  layout.numStates = ocp.numStates();
  layout.numControls = ocp.numControls();
  layout.numAlgebraic = ocp.numPointVariables() - layout.numStates - layout.numControls;
  return layout;
}

/// The multibody dynamics of the independent coordinates, states interleaved (q_i at 2i, u_i at
/// 2i + 1), controls after the states, accelerations υ (implicit mode) first among the
/// algebraic variables; locked coordinates at their default values; the muscles' forces in the
/// multibody functions (dynamics/muscle_forces.hpp). Explicit: q̇ = u, u̇ = M_r⁻¹(…). Implicit:
/// q̇ = u, u̇ = υ and the residual M_r υ + … − Q = 0 at every grid point (midpoints included).
/// Muscles add their activation and tendon rows (dynamics/muscle_dynamics_function.hpp) and the
/// tendon equilibrium path constraint (dynamics/muscle_equilibrium_function.hpp).
void addDynamics(const SolveModel& m, bool implicit, OcpProblem& ocp) {
  const int nz = ocp.numPointVariables();
  const int n = static_cast<int>(m.coordinates.size());
  MultibodyColumns columns;
  std::vector<CoordinateActuation> actuation;
  for (int i = 0; i < n; ++i) {
    columns.q.push_back(2 * i);
    columns.u.push_back(2 * i + 1);
    columns.qdotRows.push_back(2 * i);  // the states are interleaved
    columns.udotRows.push_back(2 * i + 1);
  }
  for (size_t a = 0; a < m.actuators.size(); ++a) {
    const ActuatorSpec& act = m.spec.actuators[m.actuators[a]];
    actuation.push_back({act.coordinate, act.optimalForce,
                         ocp.offsetOf(VariableKind::Control) + static_cast<int>(a)});
  }
  Eigen::VectorXd locked =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.spec.coordinates.size()));
  for (size_t j = 0; j < m.spec.coordinates.size(); ++j)
    locked[static_cast<Eigen::Index>(j)] = m.spec.coordinates[j].defaultValue;
  const MuscleLayout layout = muscleLayout(m, ocp, implicit ? n : 0);
  std::vector<MuscleActuation> muscles;
  std::vector<int> zetas;
  for (size_t i = 0; i < m.muscles.size(); ++i) {
    const MuscleColumns& c = layout.muscles[i];
    muscles.push_back({m.muscles[i], m.muscleIndices[i], c.activation, c.normTendonForce});
    if (c.tendonForceDerivative >= 0) zetas.push_back(c.tendonForceDerivative);
  }
  auto evaluator = [&] {
    MultibodyEvaluator e(*m.model, m.coordinates, locked, nz, columns, actuation, nullptr);
    if (!muscles.empty()) e.setMuscles(*m.geometry, muscles);
    return e;
  };

  std::shared_ptr<const OcpFunction> multibody;
  if (!implicit) {
    multibody = std::make_shared<MultibodyExplicitDynamics>(evaluator(), nz);
  } else {
    std::vector<int> accelerations;
    std::vector<LinearTerm> rates;
    for (int i = 0; i < n; ++i) {
      const int a = ocp.offsetOf(VariableKind::Algebraic) + i;
      accelerations.push_back(a);
      rates.push_back({2 * i, columns.u[i], 1.0});
      rates.push_back({2 * i + 1, a, 1.0});
    }
    multibody = std::make_shared<LinearFunction>("q' = u, u' = udot", nz, 2 * n, std::move(rates));
    ocp.addPathConstraint(
        std::make_shared<MultibodyImplicitResidual>(evaluator(), nz, accelerations),
        /*atMidpoints=*/true);
  }
  if (muscles.empty()) {
    ocp.setDynamics(multibody);
    return;
  }
  std::vector<int> multibodyRows(2 * n), muscleRows(ocp.numStates(), -1);
  for (int r = 0; r < 2 * n; ++r) multibodyRows[r] = r;
  for (int r = 2 * n; r < ocp.numStates(); ++r) muscleRows[r] = r;
  auto muscleDynamics = std::make_shared<MuscleDynamicsFunction>(m.muscles, layout);
  ocp.setDynamics(std::make_shared<StackedFunction>(
      "multibody and muscle dynamics", ocp.numStates(),
      std::vector<StackedFunction::Part>{{multibody, multibodyRows},
                                         {muscleDynamics, muscleRows}}));
  if (!zetas.empty())
    ocp.addPathConstraint(std::make_shared<MuscleEquilibriumFunction>(evaluator(), nz, zetas),
                          /*atMidpoints=*/true);
}

}  // namespace

std::unique_ptr<SolveCase> prepareSolve(const ProblemFile& p) {
  auto c = std::make_unique<SolveCase>();
  c->problem = p;
  c->model = loadSolveModel(p);
  const SolveModel& m = *c->model;

  Table guessTable;
  double finalTime = p.finalTime;
  if (!p.guessFile.empty()) {
    guessTable = readTable(p.guessFile);
    if (p.finalTimeBounds && guessTable.numRows() > 1)
      finalTime = std::clamp(guessTable.time.back() - guessTable.time.front() + p.initialTime,
                             p.finalTimeBounds->lower, p.finalTimeBounds->upper);
  }
  c->ocp = std::make_unique<OcpProblem>(p.initialTime, finalTime);
  OcpProblem& ocp = *c->ocp;
  const Variables vars = makeVariables(p, m);
  const bool implicit = p.dynamicsMode == "implicit";
  for (size_t i = 0; i < vars.all.size(); ++i) {
    if (i == vars.numStates + vars.numControls && implicit)
      for (int c : m.coordinates)  // υ per coordinate, bounded as Moco bounds them
        ocp.addAlgebraic({coordinatePath(m.spec, c) + "/accel", {-1000, 1000}, {}, {}, 0});
    if (i < vars.numStates)
      ocp.addState(vars.all[i]);
    else if (i < vars.numStates + vars.numControls)
      ocp.addControl(vars.all[i]);
    else
      ocp.addAlgebraic(vars.all[i]);
  }
  if (implicit && vars.all.size() == vars.numStates + vars.numControls)
    for (int c : m.coordinates)
      ocp.addAlgebraic({coordinatePath(m.spec, c) + "/accel", {-1000, 1000}, {}, {}, 0});
  if (p.finalTimeBounds) ocp.setFreeFinalTime(*p.finalTimeBounds);

  addDynamics(m, implicit, ocp);

  const std::vector<double> times =
      gridTimes(p.transcription, ocp.getInitialTime(), ocp.getFinalTime());
  ocp.setGridTimes(times);
  c->costNames = addGoals(p, m, times, ocp);
  ocp.validate();
  c->transcription = createTranscription(ocp, p.transcription);
  c->guess = p.guessFile.empty() ? calcBoundsGuess(ocp, c->transcription->gridTimes())
                                 : calcTableGuess(ocp, c->transcription->gridTimes(), guessTable);
  c->notes = m.notes;
  return c;
}

SolveSolution solveCase(const SolveCase& c, bool progress) {
  const auto start = std::chrono::steady_clock::now();
  IpoptOptions ipopt;
  ipopt.tolerance = c.problem.tolerance;
  ipopt.constraintTolerance = c.problem.constraintTolerance;
  ipopt.maxIterations = c.problem.maxIterations;
  ipopt.hessianApproximation = c.problem.hessian;
  ipopt.progress = progress;
  const Transcription& tr = *c.transcription;
  SolveSolution s;
  s.result = solveWithIpopt(tr, tr.packTrajectory(c.guess), ipopt);
  s.trajectory = tr.unpackTrajectory(s.result.x.data());
  s.times = tr.calcGridTimes(s.result.x.data());
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace musco
