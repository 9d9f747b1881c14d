#include "solve/solve_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "dynamics/body_mass_parameters.hpp"
#include "dynamics/multibody_explicit_dynamics.hpp"
#include "dynamics/multibody_implicit_residual.hpp"
#include "io/table_reader.hpp"
#include "model/simbody_model.hpp"
#include "nlp/ipopt_solver.hpp"
#include "ocp/linear_function.hpp"
#include "solve/solve_constraints.hpp"
#include "solve/solve_goals.hpp"
#include "solve/solve_guess.hpp"
#include "solve/solve_parameters.hpp"
#include "solve/solve_path_constraints.hpp"

namespace musco {
namespace {

constexpr double kSpeedBound = 50.0;  // Moco's MocoPhase default_speed_bounds [−50, 50]

Bounds controlBounds(const ActuatorSpec& a) {
  const double inf = std::numeric_limits<double>::infinity();
  return {a.minControl <= -1e300 ? -inf : a.minControl, a.maxControl >= 1e300 ? inf : a.maxControl};
}

/// The problem's variables with their default bounds, then the [bounds] entries applied.
std::vector<VariableInfo> makeVariables(const ProblemFile& p, const SolveModel& m) {
  std::vector<VariableInfo> vars;
  for (int c : m.coordinates) {
    const CoordinateSpec& coord = m.spec.coordinates[c];
    vars.push_back(
        {coordinatePath(m.spec, c) + "/value", {coord.range[0], coord.range[1]}, {}, {}, 0.0});
    vars.push_back(
        {coordinatePath(m.spec, c) + "/speed", {-kSpeedBound, kSpeedBound}, {}, {}, 0.0});
  }
  for (int a : m.actuators)
    vars.push_back(
        {"/forceset/" + m.spec.actuators[a].name, controlBounds(m.spec.actuators[a]), {}, {}, 0.0});
  for (const VariableBoundsEntry& b : p.bounds) {
    auto it = std::find_if(vars.begin(), vars.end(),
                           [&](const VariableInfo& v) { return v.name == b.path; });
    if (it == vars.end()) {
      std::string known;
      for (const VariableInfo& v : vars) known += (known.empty() ? "" : ", ") + v.name;
      std::string why = "names no state or control of the model";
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
  return vars;
}

/// The multibody dynamics of the independent coordinates, states interleaved (q_i at 2i, u_i at
/// 2i + 1), controls after them, accelerations υ (implicit mode) after the controls; locked
/// coordinates at their default values. Explicit: q̇ = u, u̇ = M_r⁻¹(…). Implicit: q̇ = u, u̇ = υ
/// and the residual M_r υ + … − Q = 0 at every grid point (midpoints included), with the body
/// masses that are parameters, and the kinematic constraints (implicit mode only).
void addDynamics(const ProblemFile& p, const SolveModel& m, bool implicit,
                 std::vector<BodyMassParameter> masses, const SolveConstraints& constraints,
                 OcpProblem& ocp) {
  const int nz = ocp.numPointVariables();
  MultibodyColumns columns;
  std::vector<CoordinateActuation> actuation;
  for (size_t i = 0; i < m.coordinates.size(); ++i) {
    columns.q.push_back(static_cast<int>(2 * i));
    columns.u.push_back(static_cast<int>(2 * i + 1));
    columns.qdotRows.push_back(static_cast<int>(2 * i));  // the states are interleaved
    columns.udotRows.push_back(static_cast<int>(2 * i + 1));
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
  if (!implicit) {
    ocp.setDynamics(std::make_shared<MultibodyExplicitDynamics>(
        *m.model, m.coordinates, locked, nz, columns, actuation, nullptr, std::move(masses)));
    return;
  }
  std::vector<int> accelerations;
  std::vector<LinearTerm> rates;
  for (size_t i = 0; i < m.coordinates.size(); ++i) {
    const int a = ocp.offsetOf(VariableKind::Algebraic) + static_cast<int>(i);
    accelerations.push_back(a);
    rates.push_back({static_cast<int>(2 * i), columns.u[i], 1.0});
    rates.push_back({static_cast<int>(2 * i + 1), a, 1.0});
  }
  ocp.setDynamics(
      std::make_shared<LinearFunction>("q' = u, u' = udot", nz, ocp.numStates(), std::move(rates)));
  auto makeEvaluator = [&] {
    return MultibodyEvaluator(*m.model, m.coordinates, locked, nz, columns, actuation, nullptr,
                              constraints.lines);
  };
  MultibodyEvaluator evaluator = makeEvaluator();
  if (!masses.empty())
    evaluator.setBodyMasses(std::make_shared<BodyMassParameters>(*m.model, m.coordinates, locked,
                                                                 nullptr, std::move(masses)));
  ocp.addPathConstraint(std::make_shared<MultibodyImplicitResidual>(
                            std::move(evaluator), nz, accelerations, constraints.multipliers),
                        /*atMidpoints=*/true);
  addConstraintFunctions(p, constraints, makeEvaluator, columns.q, accelerations, ocp);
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
  const std::vector<VariableInfo> vars = makeVariables(p, m);
  const size_t ns = m.stateNames.size();
  for (size_t i = 0; i < vars.size(); ++i) i < ns ? ocp.addState(vars[i]) : ocp.addControl(vars[i]);
  const bool implicit = p.dynamicsMode == "implicit";
  if (implicit)  // υ per coordinate, bounded as Moco bounds implicit accelerations
    for (const std::string& state : m.stateNames)
      if (state.size() > 6 && state.compare(state.size() - 6, 6, "/value") == 0)
        ocp.addAlgebraic({state.substr(0, state.size() - 6) + "/accel", {-1000, 1000}, {}, {}, 0});
  const SolveConstraints constraints = addConstraintVariables(p, m, ocp);
  std::vector<BodyMassParameter> masses = addParameters(p, m, ocp);
  if (p.finalTimeBounds) ocp.setFreeFinalTime(*p.finalTimeBounds);

  addDynamics(p, m, implicit, std::move(masses), constraints, ocp);
  addPathConstraints(p, ocp);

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
