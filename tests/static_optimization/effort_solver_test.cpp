// The static-optimization per-frame solver (static_optimization/effort_solver.hpp) against closed
// forms, active bounds, a brute-force enumeration of active sets (p = 2) and feasible-direction
// optimality checks (p ≠ 2) on random small problems.
#include "static_optimization/effort_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include "common/error.hpp"

namespace musco {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

struct Solved {
  EffortSolverStatus status;
  Eigen::VectorXd x, lambda;
};

Solved solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
             const Eigen::VectorXd& hi, double p = 2.0) {
  EffortSolverWorkspace ws;
  EffortSolverOptions options;
  options.exponent = p;
  Solved s;
  s.status = solveEffortProblem(A, b, lo, hi, options, ws, s.x, s.lambda);
  return s;
}

TEST(EffortSolver, OneMusclePerCoordinateIsBOverFhat) {
  // A = diag(r_j F̂_j): each coordinate has its own muscle, x_j = b_j / (r_j F̂_j).
  const Eigen::Vector4d r(0.05, -0.03, 0.04, 0.02), fhat(1200, 800, 300, 2500);
  const Eigen::Vector4d b(20, 9, -6, 30);
  const Eigen::MatrixXd A = (r.array() * fhat.array()).matrix().asDiagonal();
  const Solved s = solve(A, b, Eigen::Vector4d::Constant(-kInf), Eigen::Vector4d::Constant(kInf));
  ASSERT_TRUE(s.status.converged);
  double worst = 0;
  for (int j = 0; j < 4; ++j) worst = std::max(worst, std::abs(s.x[j] - b[j] / (r[j] * fhat[j])));
  std::cout << "one muscle per coordinate: max |x − b/(r F̂)| = " << worst << " after "
            << s.status.iterations << " iteration(s)\n";
  EXPECT_LT(worst, 1e-12);
}

// min Σ|x_j|^p s.t. c1 x1 + c2 x2 = b: p x_j^{p−1} = λ c_j → x_j = c_j^{1/(p−1)} b / Σ
// c_i^{p/(p−1)}.
void checkTwoMuscles(double p) {
  const double c1 = 0.05 * 1500, c2 = 0.03 * 600, b = 40;
  Eigen::MatrixXd A(1, 2);
  A << c1, c2;
  const Solved s = solve(A, Eigen::VectorXd::Constant(1, b), Eigen::Vector2d::Zero(),
                         Eigen::Vector2d::Constant(kInf), p);
  ASSERT_TRUE(s.status.converged);
  const double q = 1.0 / (p - 1.0);
  const double denom = std::pow(c1, p * q) + std::pow(c2, p * q);
  const double x1 = std::pow(c1, q) * b / denom, x2 = std::pow(c2, q) * b / denom;
  const double err = std::max(std::abs(s.x[0] - x1), std::abs(s.x[1] - x2));
  std::cout << "two muscles, p = " << p << ": max |x − Lagrange| = " << err << " ("
            << s.status.iterations << " iterations)\n";
  EXPECT_LT(err, 1e-9 * x1);
}

TEST(EffortSolver, TwoMusclesMatchTheLagrangeSolution) {
  checkTwoMuscles(2.0);
  checkTwoMuscles(3.0);
  checkTwoMuscles(1.5);
}

TEST(EffortSolver, UpperBoundActive) {
  // Unconstrained x1 = 100·150/10100 = 1.485 > 1: x1 = 1 and x2 carries the rest, (150−100)/10.
  Eigen::MatrixXd A(1, 2);
  A << 100, 10;
  const Solved s = solve(A, Eigen::VectorXd::Constant(1, 150), Eigen::Vector2d::Constant(0.01),
                         Eigen::Vector2d(1.0, 10.0));
  ASSERT_TRUE(s.status.converged);
  EXPECT_DOUBLE_EQ(s.x[0], 1.0);
  EXPECT_NEAR(s.x[1], 5.0, 1e-9);  // the solver's residual tolerance, 1e-10·(1 + |b|), over 10
}

