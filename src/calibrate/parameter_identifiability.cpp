#include "calibrate/parameter_identifiability.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace musco {
namespace {

/// θ of muscle m at the estimates (nominal where a parameter is not estimated).
MuscleParameterValues thetaOf(const std::vector<CalibrationParameter>& parameters,
                              const std::vector<double>& estimates,
                              const DeGrooteFregly2016Muscle& muscle, int m) {
  MuscleParameterValues theta = nominalParameterValues(muscle);
  for (size_t p = 0; p < parameters.size(); ++p) {
    if (parameters[p].muscleIndex != m) continue;
    switch (parameters[p].kind) {
      case MuscleParameter::OptimalFiberLength:
        theta.optimalFiberLengthScale = estimates[p];
        break;
      case MuscleParameter::TendonSlackLength:
        theta.tendonSlackLengthScale = estimates[p];
        break;
      case MuscleParameter::TendonStiffness:
        theta.tendonStiffness = estimates[p];
        break;
    }
  }
  return theta;
}

}  // namespace

std::vector<ParameterIdentifiability> assessIdentifiability(const CalibrationProblem& problem,
                                                            const Eigen::MatrixXd& trajectory) {
  const std::vector<CalibrationParameter>& parameters = problem.getParameters();
  const std::vector<double> estimates = problem.extractParameters(trajectory);
  std::vector<ParameterIdentifiability> out(parameters.size());
  const int P = static_cast<int>(parameters.size());
  std::vector<double> sumF(P, 0), sumR(P, 0);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(P, P);
  int count = 0, rows = 0;
  for (int i = 0; i < problem.numTrials(); ++i) {
    const MuscleRedundancyProblem& trial = *problem.getTrial(i).problem;
    const MuscleRedundancyData& data = trial.getData();
    const Eigen::MatrixXd z = problem.extractTrial(trajectory, i);
    for (int k = 0; k < data.numGridPoints(); ++k, ++count) {
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(data.numCoordinates(), P);
      for (int p = 0; p < P; ++p) {
        const CalibrationParameter& q = parameters[p];
        const DeGrooteFregly2016Muscle& muscle = trial.getMuscles()[q.muscleIndex];
        const MuscleColumns& c = trial.getLayout().muscles[q.muscleIndex];
        const MuscleParameterValues theta = thetaOf(parameters, estimates, muscle, q.muscleIndex);
        const double a = z(k, c.activation);
        const CompliantResidualPartials r = calcEquilibriumResidualParameterPartials(
            muscle, data.muscleLengths(k, q.muscleIndex), data.muscleSpeeds(k, q.muscleIndex), a,
            z(k, c.normTendonForce), z(k, c.tendonForceDerivative), theta);
        const int at = 3 + static_cast<int>(q.kind);
        const double dF =
            muscle.getMaxIsometricForce() * r.gradient[at] / r.gradient[1] * q.nominal;
        const double arm = data.momentArms[k].col(q.muscleIndex).norm();

        out[p].peakActivation = std::max(out[p].peakActivation, a);
        sumF[p] += dF * dF;
        sumR[p] += arm * arm;
        J.col(p) = data.momentArms[k].col(q.muscleIndex) * dF;
      }
      G += J.transpose() * J;
      rows += data.numCoordinates();
      // Fiber-length targets: one row per target muscle.
      for (int m : problem.getFiberLengthMuscles(i)) {
        Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(P);
        const DeGrooteFregly2016Muscle& muscle = trial.getMuscles()[m];
        const MuscleColumns& c = trial.getLayout().muscles[m];
        const MuscleParameterValues theta = thetaOf(parameters, estimates, muscle, m);
        const FiberLengthPartials l = calcFiberLengthParameterPartials(
            muscle, data.muscleLengths(k, m), z(k, c.normTendonForce), theta);
        for (int p = 0; p < P; ++p)
          if (parameters[p].muscleIndex == m)
            row[p] = kFiberLengthToMoment * l.gradient[1 + static_cast<int>(parameters[p].kind)] *
                     parameters[p].nominal / muscle.getParameters().optimalFiberLength;
        G += row.transpose() * row;
        ++rows;
      }
    }
  }
  G /= std::max(rows, 1);
  // (G⁻¹)_pp through a rank-revealing factorisation: a parameter in G's null space has S_c = 0.
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(G);
  const Eigen::MatrixXd inverse = cod.pseudoInverse();
  for (int p = 0; p < P; ++p) {
    ParameterIdentifiability& e = out[p];
    const double fmax =
        problem.getTrial(0).problem->getMuscles()[parameters[p].muscleIndex].getMaxIsometricForce();
    e.forceSensitivity = std::sqrt(sumF[p] / count);
    e.momentArm = std::sqrt(sumR[p] / count);
    e.momentSensitivity = std::sqrt(G(p, p));
    e.conditionalSensitivity =
        cod.rank() == P && inverse(p, p) > 0 ? 1.0 / std::sqrt(inverse(p, p)) : 0.0;
    e.identifiable = e.conditionalSensitivity >= kMinConditionalSensitivity;
    if (!e.identifiable)
      e.reason = e.forceSensitivity / fmax < kMinForceFraction ? "activation-limited"
                                                               : "moment-arm-limited";
  }
  return out;
}

}  // namespace musco
