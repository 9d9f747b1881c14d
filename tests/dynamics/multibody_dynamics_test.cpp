// MultibodyExplicitDynamics (dynamics/multibody_explicit_dynamics.hpp) against closed forms and
// finite differences, and in optimal control problems: a pendulum swing-up solved with Simbody
// dynamics equals the same problem with the closed-form pendulum; a double pendulum reaching a
// target with minimum effort reaches it in an independent forward integration, and
// Hermite–Simpson converges at a higher observed order than trapezoidal.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "../model/simbody_test_models.hpp"
#include "../transcription/solved_problem.hpp"
#include "dynamics/multibody_explicit_dynamics.hpp"
#include "dynamics/multibody_implicit_residual.hpp"
#include "io/osim_reader.hpp"
#include "model/simbody_model.hpp"
#include "nlp/ipopt_solver.hpp"
#include "ocp/function_check.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/ocp_problem.hpp"
#include "ocp/sum_of_squares.hpp"
#include "transcription/transcription.hpp"

namespace musco {
namespace {

// z = [q0, q1, u0, u1 | x0, x1]: shoulder and elbow CoordinateActuators of optimal force F.
constexpr double kForce = 10.0;

std::shared_ptr<MultibodyExplicitDynamics> twoLinkDynamics(const SimbodyModel& model) {
  return std::make_shared<MultibodyExplicitDynamics>(
      model, std::vector<int>{0, 1}, Eigen::VectorXd::Zero(2), 6, MultibodyColumns{{0, 1}, {2, 3}},
      std::vector<CoordinateActuation>{{0, kForce, 4}, {1, kForce, 5}});
}

TEST(MultibodyDynamics, TwoLinkAccelerationsMatchTheClosedForm) {
  const test::TwoLink arm;
  const SimbodyModel model(arm.spec(false));
  const auto f = twoLinkDynamics(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  double worst = 0, worstJacobian = 0, worstHessian = 0;
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> z(6), w(4);
    for (double& v : z) v = d(rng);
    for (double& v : w) v = d(rng);
    std::vector<double> y(4);
    f->calc({0, 0.0, false}, z.data(), y.data());
    const Eigen::Vector2d a =
        arm.forwardDynamics({z[0], z[1]}, {z[2], z[3]}, kForce * Eigen::Vector2d(z[4], z[5]));
    worst = std::max({worst, std::abs(y[2] - a[0]), std::abs(y[3] - a[1]), std::abs(y[0] - z[2]),
                      std::abs(y[1] - z[3])});
    // Jacobian against central differences of calc (step 1e-5); the Hessian against central
    // differences of calcJacobian, with a step (1e-3) large enough that the Jacobian's own
    // finite-difference noise (~1e-10) does not dominate.
    const FunctionCheck c = checkFunction(*f, {0, 0.0, false}, z, w, 1e-5, 1e-6);
    const FunctionCheck h = checkFunction(*f, {0, 0.0, false}, z, w, 1e-3, 1e-6);
    EXPECT_TRUE(c.finite);
    EXPECT_EQ(c.undeclaredJacobian, 0) << c.describe();
    EXPECT_EQ(c.undeclaredHessian, 0) << c.describe();
    worstJacobian = std::max(worstJacobian, c.jacobianError);
    worstHessian = std::max(worstHessian, h.hessianError);
  }
  std::printf(
      "two-link Simbody dynamics vs closed form: worst |Δ| %.2e; Jacobian vs independent "
      "central differences %.2e, Hessian %.2e (relative)\n",
      worst, worstJacobian, worstHessian);
  // Measured: 2.7e-13, 4.7e-8, 8.9e-5.
  EXPECT_LT(worst, 1e-11);
  EXPECT_LT(worstJacobian, 2e-7);
  EXPECT_LT(worstHessian, 3e-4);
}

// The bundled models/pendulum/double_pendulum.osim is this two-link arm.
TEST(MultibodyDynamics, BundledDoublePendulumModelIsTheTwoLinkArm) {
  const test::TwoLink arm;
  const SimbodyModel model(
      readOsim(std::string(MUSCO_SOURCE_DIR) + "/models/pendulum/double_pendulum.osim"));
  const auto f = twoLinkDynamics(model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  double worst = 0;
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> z(6), y(4);
    for (double& v : z) v = d(rng);
    f->calc({0, 0.0, false}, z.data(), y.data());
    const Eigen::Vector2d a =
        arm.forwardDynamics({z[0], z[1]}, {z[2], z[3]}, kForce * Eigen::Vector2d(z[4], z[5]));
    worst = std::max({worst, std::abs(y[2] - a[0]), std::abs(y[3] - a[1])});
  }
  std::printf("double_pendulum.osim vs the closed-form two-link arm: worst |Δ udot| %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
}

// ---- Pendulum swing-up: Simbody dynamics vs the closed form --------------------------------

constexpr double kMass = 1.0, kLength = 0.5, kGravity = 9.81;

// θ̈ = (F x − m g l sin θ)/(m l²), z = [θ, ω | x].
class ClosedFormPendulum : public OcpFunction {
 public:
  ClosedFormPendulum() : OcpFunction("closed-form pendulum", 3, 2) {
    setSparsity({{0, 1}, {1, 0}, {1, 2}}, {{0, 0}});
  }
  bool dependsOnTime() const override { return false; }
  void calc(const PointContext&, const double* z, double* y) const override {
    y[0] = z[1];
    y[1] =
        (kForce * z[2] - kMass * kGravity * kLength * std::sin(z[0])) / (kMass * kLength * kLength);
  }
  void calcJacobian(const PointContext&, const double* z, double* j) const override {
    j[0] = 1;
    j[1] = -kGravity * std::cos(z[0]) / kLength;
    j[2] = kForce / (kMass * kLength * kLength);
  }
  void calcHessian(const PointContext&, const double* z, const double* w,
                   double* h) const override {
    h[0] = w[1] * kGravity * std::sin(z[0]) / kLength;
  }
};

OcpProblem swingUp(std::shared_ptr<const OcpFunction> dynamics) {
  OcpProblem p(0.0, 2.0);
  p.addState({"/jointset/pin/theta/value", {-10, 10}, Bounds::fixed(0), Bounds::fixed(M_PI), 0});
  p.addState({"/jointset/pin/theta/speed", {-50, 50}, Bounds::fixed(0), Bounds::fixed(0), 0});
  p.addControl({"/forceset/tau", {-1, 1}, {}, {}, 0});
  p.setDynamics(std::move(dynamics));
  p.addCost(std::make_shared<SumOfSquares>("effort", 3, std::vector<SquaredTerm>{{2, 1.0, 0.0}}));
  return p;
}

using testing::Solved;

Solved solve(const OcpProblem& p, Scheme scheme, int n, const std::string& hessian,
             const Eigen::MatrixXd* guess = nullptr) {
  TranscriptionOptions options;
  options.scheme = scheme;
  options.numIntervals = n;
  IpoptOptions ipopt;
  // Ipopt's limited-memory Hessian cannot reach 1e-8 on these problems (restoration failures):
  // it stops at 1e-6.
  ipopt.tolerance = hessian == "exact" ? 1e-9 : 1e-6;
  ipopt.constraintTolerance = 1e-10;
  ipopt.hessianApproximation = hessian;
  ipopt.maxIterations = 1000;
  return testing::solveProblem(p, options, ipopt, guess);
}

Eigen::MatrixXd linearGuess(const Transcription& t, const std::vector<double>& q0,
                            const std::vector<double>& q1, int nz) {
  const std::vector<double>& times = t.gridTimes();
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(times.size()), nz);
  for (size_t k = 0; k < times.size(); ++k) {
    const double s = (times[k] - times.front()) / (times.back() - times.front());
    for (size_t i = 0; i < q0.size(); ++i) Z(k, i) = q0[i] + s * (q1[i] - q0[i]);
  }
  return Z;
}

TEST(MultibodyDynamics, PendulumSwingUpEqualsTheClosedFormProblem) {
  const SimbodyModel model(test::pendulum(kMass, kLength, kGravity, false));
  const auto simbody = std::make_shared<MultibodyExplicitDynamics>(
      model, std::vector<int>{0}, Eigen::VectorXd::Zero(1), 3, MultibodyColumns{{0}, {1}},
      std::vector<CoordinateActuation>{{0, kForce, 2}});
  const OcpProblem withSimbody = swingUp(simbody);
  const OcpProblem closedForm = swingUp(std::make_shared<ClosedFormPendulum>());
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    TranscriptionOptions o;
    o.scheme = scheme;
    o.numIntervals = 30;
    const Eigen::MatrixXd guess =
        linearGuess(*createTranscription(closedForm, o), {0, 0}, {M_PI, 0}, 3);
    const Solved a = solve(withSimbody, scheme, 30, "exact", &guess);
    const Solved b = solve(closedForm, scheme, 30, "exact", &guess);
    const Solved c = solve(withSimbody, scheme, 30, "limited-memory", &guess);
    ASSERT_TRUE(a.result.success) << a.result.statusText;
    ASSERT_TRUE(b.result.success) << b.result.statusText;
    ASSERT_TRUE(c.result.success) << c.result.statusText;
    const double difference = (a.Z - b.Z).cwiseAbs().maxCoeff();
    const double lbfgs = (c.Z - b.Z).cwiseAbs().maxCoeff();
    std::printf(
        "pendulum swing-up %-16s: Simbody vs closed form max |Δz| %.2e (objective %.8f vs "
        "%.8f); iterations: exact (finite-difference) Hessian %d, closed form %d, "
        "limited-memory %d (max |Δz| %.2e)\n",
        toString(scheme), difference, a.result.objective, b.result.objective, a.result.iterations,
        b.result.iterations, c.result.iterations, lbfgs);
    // Measured: Simbody vs closed form 1.1e-10 / 1.6e-10; limited-memory (stopped at tol 1e-6)
    // 2.7e-3 / 6.8e-4 from the exact-Hessian optimum, in 141 / 82 iterations against 21 / 19.
    EXPECT_LT(difference, 1e-8);
    EXPECT_LT(lbfgs, 4e-3);
    EXPECT_NEAR(a.result.objective, b.result.objective, 1e-7 * b.result.objective);
  }
}

// ---- Double pendulum to a target with minimum effort ---------------------------------------

OcpProblem doublePendulumReach(std::shared_ptr<const OcpFunction> dynamics) {
  OcpProblem p(0.0, 1.0);
  const std::vector<double> target = {M_PI / 2, -M_PI / 4};
  for (int i = 0; i < 2; ++i)
    p.addState({"q" + std::to_string(i), {-10, 10}, Bounds::fixed(0), Bounds::fixed(target[i]), 0});
  for (int i = 0; i < 2; ++i)
    p.addState({"u" + std::to_string(i), {-50, 50}, Bounds::fixed(0), Bounds::fixed(0), 0});
  for (int i = 0; i < 2; ++i) p.addControl({"x" + std::to_string(i), {-10, 10}, {}, {}, 0});
  p.setDynamics(std::move(dynamics));
  p.addCost(std::make_shared<SumOfSquares>("effort", 6,
                                           std::vector<SquaredTerm>{{4, 1.0, 0.0}, {5, 1.0, 0.0}}));
  return p;
}

/// RK4 of the closed-form double pendulum under the controls interpolated as the scheme implies
/// (trapezoidal: linear between grid points; Hermite–Simpson: the quadratic through mesh point,
/// midpoint, mesh point), from z_0; returns the final [q, u].
Eigen::Vector4d integrate(const test::TwoLink& arm, Scheme scheme, const std::vector<double>& times,
                          const Eigen::MatrixXd& Z, int substeps) {
  const int P = scheme == Scheme::HermiteSimpson ? 2 : 1;
  auto control = [&](double t) {
    const int intervals = static_cast<int>(times.size() - 1) / P;
    const double tau = (t - times.front()) / (times.back() - times.front()) * intervals;
    const int i = std::clamp(static_cast<int>(tau), 0, intervals - 1);
    const double s = tau - i;  // 0..1 within interval i
    const int k = i * P;
    if (P == 1)
      return Eigen::Vector2d((1 - s) * Z.row(k).segment<2>(4) + s * Z.row(k + 1).segment<2>(4));
    const double l0 = 2 * (s - 0.5) * (s - 1), l1 = -4 * s * (s - 1), l2 = 2 * s * (s - 0.5);
    return Eigen::Vector2d(l0 * Z.row(k).segment<2>(4) + l1 * Z.row(k + 1).segment<2>(4) +
                           l2 * Z.row(k + 2).segment<2>(4));
  };
  auto rhs = [&](double t, const Eigen::Vector4d& y) {
    Eigen::Vector4d dy;
    dy.head<2>() = y.tail<2>();
    dy.tail<2>() = arm.forwardDynamics(y.head<2>(), y.tail<2>(), kForce * control(t));
    return dy;
  };
  Eigen::Vector4d y = Z.row(0).head<4>().transpose();
  const int steps = substeps * static_cast<int>(times.size() - 1);
  const double h = (times.back() - times.front()) / steps;
  for (int i = 0; i < steps; ++i) {
    const double t = times.front() + i * h;
    const Eigen::Vector4d k1 = rhs(t, y), k2 = rhs(t + h / 2, y + h / 2 * k1),
                          k3 = rhs(t + h / 2, y + h / 2 * k2), k4 = rhs(t + h, y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return y;
}

TEST(MultibodyDynamics, DoublePendulumReachesItsTargetAndHermiteSimpsonConvergesFaster) {
  const test::TwoLink arm;
  const SimbodyModel model(arm.spec(false));
  const OcpProblem problem = doublePendulumReach(twoLinkDynamics(model));
  const Eigen::Vector4d target(M_PI / 2, -M_PI / 4, 0, 0);
  double reference = 0;
  {  // The objective of a fine Hermite–Simpson solve stands in for the exact one.
    const Solved fine = solve(problem, Scheme::HermiteSimpson, 160, "exact");
    ASSERT_TRUE(fine.result.success) << fine.result.statusText;
    reference = fine.result.objective;
  }
  double order[2] = {0, 0};
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    double previous = 0;
    for (int n : {10, 20, 40}) {
      const Solved s = solve(problem, scheme, n, "exact");
      ASSERT_TRUE(s.result.success) << s.result.statusText;
      const double error = std::abs(s.result.objective - reference);
      const Eigen::Vector4d reached = integrate(arm, scheme, s.transcription->gridTimes(), s.Z, 50);
      const double miss = (reached - target).cwiseAbs().maxCoeff();
      const double observed = previous > 0 ? std::log2(previous / miss) : 0;
      std::printf(
          "double pendulum %-16s n %2d: objective %.8f (|Δ| vs n=160 HS %.2e), forward "
          "integration misses the target by %.2e%s, %d iterations\n",
          toString(scheme), n, s.result.objective, error, miss,
          previous > 0 ? (" (order " + std::to_string(observed) + ")").c_str() : "",
          s.result.iterations);
      // Measured at n = 40: Hermite–Simpson 7.2e-5, trapezoidal 2.15e-2.
      if (n == 40) EXPECT_LT(miss, scheme == Scheme::HermiteSimpson ? 1e-4 : 2.5e-2);
      if (previous > 0) order[scheme == Scheme::HermiteSimpson] = observed;
      previous = miss;
    }
  }
  // The observed order of the forward-integration miss (measured 20 → 40: trapezoidal 2.09,
  // Hermite–Simpson 4.19).
  EXPECT_GT(order[1], order[0] + 1.5);
}

// ---- Implicit mode ----------------------------------------------------------------------------

// z = [q0, q1, u0, u1 | x0, x1 | υ0, υ1]
std::shared_ptr<MultibodyImplicitResidual> twoLinkResidual(const SimbodyModel& model) {
  return std::make_shared<MultibodyImplicitResidual>(
      model, std::vector<int>{0, 1}, Eigen::VectorXd::Zero(2), 8, MultibodyColumns{{0, 1}, {2, 3}},
      std::vector<int>{6, 7}, std::vector<CoordinateActuation>{{0, kForce, 4}, {1, kForce, 5}});
}

TEST(MultibodyDynamics, TwoLinkResidualMatchesTheClosedForm) {
  const test::TwoLink arm;
  const SimbodyModel model(arm.spec(false));
  const auto f = twoLinkResidual(model);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  double worst = 0, worstJacobian = 0, worstHessian = 0;
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> z(8), w(2);
    for (double& v : z) v = d(rng);
    for (double& v : w) v = d(rng);
    std::vector<double> r(2);
    f->calc({0, 0.0, false}, z.data(), r.data());
    const Eigen::Vector2d expected = arm.inverseDynamics({z[0], z[1]}, {z[2], z[3]}, {z[6], z[7]}) -
                                     kForce * Eigen::Vector2d(z[4], z[5]);
    worst = std::max({worst, std::abs(r[0] - expected[0]), std::abs(r[1] - expected[1])});
    const FunctionCheck c = checkFunction(*f, {0, 0.0, false}, z, w, 1e-5, 1e-6);
    const FunctionCheck h = checkFunction(*f, {0, 0.0, false}, z, w, 1e-3, 1e-6);
    EXPECT_EQ(c.undeclaredJacobian, 0) << c.describe();
    EXPECT_EQ(c.undeclaredHessian, 0) << c.describe();
    worstJacobian = std::max(worstJacobian, c.jacobianError);
    worstHessian = std::max(worstHessian, h.hessianError);
  }
  std::printf(
      "two-link Simbody residual vs closed form: worst |Δ| %.2e N·m; Jacobian vs "
      "independent central differences %.2e, Hessian %.2e (relative)\n",
      worst, worstJacobian, worstHessian);
  // Measured: 7.1e-15, 2.1e-9, 4.4e-6.
  EXPECT_LT(worst, 1e-13);
  EXPECT_LT(worstJacobian, 1e-8);
  EXPECT_LT(worstHessian, 2e-5);
}

/// The double pendulum problem in implicit form: u̇ = υ (algebraic, |υ| ≤ 1000 rad/s²) and the
/// residual at every grid point.
OcpProblem implicitDoublePendulumReach(const SimbodyModel& model) {
  OcpProblem p(0.0, 1.0);
  const std::vector<double> target = {M_PI / 2, -M_PI / 4};
  for (int i = 0; i < 2; ++i)
    p.addState({"q" + std::to_string(i), {-10, 10}, Bounds::fixed(0), Bounds::fixed(target[i]), 0});
  for (int i = 0; i < 2; ++i)
    p.addState({"u" + std::to_string(i), {-50, 50}, Bounds::fixed(0), Bounds::fixed(0), 0});
  for (int i = 0; i < 2; ++i) p.addControl({"x" + std::to_string(i), {-10, 10}, {}, {}, 0});
  for (int i = 0; i < 2; ++i)
    p.addAlgebraic({"udot" + std::to_string(i), {-1000, 1000}, {}, {}, 0});
  p.setDynamics(std::make_shared<LinearFunction>(
      "q' = u, u' = udot", 8, 4,
      std::vector<LinearTerm>{{0, 2, 1.0}, {1, 3, 1.0}, {2, 6, 1.0}, {3, 7, 1.0}}));
  p.addPathConstraint(twoLinkResidual(model), /*atMidpoints=*/true);
  p.addCost(std::make_shared<SumOfSquares>("effort", 8,
                                           std::vector<SquaredTerm>{{4, 1.0, 0.0}, {5, 1.0, 0.0}}));
  return p;
}

TEST(MultibodyDynamics, ExplicitAndImplicitModesAgree) {
  const test::TwoLink arm;
  const SimbodyModel model(arm.spec(false));
  const OcpProblem explicitProblem = doublePendulumReach(twoLinkDynamics(model));
  const OcpProblem implicitProblem = implicitDoublePendulumReach(model);
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    const Solved e = solve(explicitProblem, scheme, 20, "exact");
    const Solved i = solve(implicitProblem, scheme, 20, "exact");
    ASSERT_TRUE(e.result.success) << e.result.statusText;
    ASSERT_TRUE(i.result.success) << i.result.statusText;
    const double rms =
        std::sqrt((e.Z.leftCols(4) - i.Z.leftCols(4)).squaredNorm() / (e.Z.rows() * 4.0));
    const double controls = (e.Z.middleCols(4, 2) - i.Z.middleCols(4, 2)).cwiseAbs().maxCoeff();
    std::printf(
        "double pendulum %-16s 20 intervals: explicit vs implicit state RMS %.2e, max "
        "|Δ control| %.2e; objectives %.8f / %.8f; iterations %d / %d\n",
        toString(scheme), rms, controls, e.result.objective, i.result.objective,
        e.result.iterations, i.result.iterations);
    // Issue #12: < 1e-3. Measured 1.1e-8 (trapezoidal), 1.7e-9 (Hermite–Simpson): both modes
    // enforce the same equations at the grid points.
    EXPECT_LT(rms, 1e-6);
  }
}

}  // namespace
}  // namespace musco
