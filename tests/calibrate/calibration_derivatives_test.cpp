// Every function of the calibration OCP (each trial's inverse functions through their column
// maps, the tendon equilibrium with λo and λs as variables, bifemsh_r's fiber-length targets,
// the regularisation) has its exact
// Jacobian and Hessian checked against central differences (ocp/function_check.hpp) at every
// grid point, mesh points and Hermite–Simpson midpoints alike, of the synthetic case's
// calibrated solution, of its initial guess moved to θ = 1.1, and of the solution with the tendon
// stiffness estimated too and θ moved (parameters off their
// nominal values, where the parameter derivatives matter).
#include <gtest/gtest.h>

#include <cstdio>

#include "../shared/grid_function_checks.hpp"
#include "synthetic_gait.hpp"
#include "transcription/transcription.hpp"

namespace musco {
namespace {

struct Worst : test::WorstChecks {
  int parameterRows = 0;
};

void checkAll(const CalibrationProblem& problem, const Eigen::MatrixXd& Z, const char* which,
              Worst& worst) {
  TranscriptionOptions options = problem.getTrial(0).transcriptionOptions;
  options.numIntervals = problem.getTrial(0).transcription->getMesh().numIntervals;
  options.threads = 1;
  const std::unique_ptr<Transcription> tr = createTranscription(problem.getOcp(), options);
  const int nz = tr->getLayout().numPointVariables();
  const int firstParameter = problem.getParameters().front().column;
  test::checkEveryFunctionAtEveryGridPoint(problem.getOcp(), *tr, Z, which, worst,
                                           [&](const OcpFunction& f, int) {
                                             for (const SparsityEntry& e : f.getJacobianPattern())
                                               if (e.col % nz >= firstParameter) {
                                                 ++worst.parameterRows;
                                                 break;
                                               }
                                           });
}

TEST(CalibrationDerivatives, EveryFunctionAtEveryGridPointWithTheParametersFree) {
  const test::SyntheticCalibration c =
      test::calibrateSynthetic(test::syntheticGait().nominalModel, 2, true);
  ASSERT_TRUE(c.solution.result.success) << c.solution.result.statusText;
  Worst worst;
  checkAll(*c.problem, c.solution.trajectory, "solution", worst);
  for (double theta : {1.1}) {
    Eigen::MatrixXd guess = c.problem->calcInitialGuess();
    for (const CalibrationParameter& p : c.problem->getParameters())
      guess.col(p.column).setConstant(theta * p.nominal);
    checkAll(*c.problem, guess, "guess at 1.1", worst);
  }
  // The tendon stiffness too (kT, 27 parameters), at the solution's states with θ moved.
  CalibrationSpec all = test::syntheticSpec();
  all.estimate[2] = true;
  std::vector<CalibrationTrial> trials;
  for (int i = 0; i < c.problem->numTrials(); ++i)
    trials.push_back({c.problem->getTrialName(i), &c.problem->getTrial(i),
                      test::syntheticGait().trials[i].fiberLengths});
  const CalibrationProblem withStiffness(trials, all);
  ASSERT_EQ(withStiffness.getParameters().size(), 27u);
  Eigen::MatrixXd z = withStiffness.calcInitialGuess();
  for (int i = 0; i < c.problem->numTrials(); ++i) {
    const Eigen::MatrixXd trial = c.problem->extractTrial(c.solution.trajectory, i);
    for (size_t j = 0; j < withStiffness.getColumns(i).size(); ++j)
      z.col(withStiffness.getColumns(i)[j]) = trial.col(static_cast<Eigen::Index>(j));
  }
  for (const CalibrationParameter& p : withStiffness.getParameters())
    z.col(p.column).setConstant((p.kind == MuscleParameter::TendonStiffness ? 1.15 : 0.95) *
                                p.nominal);
  checkAll(withStiffness, z, "with kT", worst);
  std::printf(
      "%d function checks (%d at midpoints, %d depending on θ): worst Jacobian error %.2e (%s), "
      "worst Hessian error %.2e (%s)\n",
      worst.checks, worst.midpointChecks, worst.parameterRows, worst.jacobian,
      worst.jacobianWhere.c_str(), worst.hessian, worst.hessianWhere.c_str());
  EXPECT_GT(worst.midpointChecks, 0);
  EXPECT_GT(worst.parameterRows, 0);
  // The Hessian's worst entries are ∂²/∂λo² of tendon equilibrium rows (Fmax ≈ 10³ N) at
  // midpoints: 9.4e-7 here; without the fiber-length targets (another solution) 3.65e-6 at
  // δ = 1e-6 and 3.67e-4 at δ = 1e-5 (measured), i.e. the central differences' own O(δ²)
  // truncation, not the exact derivative, hence 1e-5 for the Hessian.
  EXPECT_LT(worst.jacobian, 1e-6) << worst.jacobianWhere;
  EXPECT_LT(worst.hessian, 1e-5) << worst.hessianWhere;
}

}  // namespace
}  // namespace musco
