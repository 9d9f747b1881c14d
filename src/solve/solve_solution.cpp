#include "solve/solve_solution.hpp"

#include <fmt/format.h>

#include "nlp/moco_header.hpp"
#include "solve/variable_lookup.hpp"

namespace musco {

Table makeSolveSolutionTable(const SolveCase& c, const SolveSolution& s) {
  return makeSolutionTable(*c.ocp, c.costNames, s, "musco solve solution");
}

Table makeSolutionTable(const OcpProblem& ocp, const std::vector<std::string>& costNames,
                        const SolveSolution& s, const std::string& name) {
  const int nx = ocp.numStates(), nu = ocp.numControls(), nv = ocp.numAlgebraic();
  // Parameters other than the final time, each a constant column (Moco writes the value in the
  // first row and NaN below it; musco's tables hold no NaN).
  std::vector<int> parameters;
  for (int j = 0; j < ocp.numParameters(); ++j)
    if (j != ocp.getFinalTimeParameter()) parameters.push_back(j);
  Table t;
  t.name = name;
  t.inDegrees = false;
  t.time = s.times;
  // Implicit mode's accelerations are derivatives, as in Moco's trajectories.
  for (VariableKind kind : {VariableKind::State, VariableKind::Control, VariableKind::Algebraic})
    for (const VariableInfo& v : ocp.getVariables(kind)) t.labels.push_back(v.name);
  for (int j : parameters) t.labels.push_back(ocp.getVariables(VariableKind::Parameter)[j].name);
  const int np = static_cast<int>(parameters.size());
  t.data.resize(s.trajectory.rows(), nx + nu + nv + np);
  t.data.leftCols(nx + nu + nv) = s.trajectory.leftCols(nx + nu + nv);
  for (int i = 0; i < np; ++i)
    t.data.col(nx + nu + nv + i) =
        s.trajectory.col(ocp.offsetOf(VariableKind::Parameter) + parameters[i]);

  // Algebraic variables: the accelerations are derivatives, λ multipliers (γ̄ slacks, uncounted:
  // Moco's header has no slack count).
  int multipliers = 0, derivatives = 0;
  for (const VariableInfo& v : ocp.getVariables(VariableKind::Algebraic)) {
    if (algebraicRole(v.name) == AlgebraicRole::Multiplier) ++multipliers;
    if (algebraicRole(v.name) == AlgebraicRole::Acceleration) ++derivatives;
  }
  t.metadata = makeMocoHeader(s.result, {nx, nu, multipliers, derivatives, np}, costNames);
  // The final time is no parameter column in Moco: it is the last time, and said here.
  t.metadata.emplace_back("final_time", fmt::format("{}", s.times.back()));
  return t;
}

}  // namespace musco
