// The DeGrooteFregly2016 residuals as functions of the calibrated parameters
// (muscle/degroote_fregly_parameter_partials.hpp): at the nominal parameters they are the
// muscle's own residual and rigid-tendon force, and their gradients and Hessians in the
// variables and the parameters (λo, λs, kT) match fourth-order finite differences, at fiber
// lengths across the active range, lengthening and shortening, off the nominal parameters too.
#include <gtest/gtest.h>

#include <cmath>

#include "dgf_finite_difference.hpp"
#include "muscle/degroote_fregly_parameter_partials.hpp"

namespace musco {
namespace {

DeGrooteFregly2016Muscle pennatedMuscle(bool rigid) {
  DeGrooteFregly2016Parameters p;
  p.name = "pennated";
  p.maxIsometricForce = 3500;
  p.optimalFiberLength = 0.05;
  p.tendonSlackLength = 0.25;
  p.pennationAngleAtOptimal = 0.3;
  p.fiberDamping = 0.1;
  p.tendonStrainAtOneNormForce = 0.06;
  p.activeForceWidthScale = 1.5;
  p.ignoreTendonCompliance = rigid;
  p.tendonDynamicsMode = TendonDynamicsMode::Implicit;
  return DeGrooteFregly2016Muscle(p);
}

MuscleParameterValues thetaOf(const Eigen::VectorXd& y, int first) {
  return {y[first], y[first + 1], first + 2 < y.size() ? y[first + 2] : 0.0};
}

TEST(DgfParameterPartials, NominalValuesAreTheMusclesOwn) {
  const DeGrooteFregly2016Muscle compliant = pennatedMuscle(false), rigid = pennatedMuscle(true);
  const MuscleParameterValues nominal = nominalParameterValues(compliant);
  for (double lMT : {0.28, 0.29, 0.30})
    for (double vMT : {-0.3, 0.0, 0.2}) {
      const double R = compliant.calcEquilibriumResidual(lMT, vMT, 0.4, 0.6, 1.5);
      EXPECT_NEAR(
          calcEquilibriumResidualParameterPartials(compliant, lMT, vMT, 0.4, 0.6, 1.5, nominal)
              .value,
          R, 1e-13);
      const double F =
          rigid.calcRigidTendonOutputs(lMT, vMT, 0.4).tendonForce / rigid.getMaxIsometricForce();
      EXPECT_NEAR(calcRigidNormTendonForceParameterPartials(rigid, lMT, vMT, 0.4, nominal).value, F,
                  1e-13);
    }
}

// Steps of 1e-4 (relative): a 1e-3 change of λs moves l̃M by 5e-3 (lTs/lopt = 5), where the
// fourth-order differences' truncation reaches the 1e-6 tolerance.
constexpr double kStep = 1e-4;

TEST(DgfParameterPartials, GradientAndHessianMatchFiniteDifferences) {
  const DeGrooteFregly2016Muscle compliant = pennatedMuscle(false), rigid = pennatedMuscle(true);
  int checked = 0;
  for (double lMT : {0.30, 0.31, 0.32})
    for (double vMT : {-0.25, 0.15})
      for (double scale : {0.88, 1.0, 1.12}) {
        // Compliant: y = (a, x, ζ, λo, λs, kT).
        Eigen::VectorXd y(6);
        y << 0.45, 0.7, -2.0, scale, 1.3 - 0.3 * scale, 30.0 + 8 * (scale - 1);
        auto R = [&](const Eigen::VectorXd& v) {
          return calcEquilibriumResidualParameterPartials(compliant, lMT, vMT, v[0], v[1], v[2],
                                                          thetaOf(v, 3))
              .value;
        };
        auto gradR = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
          return calcEquilibriumResidualParameterPartials(compliant, lMT, vMT, v[0], v[1], v[2],
                                                          thetaOf(v, 3))
              .gradient;
        };
        const CompliantResidualPartials c = calcEquilibriumResidualParameterPartials(
            compliant, lMT, vMT, y[0], y[1], y[2], thetaOf(y, 3));
        const Eigen::VectorXd g = test::centralGradient(R, y, kStep);
        const Eigen::MatrixXd H = test::centralJacobian(gradR, y, kStep);
        for (int i = 0; i < 6; ++i) {
          EXPECT_TRUE(test::derivativeMatches(c.gradient[i], g[i])) << "∂R/∂y" << i;
          for (int j = 0; j < 6; ++j)
            EXPECT_TRUE(test::derivativeMatches(c.hessian(i, j), H(i, j)))
                << "∂²R/∂y" << i << "∂y" << j;
        }
        // Rigid: y = (a, λo, λs).
        Eigen::VectorXd r(3);
        r << 0.45, scale, 1.3 - 0.3 * scale;
        auto F = [&](const Eigen::VectorXd& v) {
          return calcRigidNormTendonForceParameterPartials(rigid, lMT, vMT, v[0], {v[1], v[2], 0.0})
              .value;
        };
        auto gradF = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
          return calcRigidNormTendonForceParameterPartials(rigid, lMT, vMT, v[0], {v[1], v[2], 0.0})
              .gradient;
        };
        const RigidForcePartials f =
            calcRigidNormTendonForceParameterPartials(rigid, lMT, vMT, r[0], {r[1], r[2], 0.0});
        const Eigen::VectorXd gf = test::centralGradient(F, r, kStep);
        const Eigen::MatrixXd Hf = test::centralJacobian(gradF, r, kStep);
        for (int i = 0; i < 3; ++i) {
          EXPECT_TRUE(test::derivativeMatches(f.gradient[i], gf[i])) << "∂F/∂y" << i;
          for (int j = 0; j < 3; ++j)
            EXPECT_TRUE(test::derivativeMatches(f.hessian(i, j), Hf(i, j)))
                << "∂²F/∂y" << i << "∂y" << j;
        }
        ++checked;
      }
  EXPECT_EQ(checked, 18);
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

// The fiber length of fiber-length targets: the muscle's own at the nominal parameters, and its
// gradient and Hessian in (F̃T, λo, λs, kT) match fourth-order finite differences.
TEST(DgfParameterPartials, FiberLengthIsTheMusclesOwnAndMatchesFiniteDifferences) {
  const DeGrooteFregly2016Muscle m = pennatedMuscle(false);
  const MuscleParameterValues nominal = nominalParameterValues(m);
  int checked = 0;
  for (double lMT : {0.29, 0.30, 0.31})
    for (double x : {0.05, 0.6, 1.2}) {
      EXPECT_NEAR(calcFiberLengthParameterPartials(m, lMT, x, nominal).value,
                  m.calcOutputs(lMT, 0.0, 0.4, x, 0.0).fiberLength, 1e-14);
      for (double scale : {0.88, 1.12}) {
        Eigen::VectorXd y(4);
        y << x, scale, 1.3 - 0.3 * scale, 30.0 + 8 * (scale - 1);
        auto L = [&](const Eigen::VectorXd& v) {
          return calcFiberLengthParameterPartials(m, lMT, v[0], {v[1], v[2], v[3]}).value;
        };
        auto gradL = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
          return calcFiberLengthParameterPartials(m, lMT, v[0], {v[1], v[2], v[3]}).gradient;
        };
        const FiberLengthPartials f =
            calcFiberLengthParameterPartials(m, lMT, y[0], {y[1], y[2], y[3]});
        const Eigen::VectorXd g = test::centralGradient(L, y, kStep);
        const Eigen::MatrixXd H = test::centralJacobian(gradL, y, kStep);
        for (int i = 0; i < 4; ++i) {
          EXPECT_TRUE(test::derivativeMatches(f.gradient[i], g[i])) << "∂lM/∂y" << i;
          for (int j = 0; j < 4; ++j)
            EXPECT_TRUE(test::derivativeMatches(f.hessian(i, j), H(i, j)))
                << "∂²lM/∂y" << i << "∂y" << j;
        }
        ++checked;
      }
    }
  EXPECT_EQ(checked, 18);
}

}  // namespace
}  // namespace musco
