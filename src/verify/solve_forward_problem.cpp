#include "verify/solve_forward_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/error.hpp"
#include "io/table.hpp"
#include "model/geometry_batch.hpp"
#include "model/simbody_model.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_model.hpp"
#include "verify/solution_forward_problem.hpp"

namespace musco {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

SolveForwardCase::SolveForwardCase() = default;
SolveForwardCase::~SolveForwardCase() = default;

std::unique_ptr<SolveForwardCase> makeSolveForwardCase(const std::string& problemFile,
                                                       const std::string& solutionFile,
                                                       const Table& t) {
  auto c = std::make_unique<SolveForwardCase>();
  c->problemFile = problemFile;
  c->solutionFile = solutionFile;
  const ProblemFile pf = readProblemFile(problemFile);
  c->model = loadSolveModel(pf);
  const SolveModel& m = *c->model;

  // Every column must be a variable of this model: a solution of another problem is refused
  // rather than half-used. Implicit mode's accelerations and the tendons' implicit derivatives
  // are derivatives, not inputs.
  for (const std::string& label : t.labels) {
    const bool known =
        std::find(m.stateNames.begin(), m.stateNames.end(), label) != m.stateNames.end() ||
        std::find(m.controlNames.begin(), m.controlNames.end(), label) != m.controlNames.end() ||
        std::find(m.algebraicNames.begin(), m.algebraicNames.end(), label) !=
            m.algebraicNames.end() ||
        endsWith(label, "/accel");
    if (!known)
      throw InputError(solutionFile, "column '" + label + "'",
                       "is no state or control of the problem's model (" + pf.model +
                           "): expected a solution of " + problemFile);
  }
  const int G = static_cast<int>(t.numRows());
  const Mesh mesh = [&] {
    if (G < 2 || !(t.time.back() > t.time.front()))
      throw InputError(solutionFile, 0, "expected at least two rows over a positive time span");
    return Mesh::create(pf.transcription, t.time.front(), t.time.back());
  }();
  if (mesh.numGridPoints() != G)
    throw InputError(solutionFile, 0,
                     fmt::format("has {} rows but the problem's {} transcription on {} intervals "
                                 "has {} grid points: expected a solution of {}",
                                 G, toString(pf.transcription.scheme), mesh.numIntervals,
                                 mesh.numGridPoints(), problemFile));
  SolutionModel view;
  view.spec = &m.spec;
  view.model = m.model.get();
  view.coordinates = m.coordinates;
  view.actuators = m.actuators;
  view.controlNames.assign(m.controlNames.begin(), m.controlNames.begin() + m.actuators.size());
  view.geometry = m.geometry.get();
  view.muscles = &m.muscles;
  view.muscleIndices = m.muscleIndices;
  fillSolutionForwardProblem(view, t, solutionFile, pf.transcription.scheme, c->problem);
  return c;
}

}  // namespace musco
