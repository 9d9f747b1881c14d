// The generic suite (architecture.md habit 6): every function of every test problem, and the
// reusable building blocks, checked for finite values, derivatives against central finite
// differences, and declared-vs-actual sparsity, at random points.
#include <gtest/gtest.h>

#include <random>

#include "ocp/function_check.hpp"
#include "ocp/goals/state_tracking_goal.hpp"
#include "ocp/time_scaled_function.hpp"
#include "test_problems.hpp"

namespace musco::testing {
namespace {

std::vector<std::shared_ptr<const OcpFunction>> registry() {
  std::vector<std::shared_ptr<const OcpFunction>> all;
  all.push_back(std::make_shared<PendulumDynamics>());
  all.push_back(std::make_shared<ImplicitResidual>());
  all.push_back(std::make_shared<NonlinearCost>());
  all.push_back(std::make_shared<NonlinearEndpoint>());
  all.push_back(std::make_shared<LinearFunction>(
      "linear", 4, 3, std::vector<LinearTerm>{{0, 1, 2.0}, {2, 3, -1.5}, {1, 0, 0.25}},
      std::vector<double>{1, 2, 3}));
  all.push_back(std::make_shared<SumOfSquares>(
      "sum of squares", 4, std::vector<SquaredTerm>{{0, 1.0, 0.5}, {3, 0.01, -2.0}}));
  all.push_back(std::make_shared<BrachistochroneDynamics>());
  all.push_back(std::make_shared<FinalTimeGoal>(3));
  // A free final time's scaling, around a nonlinear function (t_f in column 4).
  all.push_back(std::make_shared<TimeScaledFunction>(std::make_shared<BrachistochroneDynamics>(), 4,
                                                     0.2, 1.1));
  all.push_back(
      std::make_shared<TimeScaledFunction>(std::make_shared<FinalTimeGoal>(5), 4, 0.0, 2.0));
  // State tracking: a reference row per grid point (the checks use grid 0..4).
  Eigen::MatrixXd reference(5, 2);
  reference << 0.1, -0.3, 0.2, 0.4, -0.5, 0.0, 1.0, -1.0, 0.7, 0.25;
  all.push_back(std::make_shared<StateTrackingGoal>("state tracking", 4, std::vector<int>{3, 1},
                                                    std::vector<double>{2.0, 0.5}, reference));
  return all;
}

void expectGood(const OcpFunction& f, std::mt19937& rng) {
  std::uniform_real_distribution<double> dist(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> z(f.numInputs()), w(f.numOutputs());
    for (double& v : z) v = dist(rng);
    for (double& v : w) v = dist(rng);
    const PointContext ctx{trial, 0.1 * trial, trial % 2 == 1};
    const FunctionCheck c = checkFunction(f, ctx, z, w);
    EXPECT_TRUE(c.finite) << f.getName();
    EXPECT_LT(c.jacobianError, 1e-6) << c.describe();
    EXPECT_LT(c.hessianError, 1e-6) << c.describe();
    EXPECT_EQ(c.undeclaredJacobian, 0) << c.describe();
    EXPECT_EQ(c.undeclaredHessian, 0) << c.describe();
  }
}

TEST(FunctionRegistry, EveryFunctionHasExactDerivativesAndDeclaresItsSparsity) {
  std::mt19937 rng(42);
  for (const auto& f : registry()) expectGood(*f, rng);
  for (const OcpProblem& p :
       {doubleIntegrator(), linkedDoubleIntegrator(), implicitFirstOrder(true), nonlinearProblem(),
        brachistochrone(), slidingMassMinimumTime()})
    for (const OcpFunction* f : p.functions()) expectGood(*f, rng);
}

// The checker itself must fail on wrong derivatives and on undeclared entries.
class WrongFunction : public OcpFunction {
 public:
  explicit WrongFunction(bool declareAll) : OcpFunction("wrong", 2, 1) {
    if (declareAll)
      setSparsity({{0, 0}, {0, 1}}, {{0, 0}, {1, 1}});
    else
      setSparsity({{0, 0}}, {{0, 0}});
  }
  // y = z0² + z0 z1... declared derivative forgets the z1 terms; z1² Hessian scaled wrong.
  void calc(const PointContext&, const double* z, double* y) const override {
    y[0] = z[0] * z[0] + z[1] * z[1];
  }
  void calcJacobian(const PointContext&, const double* z, double* j) const override {
    j[0] = 2 * z[0];
    if (getJacobianPattern().size() > 1) j[1] = 3 * z[1];  // wrong: should be 2 z1
  }
  void calcHessian(const PointContext&, const double*, const double* w, double* h) const override {
    h[0] = 2 * w[0];
    if (getHessianPattern().size() > 1) h[1] = 3 * w[0];  // consistent with the wrong Jacobian
  }
};

TEST(FunctionCheck, DetectsWrongDerivativesAndUndeclaredSparsity) {
  const FunctionCheck wrong = checkFunction(WrongFunction(true), {}, {0.3, 0.7}, {1.0});
  EXPECT_GT(wrong.jacobianError, 0.1);
  EXPECT_NE(wrong.jacobianWorst.find("Jacobian (0, 1)"), std::string::npos) << wrong.describe();
  const FunctionCheck undeclared = checkFunction(WrongFunction(false), {}, {0.3, 0.7}, {1.0});
  EXPECT_EQ(undeclared.undeclaredJacobian, 1);
  EXPECT_LT(undeclared.jacobianError, 1e-8);
  EXPECT_NE(undeclared.undeclared.find("Jacobian (0, 1)"), std::string::npos);
}

TEST(FunctionCheck, DetectsWrongHessian) {
  class BadHessian : public OcpFunction {
   public:
    BadHessian() : OcpFunction("bad hessian", 1, 1) { setSparsity({{0, 0}}, {{0, 0}}); }
    void calc(const PointContext&, const double* z, double* y) const override {
      y[0] = z[0] * z[0] * z[0];
    }
    void calcJacobian(const PointContext&, const double* z, double* j) const override {
      j[0] = 3 * z[0] * z[0];
    }
    void calcHessian(const PointContext&, const double* z, const double* w,
                     double* h) const override {
      h[0] = 3 * z[0] * w[0];  // should be 6 z w
    }
  };
  const FunctionCheck c = checkFunction(BadHessian(), {}, {0.8}, {2.0});
  EXPECT_GT(c.hessianError, 0.4);
  EXPECT_LT(c.jacobianError, 1e-6);
}

}  // namespace
}  // namespace musco::testing
