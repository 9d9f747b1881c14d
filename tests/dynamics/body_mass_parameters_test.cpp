// Body masses as parameters of the implicit multibody residual (dynamics/body_mass_parameters.hpp):
// the residual at a mass m equals the residual of a model built with that mass (its inertia
// scaled with it), and the two-link arm's closed form; and a body mass is estimated from a
// trajectory it generated (issue #12's acceptance: to 1e-6 relative).
#include "dynamics/body_mass_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "../model/simbody_test_models.hpp"
#include "dynamics/multibody_explicit_dynamics.hpp"
#include "dynamics/multibody_implicit_residual.hpp"
#include "model/simbody_model.hpp"
#include "nlp/ipopt_solver.hpp"
#include "ocp/goals/state_tracking_goal.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/ocp_problem.hpp"
#include "ocp/sum_of_squares.hpp"
#include "transcription/transcription.hpp"

namespace musco {
namespace {

constexpr double kForce = 10.0;
// z = [q0 q1 u0 u1 | x0 x1 | υ0 υ1 | m1 m2]
enum : int { kQ0, kQ1, kU0, kU1, kX0, kX1, kA0, kA1, kM1, kM2, kNz };

MultibodyEvaluator evaluatorOf(const SimbodyModel& model, int numInputs) {
  return MultibodyEvaluator(model, {0, 1}, Eigen::VectorXd::Zero(2), numInputs,
                            {{kQ0, kQ1}, {kU0, kU1}}, {{0, kForce, kX0}, {1, kForce, kX1}},
                            nullptr);
}

/// The residual with `masses` (body, column) as parameters.
std::shared_ptr<MultibodyImplicitResidual> residualOf(const SimbodyModel& model, int numInputs,
                                                      std::vector<BodyMassParameter> masses) {
  MultibodyEvaluator e = evaluatorOf(model, numInputs);
  if (!masses.empty())
    e.setBodyMasses(std::make_shared<BodyMassParameters>(
        model, std::vector<int>{0, 1}, Eigen::VectorXd::Zero(2), nullptr, std::move(masses)));
  return std::make_shared<MultibodyImplicitResidual>(std::move(e), numInputs,
                                                     std::vector<int>{kA0, kA1});
}

TEST(BodyMassParameters, ResidualEqualsTheModelBuiltWithThatMass) {
  const test::TwoLink arm;
  ModelSpec spec = arm.spec(false);
  spec.bodies[1].inertia = {0.05, 0.02, 0.04, 0.003, 0.001, -0.002};
  spec.bodies[2].inertia = {0.02, 0.03, 0.04, 0.001, -0.002, 0.003};
  spec.bodies[2].massCenter = {0.05, -arm.l2, 0.02};
  const SimbodyModel model(spec);
  const auto withMasses = residualOf(model, kNz, {{1, kM1}, {2, kM2}});
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> d(-1.5, 1.5), mass(0.3, 4.0);
  double worst = 0, worstColumn = 0, scale = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<double> z(kNz);
    for (double& v : z) v = d(rng);
    z[kM1] = mass(rng);
    z[kM2] = mass(rng);
    // The same masses in the model itself, inertia per unit mass held.
    ModelSpec scaled = spec;
    for (int b : {1, 2}) {
      const double ratio = z[b == 1 ? kM1 : kM2] / spec.bodies[b].mass;
      scaled.bodies[b].mass *= ratio;
      for (double& i : scaled.bodies[b].inertia) i *= ratio;
    }
    const SimbodyModel built(scaled);
    const auto plain = residualOf(built, kNz, {});
    Eigen::Vector2d r, expected;
    withMasses->calc({0, 0.0, false}, z.data(), r.data());
    plain->calc({0, 0.0, false}, z.data(), expected.data());
    worst = std::max(worst, (r - expected).cwiseAbs().maxCoeff());
    scale = std::max(scale, expected.cwiseAbs().maxCoeff());
    // ∂r/∂m2 (exact, d_p) against the residual's change over a unit of mass (affine).
    std::vector<double> jacobian(withMasses->getJacobianPattern().size());
    withMasses->calcJacobian({0, 0.0, false}, z.data(), jacobian.data());
    std::vector<double> z1 = z;
    z1[kM2] += 1.0;
    Eigen::Vector2d r1;
    withMasses->calc({0, 0.0, false}, z1.data(), r1.data());
    const SparsityPattern& pattern = withMasses->getJacobianPattern();
    for (size_t n = 0; n < pattern.size(); ++n)
      if (pattern[n].col == kM2)
        worstColumn = std::max(worstColumn, std::abs(jacobian[n] - (r1 - r)[pattern[n].row]));
  }
  std::printf(
      "mass parameters vs models built with those masses: worst |Δr| %.2e N·m (of %.2f); "
      "∂r/∂m2 vs a unit step %.2e\n",
      worst, scale, worstColumn);
  EXPECT_LT(worst, 1e-10 * scale);
  EXPECT_LT(worstColumn, 1e-10 * scale);
}

TEST(BodyMassParameters, PointMassArmMatchesTheClosedForm) {
  test::TwoLink arm;
  const SimbodyModel model(arm.spec(false));
  const auto f = residualOf(model, kNz, {{2, kM2}});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  double worst = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<double> z(kNz);
    for (double& v : z) v = d(rng);
    z[kM2] = 0.4 + trial * 0.7;
    Eigen::Vector2d r;
    f->calc({0, 0.0, false}, z.data(), r.data());
    test::TwoLink other = arm;
    other.m2 = z[kM2];
    const Eigen::Vector2d expected =
        other.inverseDynamics({z[kQ0], z[kQ1]}, {z[kU0], z[kU1]}, {z[kA0], z[kA1]}) -
        kForce * Eigen::Vector2d(z[kX0], z[kX1]);
    worst = std::max(worst, (r - expected).cwiseAbs().maxCoeff());
  }
  std::printf("mass parameter vs the closed-form arm: worst |Δr| %.2e N·m\n", worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(BodyMassParameters, ExplicitDynamicsMatchTheClosedForm) {
  test::TwoLink arm;
  const SimbodyModel model(arm.spec(false));
  const MultibodyExplicitDynamics f(
      model, {0, 1}, Eigen::VectorXd::Zero(2), kNz, {{kQ0, kQ1}, {kU0, kU1}, {}, {}},
      {{0, kForce, kX0}, {1, kForce, kX1}}, nullptr, {{1, kM1}, {2, kM2}});
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  double worst = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<double> z(kNz);
    for (double& v : z) v = d(rng);
    z[kM1] = 0.5 + 0.6 * trial;
    z[kM2] = 3.0 - 0.4 * trial;
    Eigen::Vector4d y;
    f.calc({0, 0.0, false}, z.data(), y.data());
    test::TwoLink other = arm;
    other.m1 = z[kM1];
    other.m2 = z[kM2];
    const Eigen::Vector2d expected = other.forwardDynamics(
        {z[kQ0], z[kQ1]}, {z[kU0], z[kU1]}, kForce * Eigen::Vector2d(z[kX0], z[kX1]));
    worst = std::max(worst, (y.tail<2>() - expected).cwiseAbs().maxCoeff());
  }
  std::printf(
      "explicit dynamics with both masses as parameters vs the closed form: worst "
      "|Δu̇| %.2e rad/s²\n",
      worst);
  EXPECT_LT(worst, 1e-10);
}

// ---- Estimation: the arm reaches from rest at (0, 0) to rest at (1, 0.5) rad in 1 s with least
// effort at m2 = 1.5 kg (implicit mode, Hermite–Simpson); then m2 is free in [0.5, 5] kg from a
// guess of 2.5 kg and the states and controls of that solution are tracked.

OcpProblem reachProblem(const SimbodyModel& model, bool massFree, int numInputs) {
  OcpProblem p(0.0, 1.0);
  const double start[2] = {0, 0}, end[2] = {1.0, 0.5};
  for (int i = 0; i < 2; ++i)
    p.addState(
        {"q" + std::to_string(i), {-10, 10}, Bounds::fixed(start[i]), Bounds::fixed(end[i]), 0});
  for (int i = 0; i < 2; ++i)
    p.addState({"u" + std::to_string(i), {-50, 50}, Bounds::fixed(0), Bounds::fixed(0), 0});
  for (int i = 0; i < 2; ++i) p.addControl({"x" + std::to_string(i), {-20, 20}, {}, {}, 0});
  for (int i = 0; i < 2; ++i)
    p.addAlgebraic({"udot" + std::to_string(i), {-1000, 1000}, {}, {}, 0});
  if (massFree) p.addParameter({"/bodyset/link2/mass", {0.5, 5}, {}, {}, 2.5});
  p.setDynamics(std::make_shared<LinearFunction>(
      "q' = u, u' = udot", numInputs, 4,
      std::vector<LinearTerm>{{0, kU0, 1.0}, {1, kU1, 1.0}, {2, kA0, 1.0}, {3, kA1, 1.0}}));
  p.addPathConstraint(
      massFree ? residualOf(model, numInputs, {{2, kM1}}) : residualOf(model, numInputs, {}),
      /*atMidpoints=*/true);
  return p;
}

TEST(BodyMassParameters, AMassIsEstimatedFromTheTrajectoryItGenerated) {
  const test::TwoLink arm;  // m2 = 1.5 kg
  const SimbodyModel model(arm.spec(false));
  TranscriptionOptions options;
  options.scheme = Scheme::HermiteSimpson;
  options.numIntervals = 20;
  IpoptOptions ipopt;
  ipopt.tolerance = 1e-10;
  ipopt.constraintTolerance = 1e-12;
  ipopt.hessianApproximation = "exact";
  ipopt.progress = false;

  OcpProblem generate = reachProblem(model, false, kA1 + 1);
  generate.addCost(std::make_shared<SumOfSquares>(
      "effort", kA1 + 1, std::vector<SquaredTerm>{{kX0, 1.0, 0.0}, {kX1, 1.0, 0.0}}));
  const auto tg = createTranscription(generate, options);
  const SolveResult g = solveWithIpopt(*tg, tg->initialGuess(), ipopt);
  ASSERT_TRUE(g.success) << g.statusText;
  const Eigen::MatrixXd reference = tg->unpackTrajectory(g.x.data()).leftCols(kX1 + 1);

  // The estimation: z = [q0 q1 u0 u1 | x0 x1 | υ0 υ1 | m2], m2 in column kM1.
  OcpProblem estimate = reachProblem(model, true, kM1 + 1);
  estimate.addCost(std::make_shared<StateTrackingGoal>(
      "tracking", kM1 + 1, std::vector<int>{kQ0, kQ1, kU0, kU1, kX0, kX1},
      std::vector<double>(6, 100.0), reference));
  estimate.setGridTimes(tg->gridTimes());
  const auto te = createTranscription(estimate, options);
  const SolveResult e = solveWithIpopt(*te, te->initialGuess(), ipopt);
  ASSERT_TRUE(e.success) << e.statusText;
  const double m2 = te->unpackTrajectory(e.x.data())(0, kM1);
  const double relative = std::abs(m2 - arm.m2) / arm.m2;
  std::printf(
      "estimated m2 = %.12f kg (true %.1f kg, from a guess of 2.5): relative error %.2e, "
      "tracking objective %.2e, %d iterations\n",
      m2, arm.m2, relative, e.objective, e.iterations);
  EXPECT_LT(relative, 1e-6);
}

}  // namespace
}  // namespace musco
