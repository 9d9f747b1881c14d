#include "static_optimization/effort_solver.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace musco {
namespace {

// |x_j| below which W_j is evaluated at this magnitude when p ≠ 2 (W is 0 or ∞ at x = 0).
constexpr double kWeightFloor = 1e-4;
// W_j of a variable at a bound, relative to its free value: keeps A W Aᵀ invertible when every
// variable of a coordinate is clamped (e.g. at the start, λ = 0, x = min_control), so the
// first steps stay of sensible size; small enough not to slow the final Newton steps.
constexpr double kClampedWeight = 1e-6;
// Below this relative equality residual φ changes by less than its rounding, so a step that
// reduces the residual is accepted without the Armijo test.
constexpr double kRoundingResidual = 1e-6;
// Sufficient ascent in the backtracking. Not the usual 1e-4: for p > 2, φ grows like |λ|^{p/(p−1)}
// near λ = 0 and a Newton step can jump to the mirror point with almost the same φ; a weak
// test accepts such jumps and the iterates oscillate.
constexpr double kArmijo = 0.1;
// Ascent predicted by the Newton step, gᵀΔ, relative to |φ|, below which φ's rounding decides
// the Armijo test: with large A W Aᵀ (muscles of F̂ in the thousands of N) a residual g moves φ
// by only ~gᵀ(A W Aᵀ)⁻¹g, so the residual can still be 1e-4 of b where every step looks flat in
// φ. The smaller equality residual is the test there, as near the optimum. (Measured: a
// rajagopal80 frame stalled at ‖Ax − b‖ = 1.2e-4 for 5000 iterations; now 4 iterations.)
constexpr double kPhiRounding = 1e-10;

struct Effort {
  double p;
  // The unconstrained minimiser of |x|^p − s x.
  double argmin(double s) const {
    if (p == 2.0) return 0.5 * s;
    const double m = std::pow(std::abs(s) / p, 1.0 / (p - 1.0));
    return s < 0 ? -m : m;
  }
  double curvatureInverse(double x) const {
    if (p == 2.0) return 0.5;
    const double ax = std::max(std::abs(x), kWeightFloor);
    return 1.0 / (p * (p - 1.0) * std::pow(ax, p - 2.0));
  }
};

// x(λ), W and φ(λ) for the multipliers `lambda`.
double evaluateDual(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const Effort& f,
                    const Eigen::VectorXd& lambda, Eigen::VectorXd& s, Eigen::VectorXd& x,
                    Eigen::VectorXd* w) {
  s.noalias() = A.transpose() * lambda;
  double phi = lambda.dot(b);
  for (Eigen::Index j = 0; j < s.size(); ++j) {
    const double free = f.argmin(s[j]);
    const double xj = std::clamp(free, lower[j], upper[j]);
    x[j] = xj;
    phi += calcEffort(xj, f.p) - s[j] * xj;
    if (w)
      (*w)[j] = (free > lower[j] && free < upper[j]) ? f.curvatureInverse(xj)
                                                     : kClampedWeight * f.curvatureInverse(xj);
  }
  return phi;
}

}  // namespace

double calcEffort(double x, double exponent) {
  return exponent == 2.0 ? x * x : std::pow(std::abs(x), exponent);
}

EffortSolverStatus solveEffortProblem(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                      const EffortSolverOptions& options, EffortSolverWorkspace& ws,
                                      Eigen::VectorXd& x, Eigen::VectorXd& lambda) {
  const Eigen::Index E = A.rows(), n = A.cols();
  if (b.size() != E || lower.size() != n || upper.size() != n)
    throw Error("solveEffortProblem: sizes of A, b and the bounds disagree");
  if (!(options.exponent > 1.0))
    throw Error("solveEffortProblem: the exponent must be > 1, got " +
                std::to_string(options.exponent));
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(lower[j] <= upper[j]))
      throw Error("solveEffortProblem: lower bound above upper bound for variable " +
                  std::to_string(j));

  if (options.exponent != 2.0 && lambda.size() != E) {
    // Start from the p = 2 multipliers, rescaled so that the free x match to first order
    // around x ~ 1 (s_p = p·x^{p−1} vs s_2 = 2x).
    EffortSolverOptions quadratic = options;
    quadratic.exponent = 2.0;
    solveEffortProblem(A, b, lower, upper, quadratic, ws, x, lambda);
    lambda *= options.exponent / 2.0;
  }
  if (lambda.size() != E) lambda.setZero(E);
  x.resize(n);
  ws.s.resize(n);
  ws.w.resize(n);
  ws.trialX.resize(n);
  const Effort f{options.exponent};
  const double tol = options.tolerance * (1.0 + b.lpNorm<Eigen::Infinity>());
  const double nearTol = kRoundingResidual * (1.0 + b.lpNorm<Eigen::Infinity>());
  double aScale = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) aScale = std::max(aScale, A.col(j).squaredNorm());

  EffortSolverStatus status;
  double phi = evaluateDual(A, b, lower, upper, f, lambda, ws.s, x, &ws.w);
  for (;;) {
    ws.g = b;
    ws.g.noalias() -= A * x;
    status.residual = E ? ws.g.lpNorm<Eigen::Infinity>() : 0.0;
    if (status.residual <= tol) {
      status.converged = true;
      break;
    }
    if (status.iterations >= options.maxIterations) break;
    ++status.iterations;

    ws.aw = A * ws.w.asDiagonal();
    ws.hessian.noalias() = ws.aw * A.transpose();
    const double delta =
        1e-14 * (E ? ws.hessian.diagonal().maxCoeff() : 0.0) + 1e-14 * aScale + 1e-300;
    ws.hessian.diagonal().array() += delta;
    ws.ldlt.compute(ws.hessian);
    ws.step = ws.ldlt.solve(ws.g);
    const double slope = ws.g.dot(ws.step);
    if (!(slope > 0)) break;  // not an ascent direction: numerical breakdown

    double t = 1.0;
    bool accepted = false;
    for (int k = 0; k < 60; ++k, t *= 0.5) {
      ws.trialLambda = lambda + t * ws.step;
      const double trialPhi =
          evaluateDual(A, b, lower, upper, f, ws.trialLambda, ws.s, ws.trialX, nullptr);
      ws.ax.noalias() = A * ws.trialX;
      const double trialResidual = (b - ws.ax).lpNorm<Eigen::Infinity>();
      // Armijo on φ; near the optimum, or wherever φ changes below its rounding, a smaller
      // equality residual is the better test.
      if (trialPhi >= phi + kArmijo * t * slope ||
          ((status.residual <= nearTol || slope <= kPhiRounding * (1.0 + std::abs(phi))) &&
           trialResidual < status.residual)) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    lambda = ws.trialLambda;
    phi = evaluateDual(A, b, lower, upper, f, lambda, ws.s, x, &ws.w);
  }
  return status;
}

}  // namespace musco
