#include "cli/track_forward_problem.hpp"

#include "inverse/inverse_pipeline.hpp"
#include "verify/solution_forward_problem.hpp"

namespace musco::cli {

ForwardProblem makeTrackForwardProblem(const TrackCase& c, const Table& solution,
                                       const std::string& solutionFile) {
  const MusculoskeletalModel& m = c.problem.dynamics->model();
  SolutionModel view;
  view.spec = m.spec;
  view.model = m.model;
  view.loads = m.loads;
  view.coordinates = m.coordinates;
  view.actuators = m.actuators;
  const auto& controls = c.problem.ocp->getVariables(VariableKind::Control);
  for (size_t a = 0; a < m.actuators.size(); ++a) view.controlNames.push_back(controls[a].name);
  view.geometry = m.geometry;
  view.muscles = &m.muscles;
  view.muscleIndices = m.muscleIndices;
  ForwardProblem problem;
  fillSolutionForwardProblem(view, solution, solutionFile, c.inverse->options.scheme, problem);
  return problem;
}

std::string trackProblemLabel(const TrackCase& c) {
  return "musco track (" + c.inverse->options.model + ")";
}

}  // namespace musco::cli
