// The SUNDIALS wrappers on a stiff linear system with a closed-form solution:
//   y1' = −y1,  y2' = 999·y1 − 1000·y2,  y(0) = (1, 2)  →  y1 = e^{−t},  y2 = e^{−t} + e^{−1000t}
// (eigenvalues −1 and −1000). CVODES integrates it as ẏ = A y, IDAS as F = ẏ − A y = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "verify/cvodes_integrator.hpp"
#include "verify/idas_integrator.hpp"

namespace musco::testing {
namespace {

Eigen::Matrix2d stiffMatrix() {
  Eigen::Matrix2d A;
  A << -1, 0, 999, -1000;
  return A;
}

Eigen::Vector2d exact(double t) { return {std::exp(-t), std::exp(-t) + std::exp(-1000 * t)}; }

class LinearOde : public ExplicitOdeSystem {
 public:
  int numStates() const override { return 2; }
  bool calcDerivative(double, const Eigen::Ref<const Eigen::VectorXd>& y,
                      Eigen::Ref<Eigen::VectorXd> ydot) const override {
    ydot = stiffMatrix() * y;
    return true;
  }
  bool calcJacobian(double, const Eigen::Ref<const Eigen::VectorXd>&,
                    Eigen::Ref<Eigen::MatrixXd> J) const override {
    J = stiffMatrix();
    return true;
  }
};

class LinearDae : public ImplicitDaeSystem {
 public:
  int numStates() const override { return 2; }
  bool calcResidual(double, const Eigen::Ref<const Eigen::VectorXd>& y,
                    const Eigen::Ref<const Eigen::VectorXd>& ydot,
                    Eigen::Ref<Eigen::VectorXd> r) const override {
    r = ydot - stiffMatrix() * y;
    return true;
  }
  bool calcJacobian(double, double cj, const Eigen::Ref<const Eigen::VectorXd>&,
                    const Eigen::Ref<const Eigen::VectorXd>&,
                    Eigen::Ref<Eigen::MatrixXd> J) const override {
    J = cj * Eigen::Matrix2d::Identity() - stiffMatrix();
    return true;
  }
};

class FailingOde : public LinearOde {
 public:
  bool calcDerivative(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                      Eigen::Ref<Eigen::VectorXd> ydot) const override {
    return t < 0.5 && LinearOde::calcDerivative(t, y, ydot);
  }
};

TEST(CvodesIntegrator, MatchesTheClosedFormOfAStiffSystemWithTheExactJacobian) {
  LinearOde ode;
  CvodesIntegrator cvodes(ode);
  cvodes.initialize(0.0, exact(0.0));
  double worst = 0;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.05 * k;
    ASSERT_TRUE(cvodes.advanceTo(t)) << cvodes.getFailure();
    EXPECT_DOUBLE_EQ(cvodes.getTime(), t);  // stop time: exactly the output time
    worst = std::max(worst, (cvodes.getState() - exact(t)).cwiseAbs().maxCoeff());
  }
  const IntegratorStatistics s = cvodes.getStatistics();
  std::cout << "CVODES: worst error " << worst << ", " << s.steps << " steps, "
            << s.functionEvaluations << " f, " << s.jacobianEvaluations << " J, "
            << s.errorTestFailures << " error-test failures, " << s.nonlinearConvergenceFailures
            << " nonlinear failures\n";
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(s.jacobianEvaluations, 0);
  EXPECT_EQ(s.finiteDifferenceEvaluations, 0);  // the supplied Jacobian is the one used
  // A stiff system: BDF with Newton takes far fewer steps than 1000·T / stability limit.
  EXPECT_LT(s.steps, 2000);
}

TEST(IdasIntegrator, MatchesTheClosedFormOfAStiffSystemWithTheExactJacobian) {
  LinearDae dae;
  IdasIntegrator idas(dae);
  const Eigen::Vector2d y0 = exact(0.0);
  const Eigen::Vector2d yp0 = stiffMatrix() * y0;
  EXPECT_EQ(idas.initialize(0.0, y0, yp0), 0.0);
  double worst = 0;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.05 * k;
    ASSERT_TRUE(idas.advanceTo(t)) << idas.getFailure();
    worst = std::max(worst, (idas.getState() - exact(t)).cwiseAbs().maxCoeff());
  }
  const IntegratorStatistics s = idas.getStatistics();
  std::cout << "IDAS: worst error " << worst << ", " << s.steps << " steps, "
            << s.functionEvaluations << " F, " << s.jacobianEvaluations << " J\n";
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(s.jacobianEvaluations, 0);
  EXPECT_EQ(s.finiteDifferenceEvaluations, 0);
  EXPECT_NEAR((idas.getStateDerivative() - stiffMatrix() * idas.getState()).norm(), 0, 1e-8);
}

TEST(CvodesIntegrator, ReportsAFailureWithTheTimeReached) {
  FailingOde ode;
  CvodesIntegrator cvodes(ode);
  cvodes.initialize(0.0, exact(0.0));
  EXPECT_TRUE(cvodes.advanceTo(0.4));
  EXPECT_FALSE(cvodes.advanceTo(1.0));
  std::cout << cvodes.getFailure() << "\n";
  EXPECT_NE(cvodes.getFailure().find("CVODES stopped at t = 0."), std::string::npos)
      << cvodes.getFailure();
  EXPECT_NE(cvodes.getFailure().find("CV_"), std::string::npos) << cvodes.getFailure();
  EXPECT_GE(cvodes.getTime(), 0.4);
  EXPECT_LT(cvodes.getTime(), 0.5);
}

}  // namespace
}  // namespace musco::testing
