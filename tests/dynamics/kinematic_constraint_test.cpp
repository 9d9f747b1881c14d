// A point held on a line by a holonomic constraint with multipliers λ (theory guide: kinematic
// constraints), in both transcriptions: the two-link arm's tip slides along the horizontal line
// y = −0.6 m from x = −0.3 to x = 0.3 m in 1 s with minimum effort, in implicit mode.
// Trapezoidal enforces φ at mesh points; Hermite–Simpson φ, φ̇, φ̈ at mesh points, φ at the
// midpoints too, and adds the velocity correction G(q̄)ᵀγ̄ to the midpoint q interpolation.
// Why φ(q̄) = 0 as well: γ̄ exists so that the midpoint q can satisfy the constraint without
// overconstraining the Hermite interpolation (Posa et al. 2016). With φ at mesh points only,
// γ̄ was free: the optimizer moved the midpoints off the manifold (|φ(q̄)| 1.56 m, γ̄ at its
// bound) and its effort fell to 0.229, an unphysical third of the constrained 0.66. Checked: φ at
// every mesh point (≤ 1e-8), the correction active, λ equal to the constraint force that balances
// the closed-form dynamics, and the functions' derivatives against central differences.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "../model/simbody_test_models.hpp"
#include "dynamics/kinematic_constraint_function.hpp"
#include "dynamics/multibody_implicit_residual.hpp"
#include "model/simbody_model.hpp"
#include "nlp/ipopt_solver.hpp"
#include "ocp/function_check.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/ocp_problem.hpp"
#include "ocp/sum_of_squares.hpp"
#include "transcription/transcription.hpp"

