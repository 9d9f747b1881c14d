#include "verify/solution_forward_problem.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <optional>

#include "common/error.hpp"
#include "io/model_spec.hpp"
#include "io/table.hpp"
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

void fillSolutionForwardProblem(const SolutionModel& m, const Table& t,
                                const std::string& solutionFile, Scheme scheme, ForwardProblem& p) {
  const int G = static_cast<int>(t.numRows());
  std::unique_ptr<GridInterpolation> grid;
  try {
    grid = std::make_unique<GridInterpolation>(t.time, scheme);
  } catch (const Error& e) {
    throw InputError(solutionFile, 0,
                     std::string("its times are not the problem's grid: ") + e.what());
  }
  const ModelSpec& spec = *m.spec;
  p.spec = m.spec;
  p.model = m.model;
  p.loads = m.loads;
  p.coordinates = m.coordinates;
  p.lockedValues.resize(static_cast<Eigen::Index>(spec.coordinates.size()));
  for (size_t j = 0; j < spec.coordinates.size(); ++j)
    p.lockedValues[Eigen::Index(j)] = spec.coordinates[j].defaultValue;
  const int E = p.numCoordinates();
  Eigen::MatrixXd q(G, E), u(G, E);
  for (int e = 0; e < E; ++e) {
    const std::string path = coordinatePath(spec, m.coordinates[e]);
    p.coordinateNames.push_back(path);
    p.valueNames.push_back(path + "/value");
    p.speedNames.push_back(path + "/speed");
    q.col(e) = requiredColumn(t, solutionFile, p.valueNames.back(), "state");
    u.col(e) = requiredColumn(t, solutionFile, p.speedNames.back(), "state");
  }
  p.initialQ = q.row(0).transpose();
  p.initialU = u.row(0).transpose();
  p.times = t.time;
  p.scheme = scheme;
  p.actuators = m.actuators;
  p.actuatorControls.resize(G, static_cast<Eigen::Index>(m.actuators.size()));
  for (size_t a = 0; a < m.actuators.size(); ++a)
    p.actuatorControls.col(Eigen::Index(a)) =
        requiredColumn(t, solutionFile, m.controlNames[a], "control");
  // Muscles: their excitations drive them, their activation and compliant-tendon states start
  // from the first row and are compared with the solution's (Moco's names).
  p.geometry = m.geometry;
  const Eigen::Index M = m.muscles ? static_cast<Eigen::Index>(m.muscles->size()) : 0;
  p.excitations.resize(G, M);
  p.activations.resize(G, M);
  p.normTendonForces = Eigen::MatrixXd::Zero(G, M);
  for (Eigen::Index i = 0; i < M; ++i) {
    const DeGrooteFregly2016Muscle& muscle = (*m.muscles)[i];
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
}

}  // namespace musco
