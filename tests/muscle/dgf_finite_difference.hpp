#pragma once
// Fourth-order central finite differences for the muscle tests,
//   f'(x) ≈ [8(f(x+h) − f(x−h)) − (f(x+2h) − f(x−2h))]/(12h),  h = 1e-3·max(1, |x|)
// (truncation O(h⁴), round-off O(ε/h): both far below the tolerance), and the comparison rule
// every derivative test uses: |exact − fd| ≤ 1e-6·max(|exact|, 1e-3) (relative 1e-6; an absolute
// 1e-9 floor for entries that are zero or nearly so, where a relative error is meaningless).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

namespace musco::test {

constexpr double kDerivativeRelTol = 1e-6;

inline double fdStep(double x, double scale = 1e-3) { return scale * std::max(1.0, std::abs(x)); }

/// d/dt of f(x + t·e_i) at t = 0 for any f returning a double or an Eigen vector.
/// (The explicit return type evaluates Eigen expressions before the temporaries die.)
template <class F>
auto centralDifference(const F& f, double h) -> std::decay_t<decltype(f(h))> {
  return (8.0 * (f(h) - f(-h)) - (f(2 * h) - f(-2 * h))) / (12.0 * h);
}

/// ∂f/∂x_i by central differences; f: Eigen::VectorXd -> double.
template <class F>
Eigen::VectorXd centralGradient(const F& f, const Eigen::VectorXd& x, double stepScale = 1e-3) {
  Eigen::VectorXd g(x.size());
  for (int i = 0; i < x.size(); ++i) {
    auto along = [&](double t) {
      Eigen::VectorXd y = x;
      y[i] += t;
      return f(y);
    };
    g[i] = centralDifference(along, fdStep(x[i], stepScale));
  }
  return g;
}

/// ∂g/∂x_j by central differences of an exact gradient g: Eigen::VectorXd -> Eigen::VectorXd.
template <class G>
Eigen::MatrixXd centralJacobian(const G& g, const Eigen::VectorXd& x, double stepScale = 1e-3) {
  const Eigen::VectorXd g0 = g(x);
  Eigen::MatrixXd J(g0.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    auto along = [&](double t) -> Eigen::VectorXd {
      Eigen::VectorXd y = x;
      y[j] += t;
      return g(y);
    };
    const Eigen::VectorXd column = centralDifference(along, fdStep(x[j], stepScale));
    for (int i = 0; i < J.rows(); ++i) J(i, j) = column[i];
  }
  return J;
}

inline ::testing::AssertionResult derivativeMatches(double exact, double fd) {
  const double tol = kDerivativeRelTol * std::max(std::abs(exact), 1e-3);
  if (std::isfinite(exact) && std::abs(exact - fd) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "exact " << exact << " vs finite difference " << fd << " (|diff| "
         << std::abs(exact - fd) << " > " << tol << ")";
}

}  // namespace musco::test
