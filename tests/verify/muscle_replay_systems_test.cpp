// The replay equations' Jacobians against central finite differences, and the consistent
// initial derivative of the implicit form.
#include "verify/muscle_replay_systems.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "../inverse/synthetic_problem.hpp"

namespace musco::testing {
namespace {

struct Fixture {
  TranscriptionOptions options;
  SyntheticCase c;
  GridInterpolation grid;
  internal::MuscleReplayInputs inputs;
  explicit Fixture(int muscle, bool activationState = true)
      : options(),
        c(syntheticCase(options)),
        grid(c.data.times, options.scheme),
        inputs{&c.muscles[muscle],
               &grid,
               Eigen::VectorXd(),
               c.data.muscleLengths.col(muscle),
               c.data.muscleSpeeds.col(muscle),
               activationState,
               !c.muscles[muscle].isTendonRigid()} {
    const int G = c.data.numGridPoints();
    inputs.speedSlopes = internal::calcThreePointSlopes(c.data.times, inputs.speeds);
    inputs.excitation.resize(G);
    for (int k = 0; k < G; ++k) inputs.excitation[k] = 0.3 + 0.2 * std::sin(9.0 * c.data.times[k]);
  }
};

TEST(MuscleReplaySystems, ThreePointSlopesAreExactForParabolas) {
  // Non-uniform times; the slopes of y = 2 − t + 3t² must be exact (to rounding) everywhere,
  // including the one-sided ends.
  const std::vector<double> t = {0.0, 0.1, 0.25, 0.3, 0.5, 0.9};
  Eigen::VectorXd y(t.size());
  for (size_t k = 0; k < t.size(); ++k) y[k] = 2 - t[k] + 3 * t[k] * t[k];
  const Eigen::VectorXd s = internal::calcThreePointSlopes(t, y);
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(s[k], -1 + 6 * t[k], 1e-12) << k;
}

TEST(MuscleReplaySystems, ExplicitJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> act(0.1, 0.9), force(0.1, 1.2), time(0.0, 0.5);
  double worst = 0;
  for (int muscle : {0, 1, 2})
    for (bool activationState : {true, false}) {
      Fixture f(muscle, activationState);
      if (f.inputs.numStates() == 0) continue;
      internal::MuscleReplayOde ode(f.inputs);
      const int n = ode.numStates();
      for (int trial = 0; trial < 5; ++trial) {
        const double t = time(rng);
        Eigen::VectorXd y(n);
        if (f.inputs.hasActivationState) y[f.inputs.activationIndex()] = act(rng);
        if (f.inputs.hasTendonState) y[f.inputs.tendonIndex()] = force(rng);
        Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n), fd(n, n);
        ASSERT_TRUE(ode.calcJacobian(t, y, J));
        for (int j = 0; j < n; ++j) {
          const double h = 1e-6;
          Eigen::VectorXd yp = y, ym = y, fp(n), fm(n);
          yp[j] += h;
          ym[j] -= h;
          ASSERT_TRUE(ode.calcDerivative(t, yp, fp));
          ASSERT_TRUE(ode.calcDerivative(t, ym, fm));
          fd.col(j) = (fp - fm) / (2 * h);
        }
        const double scale = 1 + fd.cwiseAbs().maxCoeff();
        worst = std::max(worst, (J - fd).cwiseAbs().maxCoeff() / scale);
      }
    }
  std::cout << "explicit: worst relative Jacobian error " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

TEST(MuscleReplaySystems, ImplicitJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> act(0.1, 0.9), force(0.1, 1.2), time(0.0, 0.5),
      rate(-3, 3);
  double worst = 0;
  for (int muscle : {0, 1, 2})
    for (bool activationState : {true, false}) {
      Fixture f(muscle, activationState);
      if (f.inputs.numStates() == 0) continue;
      internal::MuscleReplayDae dae(f.inputs);
      const int n = dae.numStates();
      for (int trial = 0; trial < 5; ++trial) {
        const double t = time(rng), cj = 1 + 100 * act(rng);
        Eigen::VectorXd y(n), yd(n);
        for (int j = 0; j < n; ++j) yd[j] = rate(rng);
        if (f.inputs.hasActivationState) y[f.inputs.activationIndex()] = act(rng);
        if (f.inputs.hasTendonState) y[f.inputs.tendonIndex()] = force(rng);
        Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n), fd(n, n);
        ASSERT_TRUE(dae.calcJacobian(t, cj, y, yd, J));
        for (int j = 0; j < n; ++j) {
          const double h = 1e-6;
          Eigen::VectorXd rp(n), rm(n), sp(n), sm(n), a = y, b = y, c = yd, d = yd;
          a[j] += h;
          b[j] -= h;
          c[j] += h;
          d[j] -= h;
          ASSERT_TRUE(dae.calcResidual(t, a, yd, rp));
          ASSERT_TRUE(dae.calcResidual(t, b, yd, rm));
          ASSERT_TRUE(dae.calcResidual(t, y, c, sp));
          ASSERT_TRUE(dae.calcResidual(t, y, d, sm));
          fd.col(j) = (rp - rm) / (2 * h) + cj * (sp - sm) / (2 * h);
        }
        const double scale = 1 + fd.cwiseAbs().maxCoeff();
        worst = std::max(worst, (J - fd).cwiseAbs().maxCoeff() / scale);
      }
    }
  std::cout << "implicit: worst relative Jacobian error " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

TEST(MuscleReplaySystems, ConsistentDerivativeZeroesTheResidual) {
  for (int muscle : {0, 1}) {
    Fixture f(muscle);
    internal::MuscleReplayDae dae(f.inputs);
    Eigen::VectorXd y(2);
    y << 0.4, 0.6;
    const Eigen::VectorXd yd = dae.calcConsistentDerivative(0.13, y, 0.0);
    Eigen::VectorXd r(2);
    ASSERT_TRUE(dae.calcResidual(0.13, y, yd, r));
    std::cout << f.c.muscles[muscle].getName() << ": residual " << r.transpose()
              << " at ẏ = " << yd.transpose() << "\n";
    EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GT(std::abs(yd[1]), 1e-3);  // a genuine, non-trivial tendon force rate
  }
}

}  // namespace
}  // namespace musco::testing
