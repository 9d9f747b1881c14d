#pragma once
// The exact derivatives of a wrap routine (its DualL instantiation) against central
// differences of its double evaluation. The outputs are the tangent points r1, r2 (in W), the
// arc and the wrapped length L = |r1 − P1| + arc + |P2 − r2|; the inputs the six coordinates
// of P1, P2 (m). `wrap` is a generic callable, wrap(P1, P2) for Vector3d and Vector3T<DualL>.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/dual.hpp"
#include "model/wrap_common.hpp"

namespace musco {
namespace test {

template <class T>
Eigen::Matrix<T, 8, 1> wrapOutputs(const WrapResultT<T>& r, const Vector3T<T>& P1,
                                   const Vector3T<T>& P2) {
  Eigen::Matrix<T, 8, 1> out;
  out.template head<3>() = r.r1;
  out.template segment<3>(3) = r.r2;
  out[6] = r.arc;
  out[7] = (r.r1 - P1).norm() + r.arc + (P2 - r.r2).norm();
  return out;
}

/// max over outputs and input coordinates of |exact − central difference| (step h, m); the
/// code and hasSurface must be the same at P and at P ± h.
template <class Wrap>
double maxDerivativeError(const Wrap& wrap, const Eigen::Vector3d& P1, const Eigen::Vector3d& P2,
                          double h = 1e-6) {
  const auto base = wrap(P1, P2);
  EXPECT_TRUE(base.hasSurface);
  double worst = 0;
  for (int start = 0; start < 6; start += kDualLanes) {
    Vector3T<DualL> D1 = P1.cast<DualL>(), D2 = P2.cast<DualL>();
    for (int l = 0; l < kDualLanes && start + l < 6; ++l) {
      const int j = start + l;
      (j < 3 ? D1[j] : D2[j - 3]).d[l] = 1.0;
    }
    const WrapResultT<DualL> dual = wrap(D1, D2);
    EXPECT_EQ(dual.code, base.code);
    const Eigen::Matrix<DualL, 8, 1> exact = wrapOutputs(dual, D1, D2);
    for (int l = 0; l < kDualLanes && start + l < 6; ++l) {
      const int j = start + l;
      Eigen::Vector3d P1p = P1, P1m = P1, P2p = P2, P2m = P2;
      if (j < 3) {
        P1p[j] += h;
        P1m[j] -= h;
      } else {
        P2p[j - 3] += h;
        P2m[j - 3] -= h;
      }
      const auto rp = wrap(P1p, P2p), rm = wrap(P1m, P2m);
      EXPECT_EQ(rp.code, base.code);
      EXPECT_EQ(rm.code, base.code);
      EXPECT_EQ(rp.hasSurface, base.hasSurface);
      EXPECT_EQ(rm.hasSurface, base.hasSurface);
      const Eigen::Matrix<double, 8, 1> fd =
          (wrapOutputs(rp, P1p, P2p) - wrapOutputs(rm, P1m, P2m)) / (2 * h);
      for (int i = 0; i < 8; ++i) {
        EXPECT_NEAR(exact[i].v, wrapOutputs(base, P1, P2)[i], 1e-12);
        worst = std::max(worst, std::abs(exact[i].d[l] - fd[i]));
      }
    }
  }
  return worst;
}

}  // namespace test
}  // namespace musco