TEST(EffortSolver, LowerBoundActive) {
  // An antagonist (negative gain) would go negative: it stays at min_control 0.01 and the
  // agonist makes up for it, x1 = (50 + 10·0.01)/100.
  Eigen::MatrixXd A(1, 2);
  A << 100, -10;
  const Solved s = solve(A, Eigen::VectorXd::Constant(1, 50), Eigen::Vector2d::Constant(0.01),
                         Eigen::Vector2d::Constant(1.0));
  ASSERT_TRUE(s.status.converged);
  EXPECT_DOUBLE_EQ(s.x[1], 0.01);
  EXPECT_NEAR(s.x[0], 0.501, 1e-9);
}

TEST(EffortSolver, InfeasibleWithinBoundsReportsFailureAndStaysInBounds) {
  Eigen::MatrixXd A(1, 2);
  A << 100, 10;
  const Solved s = solve(A, Eigen::VectorXd::Constant(1, 500), Eigen::Vector2d::Constant(0.01),
                         Eigen::Vector2d::Constant(1.0));
  EXPECT_FALSE(s.status.converged);
  EXPECT_NEAR(s.status.residual, 500 - 110, 1e-6);
  EXPECT_DOUBLE_EQ(s.x[0], 1.0);
  EXPECT_DOUBLE_EQ(s.x[1], 1.0);
}

TEST(EffortSolver, BadArgumentsThrow) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(1, 1);
  Eigen::VectorXd x, lambda;
  EffortSolverWorkspace ws;
  EffortSolverOptions options;
  options.exponent = 1.0;
  EXPECT_THROW(solveEffortProblem(A, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1),
                                  Eigen::VectorXd::Ones(1), options, ws, x, lambda),
               Error);
  options.exponent = 2.0;
  EXPECT_THROW(solveEffortProblem(A, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1),
                                  Eigen::VectorXd::Zero(1), options, ws, x, lambda),
               Error);
}

// A random problem with a known feasible point strictly inside the bounds.
struct RandomProblem {
  Eigen::MatrixXd A;
  Eigen::VectorXd b, lo, hi;
};

RandomProblem randomProblem(std::mt19937& rng, int E, int n) {
  std::uniform_real_distribution<double> u(-1, 1);
  RandomProblem P;
  P.A = Eigen::MatrixXd::NullaryExpr(E, n, [&] { return 50 * u(rng); });
  P.lo.resize(n);
  P.hi.resize(n);
  Eigen::VectorXd feasible(n);
  for (int j = 0; j < n; ++j) {
    const int kind = static_cast<int>(rng() % 4);  // muscle-like, two-sided, unbounded, one-sided
    P.lo[j] = kind == 0 ? 0.01 : kind == 1 ? -1.0 : kind == 2 ? -kInf : -0.5;
    P.hi[j] = kind == 0 ? 1.0 : kind == 1 ? 1.0 : kind == 2 ? kInf : kInf;
    const double l = std::isfinite(P.lo[j]) ? P.lo[j] : -2.0,
                 h = std::isfinite(P.hi[j]) ? P.hi[j] : 2.0;
    feasible[j] = l + (h - l) * (0.5 + 0.45 * u(rng));
  }
  P.b = P.A * feasible;
  return P;
}

