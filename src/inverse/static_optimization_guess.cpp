#include "inverse/static_optimization_guess.hpp"

#include <algorithm>
#include <cmath>

#include "common/parallel_for.hpp"
#include "inverse/muscle_redundancy_problem.hpp"
#include "static_optimization/effort_solver.hpp"

namespace musco {

Eigen::MatrixXd staticOptimizationGuess(const MuscleRedundancyProblem& problem,
                                        StaticOptimizationGuessReport* report) {
  const MuscleRedundancyData& data = problem.getData();
  const MuscleLayout& layout = problem.getLayout();
  const auto& muscles = problem.getMuscles();
  const auto& actuators = problem.getActuators();
  const int G = data.numGridPoints(), E = data.numCoordinates();
  const int M = static_cast<int>(muscles.size()), A = static_cast<int>(actuators.size());

  Eigen::VectorXd lower(M + A), upper(M + A), scale(M + A);
  for (int m = 0; m < M; ++m) {
    lower[m] = muscles[m].getMinControl();
    upper[m] = muscles[m].getMaxControl();
    scale[m] = 1.0;
  }
  for (int a = 0; a < A; ++a) {
    const double w = actuators[a].weight > 0 ? actuators[a].weight : 1e-6;
    scale[M + a] = 1.0 / std::sqrt(w);  // x_a = scale·y_a
    lower[M + a] = actuators[a].minControl / scale[M + a];
    upper[M + a] = actuators[a].maxControl / scale[M + a];
  }

  Eigen::MatrixXd guess = Eigen::MatrixXd::Zero(G, layout.numPointVariables());
  std::vector<int> converged(G, 0);
  std::vector<double> residual(G, 0.0);
  const int workers = defaultWorkerCount();
  struct Worker {
    EffortSolverWorkspace solver;
    Eigen::MatrixXd A;
    Eigen::VectorXd b, y, lambda;
  };
  std::vector<Worker> ws(workers);
  parallelFor(G, workers, [&](int k, int worker) {
    Worker& w = ws[worker];
    w.A.resize(E, M + A);
    w.b = data.netForces.row(k).transpose();
    for (int m = 0; m < M; ++m) {
      const RigidTendonForce c = muscles[m].calcRigidTendonForceCoefficients(
          data.muscleLengths(k, m), data.muscleSpeeds(k, m));
      w.A.col(m) = data.momentArms[k].col(m) * c.slope;
      w.b -= data.momentArms[k].col(m) * c.offset;
    }
    for (int a = 0; a < A; ++a) w.A.col(M + a) = data.actuatorGains[k].col(a) * scale[M + a];
    w.lambda.resize(0);
    const EffortSolverStatus status =
        solveEffortProblem(w.A, w.b, lower, upper, EffortSolverOptions{}, w.solver, w.y, w.lambda);
    converged[k] = status.converged;
    residual[k] = status.residual;
    for (int m = 0; m < M; ++m) {
      const MuscleColumns& col = layout.muscles[m];
      const double act = w.y[m];
      guess(k, col.excitation) = act;
      guess(k, col.activation) = act;
      if (col.normTendonForce >= 0) {
        double x = 0.0;
        try {
          x = muscles[m].calcEquilibriumNormTendonForce(data.muscleLengths(k, m),
                                                        data.muscleSpeeds(k, m), act);
        } catch (const std::exception&) {
          x = 0.0;  // no equilibrium in [0, 5]
        }
        guess(k, col.normTendonForce) = x;
      }
    }
    for (int a = 0; a < A; ++a) guess(k, layout.actuatorColumns[a]) = w.y[M + a] * scale[M + a];
  });
  // The EMG scale factors (parameters) at their guess: the per-point problem ignores EMG.
  const auto& parameters = problem.getOcp().getVariables(VariableKind::Parameter);
  for (size_t j = 0; j < parameters.size(); ++j)
    guess.col(layout.parameterColumn(static_cast<int>(j))).setConstant(parameters[j].guess);
  if (report) {
    report->numGridPoints = G;
    report->numUnconverged = static_cast<int>(std::count(converged.begin(), converged.end(), 0));
    report->worstResidual = G ? *std::max_element(residual.begin(), residual.end()) : 0.0;
  }
  return guess;
}

}  // namespace musco
