// The goal catalogue of `musco solve` against closed forms, on a 1 kg mass sliding on a
// horizontal rail (q̈ = x: a CoordinateActuator of 1 N with unbounded controls) and the bundled
// pendulum. Minimum-effort motions of the double integrator are cubics, which Hermite–Simpson
// represents exactly:
//   rest to rest over d in T:           ∫ x² dt = 12 d²/T³
//   from rest to q(T) = d, u(T) = v:    ∫ x² dt = (12 d² − 12 d v T + 4 v² T²)/T³
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/table_reader.hpp"
#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::headerNumber;
using test::MuscoRun;
using test::runMusco;
using test::solveProblem;
using test::TempDir;

double first(const Table& t, const char* label) { return t.column(label)[0]; }
double last(const Table& t, const char* label) { return t.column(label)[t.numRows() - 1]; }

const std::string kEffort = "[goals.effort]\ntype = \"control-effort\"\n";
const std::string kRestToRest = std::string("\"") + test::kSliderValue +
                                "\" = { initial = 0 }\n\"" + test::kSliderSpeed +
                                "\" = { initial = 0, final = 0 }\n";

TEST(SolveGoals, AverageSpeedWithAFreeFinalTimeHasItsClosedForm) {
  // min ∫x² + 3 t_f, (q_f − q_0)/t_f = 1, rest to rest: J(T) = 12/T + 3T, T* = 2, J* = 12.
  TempDir dir;
  const Table s =
      solveProblem(dir, "speed",
                   test::sliderProblem(dir, "final = [0.5, 5]\nfinal-guess = 1", kRestToRest,
                                       kEffort + "[goals.time]\ntype = \"final-time\"\nweight = 3\n"
                                                 "[goals.speed]\ntype = \"average-speed\"\n"
                                                 "coordinate = \"/jointset/slider/x\"\nspeed = 1\n"
                                                 "mode = \"endpoint-constraint\"\n"));
  ASSERT_GT(s.numRows(), 0);
  const double tf = s.time.back();
  std::printf(
      "average speed 1 with a free final time: t_f = %.10f (closed form 2), q_f = %.10f, "
      "objective %.10f (12)\n",
      tf, last(s, test::kSliderValue), headerNumber(s, "objective"));
  // README: t_f = 2 and objective 12 to 1e-10 (×3 here).
  EXPECT_NEAR(tf, 2.0, 3e-10);
  EXPECT_NEAR(last(s, test::kSliderValue), 2.0, 3e-10);
  EXPECT_NEAR(headerNumber(s, "objective"), 12.0, 3e-10);
}

TEST(SolveGoals, AverageSpeedAsACostBalancesTheEffort) {
  // T = 1, q_f free: J(d) = 12 d² + 12 (d − 1)², d* = 1/2, J* = 6 (3 each).
  TempDir dir;
  const Table s =
      solveProblem(dir, "speed_cost",
                   test::sliderProblem(dir, "final = 1", kRestToRest,
                                       kEffort + "[goals.speed]\ntype = \"average-speed\"\n"
                                                 "coordinate = \"/jointset/slider/x\"\nspeed = 1\n"
                                                 "weight = 12\n"));
  ASSERT_GT(s.numRows(), 0);
  std::printf("average speed as a cost: q_f = %.10f (closed form 0.5), objective_speed %.10f (3)\n",
              last(s, test::kSliderValue), headerNumber(s, "objective_speed"));
  EXPECT_NEAR(last(s, test::kSliderValue), 0.5, 1e-8);
  EXPECT_NEAR(headerNumber(s, "objective_speed"), 3.0, 1e-7);
  EXPECT_NEAR(headerNumber(s, "objective_effort"), 3.0, 1e-7);
}

