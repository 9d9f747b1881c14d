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
#include "ocp/linear_function.hpp"
#include "solve/solve_constraints.hpp"
#include "solve/solve_goals.hpp"
#include "solve/solve_guess.hpp"
#include "solve/solve_parameters.hpp"
#include "solve/solve_path_constraints.hpp"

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

/// The musculoskeletal problem's dynamics with the problem file's body-mass parameters and
/// kinematic constraints (implicit mode only), and the constraints' own functions.
void addDynamics(const ProblemFile& p, const MusculoskeletalProblem& dynamics,
                 std::vector<BodyMassParameter> masses, const SolveConstraints& constraints,
                 OcpProblem& ocp) {
  MusculoskeletalProblem::Extras extras{
      std::move(masses), constraints.lines, constraints.multipliers,
      p.hessian == "exact-analytic" ? DifferencedCurvature::Omitted
                                    : DifferencedCurvature::Differenced};
  dynamics.addDynamics(ocp, extras);
  if (constraints.lines.empty()) return;
  std::vector<int> q, accelerations;
  for (int i = 0; i < dynamics.numCoordinates(); ++i) {
    q.push_back(dynamics.qColumn(i));
    accelerations.push_back(dynamics.accelerationColumn(ocp, i));
  }
  addConstraintFunctions(
      p, constraints, [&] { return dynamics.makeEvaluator(ocp, extras, true); }, q, accelerations,
      ocp);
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
  c->dynamics->addVariables(ocp, makeVariables(p, m, *c->dynamics));
  const SolveConstraints constraints = addConstraintVariables(p, m, ocp);
  std::vector<BodyMassParameter> masses = addParameters(p, m, ocp);
  if (p.finalTimeBounds) ocp.setFreeFinalTime(*p.finalTimeBounds);
  addDynamics(p, *c->dynamics, std::move(masses), constraints, ocp);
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

SolveSolution solveCase(const SolveCase& c, bool progress, const IterationCallback& onIteration) {
  const auto start = std::chrono::steady_clock::now();
  IpoptOptions ipopt;
  ipopt.tolerance = c.problem.tolerance;
  ipopt.constraintTolerance = c.problem.constraintTolerance;
  ipopt.maxIterations = c.problem.maxIterations;
  ipopt.maxWallTime = c.problem.maxTime;
  ipopt.hessianApproximation = c.problem.hessian == "exact-analytic" ? "exact" : c.problem.hessian;
  ipopt.textOptions = c.problem.ipoptOptions;
  ipopt.progress = progress;
  ipopt.onIteration = onIteration;
  const Transcription& tr = *c.transcription;
  SolveSolution s;
  s.result = solveWithIpopt(tr, tr.packTrajectory(c.guess), ipopt);
  s.trajectory = tr.unpackTrajectory(s.result.x.data());
  s.times = tr.calcGridTimes(s.result.x.data());
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace musco
