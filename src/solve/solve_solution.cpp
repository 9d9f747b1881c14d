#include "solve/solve_solution.hpp"

#include <fmt/format.h>

namespace musco {

Table makeSolveSolutionTable(const SolveCase& c, const SolveSolution& s) {
  const OcpProblem& ocp = *c.ocp;
  const int nx = ocp.numStates(), nu = ocp.numControls();
  Table t;
  t.name = "musco solve solution";
  t.inDegrees = false;
  t.time = s.times;
  for (VariableKind kind : {VariableKind::State, VariableKind::Control})
    for (const VariableInfo& v : ocp.getVariables(kind)) t.labels.push_back(v.name);
  t.data = s.trajectory.leftCols(nx + nu);

  const SolveResult& r = s.result;
  auto number = [](double v) { return fmt::format("{}", v); };
  t.metadata = {{"num_states", std::to_string(nx)},
                {"num_controls", std::to_string(nu)},
                {"num_multipliers", "0"},
                {"num_derivatives", "0"},
                {"num_parameters", "0"},
                {"success", r.success ? "true" : "false"},
                {"status", r.statusText},
                {"objective", number(r.objective)},
                {"num_iterations", std::to_string(r.iterations)},
                {"solver_duration", number(r.solveTime)}};
  for (size_t i = 0; i < r.objectiveTerms.size(); ++i)
    t.metadata.emplace_back("objective_" + c.costNames[i], number(r.objectiveTerms[i].second));
  t.metadata.emplace_back("final_time", number(s.times.back()));
  return t;
}

}  // namespace musco
