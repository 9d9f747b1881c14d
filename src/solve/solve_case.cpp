#include "solve/solve_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "io/table_reader.hpp"
#include "model/simbody_model.hpp"
#include "nlp/ipopt_solver.hpp"
#include "ocp/goals/final_time_goal.hpp"
#include "ocp/goals/state_tracking_goal.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/sum_of_squares.hpp"
#include "solve/solve_guess.hpp"
#include "solve/tracking_reference.hpp"

namespace musco {
namespace {

/// The model's variables (Moco's default bounds, dynamics/musculoskeletal_problem.hpp) with
/// the [bounds] entries applied.
MusculoskeletalVariables makeVariables(const ProblemFile& p, const SolveModel& m,
                                       const MusculoskeletalProblem& problem) {
  MusculoskeletalVariables vars = problem.defaultVariables();
  for (const VariableBoundsEntry& b : p.bounds) {
    VariableInfo* v = vars.find(b.path);
    if (!v) {
      std::string known;
      for (const auto* list : {&vars.states, &vars.controls, &vars.algebraic})
        for (const VariableInfo& info : *list) known += (known.empty() ? "" : ", ") + info.name;
      std::string why = "names no variable of the problem";
      for (size_t c = 0; c < m.spec.coordinates.size(); ++c)
        if (b.path.rfind(coordinatePath(m.spec, static_cast<int>(c)) + "/", 0) == 0)
          why = "is a locked or coupled coordinate's, not a state";
      throw InputError(
          p.file, b.where.line,
          b.where.key + ": '" + b.path + "' " + why + " (the problem's: " + known + ")");
    }
    if (b.bounds) v->bounds = *b.bounds;
    if (b.initial) v->initial = *b.initial;
    if (b.final) v->final = *b.final;
  }
  return vars;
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
  MusculoskeletalModel model;
  model.spec = &m.spec;
  model.model = m.model.get();
  model.coordinates = m.coordinates;
  model.actuators = m.actuators;
  model.muscles = m.muscles;
  model.muscleIndices = m.muscleIndices;
  model.geometry = m.geometry.get();
  c->dynamics =
      std::make_unique<MusculoskeletalProblem>(std::move(model), p.dynamicsMode == "implicit");
  const MusculoskeletalVariables vars = makeVariables(p, m, *c->dynamics);
  if (p.finalTimeBounds) ocp.setFreeFinalTime(*p.finalTimeBounds);
  c->dynamics->addTo(ocp, vars);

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
