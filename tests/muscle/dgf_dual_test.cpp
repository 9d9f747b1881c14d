// Dual2<N>: every operation's gradient and Hessian against central finite differences.
#include <gtest/gtest.h>

#include "dgf_finite_difference.hpp"
#include "muscle/dual.hpp"

namespace musco {
namespace {

// A function touching every operation of dual.hpp, generic in the scalar.
template <class T>
T mixed(const T& x, const T& y) {
  using std::asinh;
  using std::exp;
  using std::log;
  using std::sinh;
  using std::sqrt;
  using std::tanh;
  T r = exp(x * y) / sqrt(x) + log(y) * sinh(x) - asinh(x - 2.0 * y) * tanh(y) - x / y;
  r += 3.0 - (1.0 - x) * 0.5 + 2.0 / (x + y) - (-y) + reciprocal(x * x + 1.0);
  r += 0.25;
  return r;
}

TEST(Dual2, GradientAndHessianMatchFiniteDifferences) {
  const double points[][2] = {{0.3, 0.7}, {1.2, 0.4}, {2.0, 1.5}, {0.9, 2.2}};
  for (const auto& p : points) {
    using D = Dual2<2>;
    const D r = mixed(D::variable(p[0], 0), D::variable(p[1], 1));
    EXPECT_DOUBLE_EQ(r.v, mixed(p[0], p[1]));
    auto f = [](const Eigen::VectorXd& z) { return mixed(z[0], z[1]); };
    auto grad = [](const Eigen::VectorXd& z) {
      const D d = mixed(D::variable(z[0], 0), D::variable(z[1], 1));
      Eigen::VectorXd g(2);
      g << d.g[0], d.g[1];
      return g;
    };
    Eigen::VectorXd z(2);
    z << p[0], p[1];
    const Eigen::VectorXd gfd = test::centralGradient(f, z);
    const Eigen::MatrixXd hfd = test::centralJacobian(grad, z);
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE(test::derivativeMatches(r.g[i], gfd[i])) << "g" << i << " at " << p[0];
      for (int j = 0; j < 2; ++j)
        EXPECT_TRUE(test::derivativeMatches(r.hess(i, j), hfd(i, j)))
            << "h" << i << j << " at " << p[0] << ", " << p[1];
    }
    EXPECT_EQ(r.hess(0, 1), r.hess(1, 0));
  }
}

TEST(Dual2, LiftPlacesAOneVariableExpansion) {
  const Dual2<1> u = exp(Dual2<1>::variable(0.4, 0));
  const Dual2<3> w = lift<3>(u, 2);
  EXPECT_EQ(w.v, u.v);
  EXPECT_EQ(w.g[2], u.g[0]);
  EXPECT_EQ(w.g[0], 0.0);
  EXPECT_EQ(w.hess(2, 2), u.h[0]);
  EXPECT_EQ(w.hess(1, 2), 0.0);
}

}  // namespace
}  // namespace musco
