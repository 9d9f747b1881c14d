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
#include "verify/grid_interpolation.hpp"

namespace musco {
namespace {

/// The solution's own q, u: exact at the grid times.
class SolutionReference final : public ForwardReference {
 public:
  SolutionReference(GridInterpolation grid, Eigen::MatrixXd q, Eigen::MatrixXd u)
      : grid_(std::move(grid)), q_(std::move(q)), u_(std::move(u)) {}

  void calc(double t, Eigen::VectorXd& q, Eigen::VectorXd& u) const override {
    q.resize(q_.cols());
    u.resize(u_.cols());
    for (Eigen::Index e = 0; e < q_.cols(); ++e) {
      // q̇ = u is a defect of every transcription: the Hermite interpolant keeps it.
      q[e] = grid_.interpolateHermite(q_.col(e), u_.col(e), t)[0];
      u[e] = grid_.interpolateControl(u_.col(e), t);
    }
  }

 private:
  GridInterpolation grid_;
  Eigen::MatrixXd q_, u_;  ///< G × E
};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Column `name` of the solution, finite at every row.
Eigen::VectorXd requiredColumn(const Table& t, const std::string& file, const std::string& name,
                               const char* what) {
  const std::optional<Eigen::Index> c = t.findColumn(name);
  if (!c)
    throw InputError(file, "column '" + name + "'",
                     fmt::format("missing: the problem's model has this {}, and the solution "
                                 "must hold every state and control of it",
                                 what));
  const Eigen::VectorXd v = t.data.col(*c);
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]))
      throw InputError(file, "column '" + name + "'",
                       fmt::format("is not finite at t = {} s", t.time[k]));
  return v;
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
  std::unique_ptr<GridInterpolation> grid;
  try {
    grid = std::make_unique<GridInterpolation>(t.time, pf.transcription.scheme);
  } catch (const Error& e) {
    throw InputError(solutionFile, 0,
                     std::string("its times are not the problem's grid: ") + e.what());
  }

  ForwardProblem& p = c->problem;
  p.spec = &m.spec;
  p.model = m.model.get();
  p.coordinates = m.coordinates;
  p.lockedValues.resize(static_cast<Eigen::Index>(m.spec.coordinates.size()));
  for (size_t j = 0; j < m.spec.coordinates.size(); ++j)
    p.lockedValues[Eigen::Index(j)] = m.spec.coordinates[j].defaultValue;
  const int E = p.numCoordinates();
  Eigen::MatrixXd q(G, E), u(G, E);
  for (int e = 0; e < E; ++e) {
    const std::string path = coordinatePath(m.spec, m.coordinates[e]);
    p.coordinateNames.push_back(path);
    p.valueNames.push_back(path + "/value");
    p.speedNames.push_back(path + "/speed");
    q.col(e) = requiredColumn(t, solutionFile, p.valueNames.back(), "state");
    u.col(e) = requiredColumn(t, solutionFile, p.speedNames.back(), "state");
  }
  p.initialQ = q.row(0).transpose();
  p.initialU = u.row(0).transpose();
  p.times = t.time;
  p.scheme = pf.transcription.scheme;
  p.actuators = m.actuators;
  p.actuatorControls.resize(G, static_cast<Eigen::Index>(m.actuators.size()));
  for (size_t a = 0; a < m.actuators.size(); ++a)
    p.actuatorControls.col(Eigen::Index(a)) =
        requiredColumn(t, solutionFile, m.controlNames[a], "control");
  // Muscles: their excitations drive them, their activation and compliant-tendon states start
  // from the first row and are compared with the solution's (Moco's names, solve_model.hpp).
  p.geometry = m.geometry.get();
  const Eigen::Index M = static_cast<Eigen::Index>(m.muscles.size());
  p.excitations.resize(G, M);
  p.activations.resize(G, M);
  p.normTendonForces = Eigen::MatrixXd::Zero(G, M);
  for (Eigen::Index i = 0; i < M; ++i) {
    const DeGrooteFregly2016Muscle& muscle = m.muscles[i];
    const std::string path = "/forceset/" + muscle.getName();
    ForwardMuscle f{m.muscleIndices[i], &muscle, !muscle.ignoresActivationDynamics(),
                    !muscle.isTendonRigid()};
    p.excitations.col(i) = requiredColumn(t, solutionFile, path, "control");
    p.activations.col(i) = p.excitations.col(i);  // a = e without activation dynamics
    if (f.activationIsState) {
      f.activationName = path + "/activation";
      p.activations.col(i) = requiredColumn(t, solutionFile, f.activationName, "state");
    }
    if (f.tendonIsState) {
      f.tendonForceName = path + "/normalized_tendon_force";
      p.normTendonForces.col(i) = requiredColumn(t, solutionFile, f.tendonForceName, "state");
    }
    p.muscles.push_back(f);
  }
  p.reference = std::make_shared<SolutionReference>(*grid, std::move(q), std::move(u));
  return c;
}

}  // namespace musco
