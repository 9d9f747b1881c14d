#include "solve/solve_goals.hpp"

#include "common/error.hpp"
#include "ocp/goals/average_speed_goal.hpp"
#include "ocp/goals/final_time_goal.hpp"
#include "ocp/goals/periodicity_goal.hpp"
#include "ocp/goals/squared_variables_goals.hpp"
#include "ocp/goals/state_tracking_goal.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/squared_residual.hpp"
#include "ocp/sum_of_squares.hpp"
#include "solve/tracking_reference.hpp"
#include "solve/variable_lookup.hpp"

namespace musco {
namespace {

[[noreturn]] void fail(const ProblemFile& p, const KeyLocation& where, const std::string& what) {
  throw InputError(p.file, where.line, where.key + ": " + what);
}

/// A residual goal as an endpoint constraint r = 0, or as the endpoint cost w Σ r².
void addEndpointGoal(const GoalEntry& g, std::shared_ptr<const OcpFunction> residual,
                     OcpProblem& ocp) {
  if (g.mode == GoalMode::EndpointConstraint) {
    ocp.addEndpointConstraint(std::move(residual));
    return;
  }
  const int m = residual->numOutputs();
  ocp.addEndpointCost(
      std::make_shared<SquaredResidual>(std::move(residual), std::vector<double>(m, 1.0)),
      g.weight);
}

void addControlEffort(const ProblemFile& p, const SolveModel& m, const GoalEntry& g,
                      OcpProblem& ocp) {
  const int nz = ocp.numPointVariables(), nu = ocp.offsetOf(VariableKind::Control);
  std::vector<SquaredTerm> terms;
  for (int a = 0; a < ocp.numControls(); ++a) terms.push_back({nu + a, 1.0, 0.0});
  for (const auto& [name, weight] : g.weights) {
    int a = -1;
    for (size_t c = 0; c < m.controlNames.size(); ++c)
      if (m.controlNames[c] == name) a = static_cast<int>(c);
    if (a < 0) fail(p, g.weightsWhere, "'" + name + "' names no control of the model");
    terms[a].weight = weight;
  }
  if (terms.empty())
    fail(p, g.where,
         "a control-effort goal needs a control (the model has no CoordinateActuator: add "
         "model.reserves)");
  ocp.addCost(std::make_shared<SumOfSquares>(g.name, nz, std::move(terms)), g.weight);
}

void addFinalTime(const ProblemFile& p, const GoalEntry& g, OcpProblem& ocp) {
  const int nz = ocp.numPointVariables();
  if (g.mode == GoalMode::Cost) {
    ocp.addCost(std::make_shared<FinalTimeGoal>(nz), g.weight);
    return;
  }
  if (!ocp.hasFreeFinalTime())
    fail(p, g.where,
         "the endpoint-constraint form needs a free final time (time.final = [lower, upper])");
  const int col = nz + ocp.offsetOf(VariableKind::Parameter) + ocp.getFinalTimeParameter();
  ocp.addEndpointConstraint(
      std::make_shared<LinearFunction>(g.name, 2 * nz, 1, std::vector<LinearTerm>{{0, col, 1.0}},
                                       std::vector<double>{-ocp.getInitialTime()}),
      {g.bounds->lower}, {g.bounds->upper});
}

void addPeriodicity(const ProblemFile& p, const GoalEntry& g, OcpProblem& ocp) {
  std::vector<PeriodicityPair> pairs;
  for (const PeriodicityEntry& e : g.pairs) {
    const int a = findVariable(ocp, e.initial), b = findVariable(ocp, e.final);
    for (const std::string& path : {e.initial, e.final})
      if (findVariable(ocp, path) < 0)
        fail(p, e.where,
             "'" + path + "' is no state or control of the problem (" +
                 listVariables(ocp, {VariableKind::State, VariableKind::Control}) + ")");
    pairs.push_back({a, b, e.negate});
  }
  addEndpointGoal(g, makePeriodicityResidual(g.name, ocp.numPointVariables(), pairs), ocp);
}

void addAverageSpeed(const ProblemFile& p, const GoalEntry& g, OcpProblem& ocp) {
  const int value = findVariable(ocp, g.coordinate + "/value", {VariableKind::State});
  if (value < 0)
    fail(p, g.where,
         "coordinate '" + g.coordinate + "' has no value state (the problem's states: " +
             listVariables(ocp, {VariableKind::State}) + ")");
  const int time = ocp.hasFreeFinalTime()
                       ? ocp.offsetOf(VariableKind::Parameter) + ocp.getFinalTimeParameter()
                       : -1;
  addEndpointGoal(
      g,
      std::make_shared<AverageSpeedGoal>(g.name, ocp.numPointVariables(), value, g.speed,
                                         ocp.getInitialTime(), time, ocp.getFinalTime()),
      ocp);
}

void addSumSquaredStates(const ProblemFile& p, const GoalEntry& g, OcpProblem& ocp) {
  std::vector<int> columns;
  std::vector<double> weights;
  for (int s = 0; s < ocp.numStates(); ++s) {
    columns.push_back(ocp.offsetOf(VariableKind::State) + s);
    weights.push_back(1.0);
  }
  for (const auto& [name, weight] : g.weights) {
    const int c = findVariable(ocp, name, {VariableKind::State});
    if (c < 0)
      fail(p, g.weightsWhere,
           "'" + name + "' names no state (the problem's: " +
               listVariables(ocp, {VariableKind::State}) + ")");
    weights[c - ocp.offsetOf(VariableKind::State)] = weight;
  }
  ocp.addCost(makeSumSquaredStatesGoal(g.name, ocp.numPointVariables(), columns, weights),
              g.weight);
}

void addSquaredAlgebraic(const ProblemFile& p, const GoalEntry& g, AlgebraicRole role,
                         const std::string& missing, OcpProblem& ocp) {
  const std::vector<int> columns = algebraicColumns(ocp, role);
  if (columns.empty()) fail(p, g.where, missing);
  ocp.addCost(makeSquaredVariablesRegularization(g.name, ocp.numPointVariables(), columns),
              g.weight);
}

}  // namespace

std::vector<std::string> addGoals(const ProblemFile& p, const SolveModel& m,
                                  const std::vector<double>& times, OcpProblem& ocp) {
  std::vector<std::string> names;
  const int nz = ocp.numPointVariables();
  for (const GoalEntry& g : p.goals) {
    if (g.mode == GoalMode::Cost) names.push_back(g.name);
    switch (g.type) {
      case GoalType::ControlEffort:
        addControlEffort(p, m, g, ocp);
        break;
      case GoalType::FinalTime:
        addFinalTime(p, g, ocp);
        break;
      case GoalType::StateTracking: {
        if (ocp.hasFreeFinalTime())
          fail(p, g.where,
               "state tracking needs a fixed final time (its reference depends on time)");
        TrackingReference r = calcTrackingReference(g, p, m, times);
        ocp.addCost(std::make_shared<StateTrackingGoal>(g.name, nz, std::move(r.columns),
                                                        std::move(r.weights), std::move(r.values)),
                    g.weight);
        break;
      }
      case GoalType::Periodicity:
        addPeriodicity(p, g, ocp);
        break;
      case GoalType::AverageSpeed:
        addAverageSpeed(p, g, ocp);
        break;
      case GoalType::SumSquaredStates:
        addSumSquaredStates(p, g, ocp);
        break;
      case GoalType::ImplicitAccelerations:
        addSquaredAlgebraic(p, g, AlgebraicRole::Acceleration,
                            "the implicit accelerations exist in implicit mode only "
                            "(dynamics.mode = 'implicit')",
                            ocp);
        break;
      case GoalType::MultiplierPenalty:
        addSquaredAlgebraic(p, g, AlgebraicRole::Multiplier,
                            "the problem has no kinematic constraint ([constraints.<name>]), "
                            "hence no multiplier λ",
                            ocp);
        break;
    }
  }
  if (ocp.getCosts().empty())
    throw InputError(p.file, 0, "no goal with mode 'cost': add one under [goals]");
  return names;
}

}  // namespace musco
