#pragma once
// Central differences of a vector function of one grid point's variables, for the Simbody terms
// of the multibody functions (problem.md §2: finite differences only through Simbody, with
// the structure known: only the declared columns are perturbed).
//   first order:   ∂f/∂z_c ≈ (f(z + h e_c) − f(z − h e_c)) / 2h,        h = δ·max(1, |z_c|)
//   second order:  ∂²(wᵀf)/∂z_a∂z_b ≈ (F(+,+) − F(+,−) − F(−,+) + F(−,−)) / 4 h_a h_b  (a ≠ b)
//                  ∂²(wᵀf)/∂z_a²    ≈ (F(+) − 2F(0) + F(−)) / h_a²
// Errors O(h²) plus rounding ε/h (first) and ε/h² (second): δ = 1e-6 and 1e-4.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace musco::internal {

constexpr double kFirstDerivativeStep = 1e-6;
constexpr double kSecondDerivativeStep = 1e-4;

inline double differenceStep(double value, double relative) {
  return relative * std::max(1.0, std::abs(value));
}

/// For each column c in `columns` (index d): out(d) = ∂f/∂z_c, with eval(zWork, f) writing f at
/// zWork (a copy of z the caller owns; restored after each use).
template <typename Eval>
void centralDifferences(const double* z, std::vector<double>& zWork,
                        const std::vector<int>& columns, Eigen::VectorXd& plus,
                        Eigen::VectorXd& minus, Eval&& eval, Eigen::Ref<Eigen::MatrixXd> out) {
  for (size_t d = 0; d < columns.size(); ++d) {
    const int c = columns[d];
    const double h = differenceStep(z[c], kFirstDerivativeStep);
    zWork[c] = z[c] + h;
    eval(zWork.data(), plus);
    zWork[c] = z[c] - h;
    eval(zWork.data(), minus);
    zWork[c] = z[c];
    out.col(static_cast<Eigen::Index>(d)) = (plus - minus) / (2 * h);
  }
}

/// hessian[e] = ∂²F/∂z_a∂z_b for each pair (a, b) in `pairs`, F(z) = weighted(zWork) a scalar;
/// `relativeStep` δ of h = δ·max(1, |z|).
template <typename Weighted>
void secondDifferences(const double* z, std::vector<double>& zWork,
                       const std::vector<std::pair<int, int>>& pairs, Weighted&& weighted,
                       double* hessian, double relativeStep = kSecondDerivativeStep) {
  if (pairs.empty()) return;
  const double f0 = weighted(zWork.data());
  for (size_t e = 0; e < pairs.size(); ++e) {
    // Not a structured binding: a lambda cannot capture one before C++20 (clang rejects it).
    const int a = pairs[e].first, b = pairs[e].second;
    const double ha = differenceStep(z[a], relativeStep);
    const double hb = differenceStep(z[b], relativeStep);
    auto at = [&](double da, double db) {
      zWork[a] += da;
      zWork[b] += db;
      const double v = weighted(zWork.data());
      zWork[a] = z[a];
      zWork[b] = z[b];
      return v;
    };
    hessian[e] = a == b ? (at(ha, 0) - 2 * f0 + at(-ha, 0)) / (ha * ha)
                        : (at(ha, hb) - at(ha, -hb) - at(-ha, hb) + at(-ha, -hb)) / (4 * ha * hb);
  }
}

}  // namespace musco::internal