namespace musco {
namespace {

constexpr double kForce = 10.0, kLineY = -0.6;
// z = [q0 q1 u0 u1 | x0 x1 | υ0 υ1 λ γ]
enum : int { kQ0, kQ1, kU0, kU1, kX0, kX1, kA0, kA1, kLambda, kGamma, kNz };

MultibodyEvaluator evaluatorOf(const SimbodyModel& model, const test::TwoLink& arm) {
  PointOnLine tip;
  tip.body = 2;  // link2: its point mass sits at (0, −l2, 0), the tip
  tip.station = {0, -arm.l2, 0};
  tip.point = {0, kLineY, 0};
  tip.normals = Eigen::Vector3d(0, 1, 0);
  return MultibodyEvaluator(model, {0, 1}, Eigen::VectorXd::Zero(2), kNz, {{kQ0, kQ1}, {kU0, kU1}},
                            {{0, kForce, kX0}, {1, kForce, kX1}}, nullptr, {tip});
}

/// Joint angles that put the tip at (x, y) with the elbow bent positively.
Eigen::Vector2d inverseKinematics(const test::TwoLink& arm, double x, double y) {
  const double r2 = x * x + y * y;
  const double q1 = std::acos((r2 - arm.l1 * arm.l1 - arm.l2 * arm.l2) / (2 * arm.l1 * arm.l2));
  const double q0 =
      std::atan2(x, -y) - std::atan2(arm.l2 * std::sin(q1), arm.l1 + arm.l2 * std::cos(q1));
  return {q0, q1};
}

OcpProblem slideAlongTheLine(const SimbodyModel& model, const test::TwoLink& arm, Scheme scheme) {
  const Eigen::Vector2d start = inverseKinematics(arm, -0.3, kLineY);
  const Eigen::Vector2d end = inverseKinematics(arm, 0.3, kLineY);
  OcpProblem p(0.0, 1.0);
  for (int i = 0; i < 2; ++i)
    p.addState({"q" + std::to_string(i),
                {-10, 10},
                Bounds::fixed(start[i]),
                Bounds::fixed(end[i]),
                0.5 * (start[i] + end[i])});
  for (int i = 0; i < 2; ++i)
    p.addState({"u" + std::to_string(i), {-50, 50}, Bounds::fixed(0), Bounds::fixed(0), 0});
  for (int i = 0; i < 2; ++i) p.addControl({"x" + std::to_string(i), {-20, 20}, {}, {}, 0});
  for (int i = 0; i < 2; ++i)
    p.addAlgebraic({"udot" + std::to_string(i), {-1000, 1000}, {}, {}, 0});
  p.addAlgebraic({"lambda", {-1e4, 1e4}, {}, {}, 0});
  VariableInfo gamma{"gamma", {-10, 10}, {}, {}, 0};
  gamma.midpointOnly = true;
  p.addAlgebraic(gamma);
  p.setDynamics(std::make_shared<LinearFunction>(
      "q' = u, u' = udot", kNz, 4,
      std::vector<LinearTerm>{{0, kU0, 1.0}, {1, kU1, 1.0}, {2, kA0, 1.0}, {3, kA1, 1.0}}));
  p.addPathConstraint(
      std::make_shared<MultibodyImplicitResidual>(
          evaluatorOf(model, arm), kNz, std::vector<int>{kA0, kA1}, std::vector<int>{kLambda}),
      /*atMidpoints=*/true);
  // Position level at mesh points; Hermite–Simpson also at midpoints, which γ̄ makes possible.
  p.addPathConstraint(std::make_shared<KinematicConstraintFunction>(evaluatorOf(model, arm), kNz,
                                                                    ConstraintLevel::Position),
                      /*atMidpoints=*/scheme == Scheme::HermiteSimpson);
  if (scheme == Scheme::HermiteSimpson) {
    p.addPathConstraint(std::make_shared<KinematicConstraintFunction>(evaluatorOf(model, arm), kNz,
                                                                      ConstraintLevel::Velocity));
    p.addPathConstraint(std::make_shared<KinematicConstraintFunction>(
        evaluatorOf(model, arm), kNz, ConstraintLevel::Acceleration, std::vector<int>{kA0, kA1}));
    p.setMidpointCorrection(std::make_shared<VelocityCorrectionFunction>(
                                evaluatorOf(model, arm), kNz, std::vector<int>{kGamma}),
                            {0, 1});
  }
  p.addCost(std::make_shared<SumOfSquares>(
      "effort", kNz, std::vector<SquaredTerm>{{kX0, 1.0, 0.0}, {kX1, 1.0, 0.0}}));
  return p;
}

TEST(KinematicConstraints, FunctionsHaveTheirDerivatives) {
  const test::TwoLink arm;
  const SimbodyModel model(arm.spec(false));
  std::vector<std::shared_ptr<const OcpFunction>> functions = {
      std::make_shared<MultibodyImplicitResidual>(
          evaluatorOf(model, arm), kNz, std::vector<int>{kA0, kA1}, std::vector<int>{kLambda}),
      std::make_shared<KinematicConstraintFunction>(evaluatorOf(model, arm), kNz,
                                                    ConstraintLevel::Position),
      std::make_shared<KinematicConstraintFunction>(evaluatorOf(model, arm), kNz,
                                                    ConstraintLevel::Velocity),
      std::make_shared<KinematicConstraintFunction>(
          evaluatorOf(model, arm), kNz, ConstraintLevel::Acceleration, std::vector<int>{kA0, kA1}),
      std::make_shared<VelocityCorrectionFunction>(evaluatorOf(model, arm), kNz,
                                                   std::vector<int>{kGamma})};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  for (const auto& f : functions) {
    double jacobian = 0, hessian = 0;
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<double> z(kNz), w(f->numOutputs());
      for (double& v : z) v = d(rng);
      for (double& v : w) v = d(rng);
      const FunctionCheck c = checkFunction(*f, {0, 0.0, false}, z, w, 1e-5, 1e-6);
      const FunctionCheck h = checkFunction(*f, {0, 0.0, false}, z, w, 1e-3, 1e-6);
      EXPECT_EQ(c.undeclaredJacobian, 0) << c.describe();
      EXPECT_EQ(c.undeclaredHessian, 0) << c.describe();
      jacobian = std::max(jacobian, c.jacobianError);
      hessian = std::max(hessian, h.hessianError);
    }
    std::printf("%-36s Jacobian %.2e, Hessian %.2e (relative, vs central differences)\n",
                f->getName().c_str(), jacobian, hessian);
    EXPECT_LT(jacobian, 1e-6) << f->getName();
    EXPECT_LT(hessian, 1e-3) << f->getName();
  }
  // φ̈ against a second difference of φ along q(t) = q + u t + ½ υ t².
  const auto position = functions[1];
  const auto acceleration = functions[3];
  std::vector<double> z(kNz);
  for (double& v : z) v = d(rng);
  double analytic = 0;
  acceleration->calc({0, 0.0, false}, z.data(), &analytic);
  const double h = 1e-4;
  auto phiAt = [&](double t) {
    std::vector<double> zz = z;
    for (int i = 0; i < 2; ++i)
      zz[kQ0 + i] = z[kQ0 + i] + z[kU0 + i] * t + 0.5 * z[kA0 + i] * t * t;
    double phi = 0;
    position->calc({0, 0.0, false}, zz.data(), &phi);
    return phi;
  };
  const double numeric = (phiAt(h) - 2 * phiAt(0) + phiAt(-h)) / (h * h);
  std::printf("acceleration level: %.10f vs second difference of φ %.10f\n", analytic, numeric);
  EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(1.0, std::abs(numeric)));
}