// Brute force for p = 2: every assignment of each variable to {free, lower, upper}; the free
// part is the least-norm solution of the remaining equations; the best feasible candidate is
// the optimum.
double bruteForceOptimum(const RandomProblem& P, Eigen::VectorXd& best) {
  const int n = static_cast<int>(P.A.cols());
  int combos = 1;
  for (int j = 0; j < n; ++j) combos *= 3;
  double bestCost = kInf;
  for (int c = 0; c < combos; ++c) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<int> freeVars;
    bool ok = true;
    for (int j = 0, code = c; j < n; ++j, code /= 3) {
      const int k = code % 3;
      if (k == 0)
        freeVars.push_back(j);
      else if (k == 1)
        ok &= std::isfinite(P.lo[j]), x[j] = P.lo[j];
      else
        ok &= std::isfinite(P.hi[j]), x[j] = P.hi[j];
    }
    if (!ok) continue;
    Eigen::VectorXd r = P.b;
    for (int j = 0; j < n; ++j)
      if (std::find(freeVars.begin(), freeVars.end(), j) == freeVars.end()) r -= P.A.col(j) * x[j];
    Eigen::MatrixXd AF(P.A.rows(), static_cast<int>(freeVars.size()));
    for (size_t i = 0; i < freeVars.size(); ++i) AF.col(static_cast<int>(i)) = P.A.col(freeVars[i]);
    const Eigen::VectorXd xF = freeVars.empty()
                                   ? Eigen::VectorXd()
                                   : Eigen::VectorXd(AF.completeOrthogonalDecomposition().solve(r));
    if (((freeVars.empty() ? -r : Eigen::VectorXd(AF * xF - r))).norm() > 1e-9 * (1 + r.norm()))
      continue;
    for (size_t i = 0; i < freeVars.size(); ++i) x[freeVars[i]] = xF[static_cast<int>(i)];
    bool inBounds = true;
    for (int j = 0; j < n; ++j) inBounds &= x[j] >= P.lo[j] - 1e-12 && x[j] <= P.hi[j] + 1e-12;
    if (!inBounds) continue;
    const double cost = x.squaredNorm();
    if (cost < bestCost) bestCost = cost, best = x;
  }
  return bestCost;
}

// KKT with the returned multipliers: μ = ∇f(x) − Aᵀλ is 0 on free variables, ≥ 0 at a lower
// bound and ≤ 0 at an upper one; A x = b.
double kktViolation(const RandomProblem& P, const Solved& s, double p) {
  double worst = (P.A * s.x - P.b).lpNorm<Eigen::Infinity>() / (1 + P.b.lpNorm<Eigen::Infinity>());
  const Eigen::VectorXd mult = P.A.transpose() * s.lambda;
  for (int j = 0; j < s.x.size(); ++j) {
    const double grad = p * std::pow(std::abs(s.x[j]), p - 1) * (s.x[j] < 0 ? -1 : 1);
    const double mu = grad - mult[j];
    const double scale = 1 + std::abs(grad);
    if (s.x[j] == P.lo[j])
      worst = std::max(worst, -mu / scale);
    else if (s.x[j] == P.hi[j])
      worst = std::max(worst, mu / scale);
    else
      worst = std::max(worst, std::abs(mu) / scale);
  }
  return worst;
}

TEST(EffortSolver, RandomProblemsMatchBruteForceAndKkt) {
  std::mt19937 rng(12345);
  double worstCost = 0, worstX = 0, worstKkt = 0;
  int maxIterations = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int E = 1 + static_cast<int>(rng() % 3), n = E + 1 + static_cast<int>(rng() % 5);
    const RandomProblem P = randomProblem(rng, E, n);
    const Solved s = solve(P.A, P.b, P.lo, P.hi);
    ASSERT_TRUE(s.status.converged) << "trial " << trial;
    Eigen::VectorXd best;
    const double bestCost = bruteForceOptimum(P, best);
    ASSERT_TRUE(std::isfinite(bestCost)) << "trial " << trial;
    worstCost = std::max(worstCost, std::abs(s.x.squaredNorm() - bestCost) / (1 + bestCost));
    worstX = std::max(worstX, (s.x - best).lpNorm<Eigen::Infinity>());
    worstKkt = std::max(worstKkt, kktViolation(P, s, 2.0));
    maxIterations = std::max(maxIterations, s.status.iterations);
  }
  std::cout << "300 random problems, p = 2: worst relative cost gap " << worstCost
            << ", worst |x − brute force| " << worstX << ", worst KKT violation " << worstKkt
            << ", most iterations " << maxIterations << "\n";
  EXPECT_LT(worstCost, 1e-9);
  EXPECT_LT(worstX, 1e-7);
  EXPECT_LT(worstKkt, 1e-9);
}