TEST(SolveGoals, PeriodicityAndSymmetryHaveTheirClosedForms) {
  TempDir dir;
  const std::string ends =
      std::string("\"") + test::kSliderValue + "\" = { initial = 0, final = 1 }\n";
  // u_f = u_0 free, q 0 → 1 in 1 s: u ≡ 1 with no effort at all.
  const Table periodic = solveProblem(
      dir, "periodic",
      test::sliderProblem(dir, "final = 1", ends,
                          kEffort + "[goals.periodic]\ntype = \"periodicity\"\nvariables = \"" +
                              test::kSliderSpeed + "\"\n"));
  // u_f = −u_0 (Moco's negated pair): the optimum is the rest-to-rest cubic, ∫x² = 12.
  const Table symmetric = solveProblem(
      dir, "symmetric",
      test::sliderProblem(dir, "final = 1", ends,
                          kEffort +
                              "[goals.symmetric]\ntype = \"periodicity\"\npairs = [{ initial = \"" +
                              test::kSliderSpeed + "\", final = \"" + test::kSliderSpeed +
                              "\", negate = true }]\n"));
  // As a cost 2 (u_f − u_0)² with u_0 = 0: J(v) = 12 − 12v + 6v², v* = 1, J* = 6 (2 of it the
  // periodicity term).
  const Table cost = solveProblem(
      dir, "cost",
      test::sliderProblem(dir, "final = 1",
                          ends + "\"" + test::kSliderSpeed + "\" = { initial = 0 }\n",
                          kEffort +
                              "[goals.periodic]\ntype = \"periodicity\"\nmode = \"cost\"\n"
                              "weight = 2\nvariables = [\"" +
                              test::kSliderSpeed + "\"]\n"));
  ASSERT_GT(periodic.numRows() * symmetric.numRows() * cost.numRows(), 0);
  std::printf(
      "periodic speed: u_0 = %.10f, u_f = %.10f (closed form 1), objective %.2e; negated: u_0 = "
      "%.2e, u_f = %.2e, objective %.10f (12); as a cost: u_f = %.10f (1), objective %.10f (6), "
      "objective_periodic %.10f (2)\n",
      first(periodic, test::kSliderSpeed), last(periodic, test::kSliderSpeed),
      headerNumber(periodic, "objective"), first(symmetric, test::kSliderSpeed),
      last(symmetric, test::kSliderSpeed), headerNumber(symmetric, "objective"),
      last(cost, test::kSliderSpeed), headerNumber(cost, "objective"),
      headerNumber(cost, "objective_periodic"));
  EXPECT_NEAR(first(periodic, test::kSliderSpeed), 1.0, 1e-8);
  EXPECT_NEAR(last(periodic, test::kSliderSpeed), 1.0, 1e-8);
  EXPECT_LT(headerNumber(periodic, "objective"), 1e-10);
  EXPECT_NEAR(first(symmetric, test::kSliderSpeed), 0.0, 1e-8);
  EXPECT_NEAR(last(symmetric, test::kSliderSpeed), 0.0, 1e-8);
  EXPECT_NEAR(headerNumber(symmetric, "objective"), 12.0, 1e-7);
  EXPECT_NEAR(last(cost, test::kSliderSpeed), 1.0, 1e-8);
  EXPECT_NEAR(headerNumber(cost, "objective"), 6.0, 1e-7);
  EXPECT_NEAR(headerNumber(cost, "objective_periodic"), 2.0, 1e-7);
}

TEST(SolveGoals, SumOfSquaredStatesHasItsClosedForms) {
  TempDir dir;
  const std::string ends =
      std::string("\"") + test::kSliderValue + "\" = { initial = 0, final = 1 }\n";
  // ∫(q² + u²) with q 0 → 1 in 1 s, speeds free: q = sinh t / sinh 1, J = coth 1. No cost on
  // the control (a singular problem): q and J converge at O(h⁴), the speeds at O(h²) only
  // (u(0.5) off by 8.0e-4, 2.0e-4, 5.0e-5 at 10, 20, 40 intervals; q(0.5) by 1.6e-7, 9.8e-9,
  // 6.2e-10).
  const Table both =
      solveProblem(dir, "both",
                   test::sliderProblem(dir, "final = 1", ends,
                                       "[goals.states]\ntype = \"sum-squared-states\"\n"));
  // Weights: only the speed, twice: u ≡ 1, J = 2.
  const Table speed = solveProblem(
      dir, "speed",
      test::sliderProblem(dir, "final = 1", ends,
                          "[goals.states]\ntype = \"sum-squared-states\"\nweights = { \"" +
                              std::string(test::kSliderValue) + "\" = 0, \"" + test::kSliderSpeed +
                              "\" = 2 }\n"));
  ASSERT_GT(both.numRows() * speed.numRows(), 0);
  ASSERT_NEAR(both.time[10], 0.5, 1e-15);
  const double coth1 = std::cosh(1.0) / std::sinh(1.0);
  const double q = both.column(test::kSliderValue)[10], qExact = std::sinh(0.5) / std::sinh(1.0);
  std::printf(
      "sum of squared states: objective %.12f (coth 1 = %.12f, Δ %.1e), q(0.5) %.10f (Δ %.1e); "
      "speed only ×2: %.12f (2), u_0 %.10f (1)\n",
      headerNumber(both, "objective"), coth1, headerNumber(both, "objective") - coth1, q,
      q - qExact, headerNumber(speed, "objective"), first(speed, test::kSliderSpeed));
  EXPECT_NEAR(headerNumber(both, "objective"), coth1, 1e-6);
  EXPECT_NEAR(q, qExact, 1e-6);
  EXPECT_NEAR(headerNumber(speed, "objective"), 2.0, 1e-8);
  EXPECT_NEAR(first(speed, test::kSliderSpeed), 1.0, 1e-8);
}

TEST(SolveGoals, ImplicitAccelerationsAreTheCubicsAcceleration) {
  // The pendulum in implicit mode, θ 0 → π at rest in 2 s, cost ∫υ² only: the torque is free
  // (within ±10 N·m), so gravity does not matter and θ is the cubic, ∫θ̈² = 12π²/T³.
  TempDir dir;
  std::string problem =
      test::swingUpProblem("final = 2", "[goals.smooth]\ntype = \"implicit-accelerations\"\n",
                           "\n[dynamics]\nmode = \"implicit\"\n");
  const Table s = solveProblem(dir, "smooth", problem);
  ASSERT_GT(s.numRows(), 0);
  const double expected = 12 * M_PI * M_PI / 8;
  std::printf("implicit accelerations: objective %.12f (12π²/8 = %.12f)\n",
              headerNumber(s, "objective"), expected);
  EXPECT_NEAR(headerNumber(s, "objective"), expected, 1e-7 * expected);
}

}  // namespace
}  // namespace musco
