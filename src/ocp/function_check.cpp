#include "ocp/function_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace musco {

namespace {

// Dense J (m × n) from the sparse values.
std::vector<double> denseJacobian(const OcpFunction& f, const PointContext& ctx,
                                  const std::vector<double>& z) {
  std::vector<double> values(f.getJacobianPattern().size());
  f.calcJacobian(ctx, z.data(), values.data());
  std::vector<double> dense(static_cast<size_t>(f.numOutputs()) * f.numInputs(), 0.0);
  for (size_t k = 0; k < values.size(); ++k) {
    const SparsityEntry& e = f.getJacobianPattern()[k];
    dense[static_cast<size_t>(e.row) * f.numInputs() + e.col] += values[k];
  }
  return dense;
}

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

std::string FunctionCheck::describe() const {
  return fmt::format("[{}] [{}] [{}]", jacobianWorst, hessianWorst, undeclared);
}

FunctionCheck checkFunction(const OcpFunction& f, const PointContext& ctx,
                            const std::vector<double>& z, const std::vector<double>& weights,
                            double delta, double zeroTolerance) {
  const int m = f.numOutputs(), n = f.numInputs();
  FunctionCheck out;
  std::vector<double> y(m), jac(f.getJacobianPattern().size()), hess(f.getHessianPattern().size());
  f.calc(ctx, z.data(), y.data());
  f.calcJacobian(ctx, z.data(), jac.data());
  f.calcHessian(ctx, z.data(), weights.data(), hess.data());
  out.finite = allFinite(y) && allFinite(jac) && allFinite(hess);

  std::map<std::pair<int, int>, double> declaredJ, declaredH;
  for (size_t k = 0; k < jac.size(); ++k)
    declaredJ[{f.getJacobianPattern()[k].row, f.getJacobianPattern()[k].col}] += jac[k];
  for (size_t k = 0; k < hess.size(); ++k)
    declaredH[{f.getHessianPattern()[k].row, f.getHessianPattern()[k].col}] += hess[k];

  std::vector<double> zp = z, zm = z, yp(m), ym(m);
  for (int j = 0; j < n; ++j) {
    const double h = delta * std::max(1.0, std::abs(z[j]));
    zp[j] = z[j] + h;
    zm[j] = z[j] - h;
    f.calc(ctx, zp.data(), yp.data());
    f.calc(ctx, zm.data(), ym.data());
    const std::vector<double> jp = denseJacobian(f, ctx, zp), jm = denseJacobian(f, ctx, zm);
    zp[j] = zm[j] = z[j];

    for (int r = 0; r < m; ++r) {
      const double fd = (yp[r] - ym[r]) / (2 * h);
      auto it = declaredJ.find({r, j});
      if (it == declaredJ.end()) {
        if (std::abs(fd) > zeroTolerance) {
          ++out.undeclaredJacobian;
          out.undeclared =
              fmt::format("{}: Jacobian ({}, {}) = {} not declared", f.getName(), r, j, fd);
        }
        continue;
      }
      const double err = std::abs(it->second - fd) / std::max(1.0, std::abs(fd));
      if (err > out.jacobianError) {
        out.jacobianError = err;
        out.jacobianWorst = fmt::format("{}: Jacobian ({}, {}) analytic {} fd {}", f.getName(), r,
                                        j, it->second, fd);
      }
    }
    // Column j of the Hessian of Σ w_r y_r: row k >= j is ∂g_k/∂z_j, g = Jᵀw.
    for (int k = j; k < n; ++k) {
      double fd = 0;
      for (int r = 0; r < m; ++r)
        fd +=
            weights[r] * (jp[static_cast<size_t>(r) * n + k] - jm[static_cast<size_t>(r) * n + k]);
      fd /= 2 * h;
      auto it = declaredH.find({k, j});
      if (it == declaredH.end()) {
        if (std::abs(fd) > zeroTolerance) {
          ++out.undeclaredHessian;
          out.undeclared =
              fmt::format("{}: Hessian ({}, {}) = {} not declared", f.getName(), k, j, fd);
        }
        continue;
      }
      const double err = std::abs(it->second - fd) / std::max(1.0, std::abs(fd));
      if (err > out.hessianError) {
        out.hessianError = err;
        out.hessianWorst = fmt::format("{}: Hessian ({}, {}) analytic {} fd {}", f.getName(), k, j,
                                       it->second, fd);
      }
    }
  }
  return out;
}

}  // namespace musco