// For p ≠ 2: no feasible direction (null space of A, inward at active bounds) decreases the
// objective, and KKT holds with the returned multipliers.
TEST(EffortSolver, RandomProblemsOtherExponentsAreOptimal) {
  std::mt19937 rng(777);
  std::normal_distribution<double> normal;
  for (double p : {1.5, 3.0}) {
    double worstKkt = 0, worstDecrease = 0;
    int maxIterations = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const int E = 1 + static_cast<int>(rng() % 3), n = E + 1 + static_cast<int>(rng() % 5);
      const RandomProblem P = randomProblem(rng, E, n);
      const Solved s = solve(P.A, P.b, P.lo, P.hi, p);
      ASSERT_TRUE(s.status.converged)
          << "p " << p << " trial " << trial << ": " << s.status.iterations
          << " iterations, residual " << s.status.residual << "\nA " << P.A << "\nb "
          << P.b.transpose() << "\nlo " << P.lo.transpose() << "\nhi " << P.hi.transpose() << "\nx "
          << s.x.transpose();
      worstKkt = std::max(worstKkt, kktViolation(P, s, p));
      maxIterations = std::max(maxIterations, s.status.iterations);
      const Eigen::MatrixXd N = P.A.fullPivLu().kernel();
      double f0 = 0;
      for (int j = 0; j < n; ++j) f0 += calcEffort(s.x[j], p);
      for (int k = 0; k < 100; ++k) {
        Eigen::VectorXd d = N * Eigen::VectorXd::NullaryExpr(N.cols(), [&] { return normal(rng); });
        double step = 1e-4;
        bool inside = true;
        for (int j = 0; j < n; ++j) {
          const double y = s.x[j] + step * d[j];
          inside &= y >= P.lo[j] && y <= P.hi[j];
        }
        if (!inside) continue;
        double f1 = 0;
        for (int j = 0; j < n; ++j) f1 += calcEffort(s.x[j] + step * d[j], p);
        worstDecrease = std::max(worstDecrease, (f0 - f1) / (1 + f0));
      }
    }
    std::cout << "200 random problems, p = " << p << ": worst KKT violation " << worstKkt
              << ", worst relative decrease along feasible directions " << worstDecrease
              << ", most iterations " << maxIterations << "\n";
    EXPECT_LT(worstKkt, 1e-8);
    EXPECT_LT(worstDecrease, 1e-12);
  }
}

// A real frame (tests/static_optimization/data/flat_dual_frame.txt, rajagopal80 at 1.235 s) on
// which the Newton ascent stalled at ‖Ax − b‖ = 1.2e-4: with A W Aᵀ ~ 2.5e4 every remaining step
// changes φ ≈ 4669 by less than its rounding, so Armijo on φ rejected them all. Solved to the
// tolerance, KKT included.
TEST(EffortSolver, FrameWhereTheDualIsFlatToRoundingConverges) {
  std::ifstream in(std::string(MUSCO_SOURCE_DIR) +
                   "/tests/static_optimization/data/flat_dual_frame.txt");
  ASSERT_TRUE(in.good());
  std::string comment;
  std::getline(in, comment);
  int E = 0, n = 0;
  in >> E >> n;
  ASSERT_EQ(E, 16);
  ASSERT_EQ(n, 102);
  RandomProblem P{Eigen::MatrixXd(E, n), Eigen::VectorXd(E), Eigen::VectorXd(n),
                  Eigen::VectorXd(n)};
  for (int i = 0; i < E; ++i)
    for (int j = 0; j < n; ++j) in >> P.A(i, j);
  for (int i = 0; i < E; ++i) in >> P.b[i];
  for (int j = 0; j < n; ++j) {
    std::string lo, hi;  // "inf" / "-inf" are not read by operator>> into a double
    in >> lo >> hi;
    P.lo[j] = std::stod(lo);
    P.hi[j] = std::stod(hi);
  }
  ASSERT_FALSE(in.fail());
  const Solved s = solve(P.A, P.b, P.lo, P.hi);
  const double kkt = kktViolation(P, s, 2.0);
  std::cout << "flat-dual frame: " << s.status.iterations << " iterations, |Ax - b| "
            << s.status.residual << ", KKT violation " << kkt << "\n";
  EXPECT_TRUE(s.status.converged);
  EXPECT_LT(s.status.residual, 1e-10 * (1 + P.b.lpNorm<Eigen::Infinity>()));
  EXPECT_LT(kkt, 1e-8);
}

}  // namespace
}  // namespace musco