TEST(KinematicConstraints, TipStaysOnTheLineInBothTranscriptions) {
  const test::TwoLink arm;
  const SimbodyModel model(arm.spec(false));
  for (auto [scheme, intervals] :
       {std::pair{Scheme::Trapezoidal, 20}, std::pair{Scheme::HermiteSimpson, 20}}) {
    const OcpProblem problem = slideAlongTheLine(model, arm, scheme);
    TranscriptionOptions options;
    options.scheme = scheme;
    options.numIntervals = intervals;
    const std::unique_ptr<Transcription> t = createTranscription(problem, options);
    IpoptOptions ipopt;
    ipopt.tolerance = 1e-9;
    ipopt.constraintTolerance = 1e-10;
    ipopt.progress = false;
    const SolveResult r = solveWithIpopt(*t, t->initialGuess(), ipopt);
    EXPECT_TRUE(r.success) << toString(scheme) << ": " << r.statusText;
    const Eigen::MatrixXd Z = t->unpackTrajectory(r.x.data());
    const int P = scheme == Scheme::HermiteSimpson ? 2 : 1;
    double worstPhi = 0, worstGamma = 0, worstMidpointPhi = 0, worstForce = 0;
    for (int k = 0; k < Z.rows(); ++k) {
      const double q0 = Z(k, kQ0), q1 = Z(k, kQ1);
      const double tipY = -arm.l1 * std::cos(q0) - arm.l2 * std::cos(q0 + q1);
      if (k % P == 0) {
        worstPhi = std::max(worstPhi, std::abs(tipY - kLineY));
        // λ balances the closed form: M υ + C + G + Gᵀλ = τ, with Gᵀ = ∂(tip y)/∂q.
        const Eigen::Vector2d q(q0, q1), u(Z(k, kU0), Z(k, kU1)), a(Z(k, kA0), Z(k, kA1));
        const Eigen::Vector2d Gt(arm.l1 * std::sin(q0) + arm.l2 * std::sin(q0 + q1),
                                 arm.l2 * std::sin(q0 + q1));
        const Eigen::Vector2d imbalance = arm.inverseDynamics(q, u, a) + Gt * Z(k, kLambda) -
                                          kForce * Eigen::Vector2d(Z(k, kX0), Z(k, kX1));
        worstForce = std::max(worstForce, imbalance.cwiseAbs().maxCoeff());
      } else {
        worstGamma = std::max(worstGamma, std::abs(Z(k, kGamma)));
        worstMidpointPhi = std::max(worstMidpointPhi, std::abs(tipY - kLineY));
      }
    }
    std::printf(
        "tip on a line %-16s %d intervals: |φ| at mesh points %.2e, force balance with λ "
        "%.2e N·m, max |γ̄| %.2e (midpoint |φ| %.2e), objective %.6f, %d iterations\n",
        toString(scheme), intervals, worstPhi, worstForce, worstGamma, worstMidpointPhi,
        r.objective, r.iterations);
    // Measured: |φ| 1.1e-16 (trapezoidal) and 4.8e-12 (Hermite–Simpson; 5.6e-16 at midpoints),
    // force balance 5.8e-15 / 7.6e-14 N·m, γ̄ up to 8.2e-6, objectives 0.664044 / 0.660788.
    EXPECT_LT(worstPhi, 1e-8);
    EXPECT_LT(worstMidpointPhi, scheme == Scheme::HermiteSimpson ? 1e-10 : 1.0);
    EXPECT_LT(worstForce, 1e-10);
    if (scheme == Scheme::HermiteSimpson)
      EXPECT_GT(worstGamma, 1e-6);  // the correction acts
    else
      EXPECT_EQ(worstGamma, 0.0);
  }
}

}  // namespace
}  // namespace musco
