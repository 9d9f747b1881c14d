#include "solve/solve_solution.hpp"

#include <fmt/format.h>

#include "nlp/moco_header.hpp"

namespace musco {

Table makeSolveSolutionTable(const SolveCase& c, const SolveSolution& s) {
  const OcpProblem& ocp = *c.ocp;
  const int nx = ocp.numStates(), nu = ocp.numControls(), nv = ocp.numAlgebraic();
  Table t;
  t.name = "musco solve solution";
  t.inDegrees = false;
  t.time = s.times;
  // Implicit mode's accelerations are derivatives, as in Moco's trajectories.
  for (VariableKind kind : {VariableKind::State, VariableKind::Control, VariableKind::Algebraic})
    for (const VariableInfo& v : ocp.getVariables(kind)) t.labels.push_back(v.name);
  t.data = s.trajectory.leftCols(nx + nu + nv);

  t.metadata = makeMocoHeader(s.result, {nx, nu, 0, nv, 0}, c.costNames);
  // The final time is no parameter column in Moco: it is the last time, and said here.
  t.metadata.emplace_back("final_time", fmt::format("{}", s.times.back()));
  return t;
}

}  // namespace musco
