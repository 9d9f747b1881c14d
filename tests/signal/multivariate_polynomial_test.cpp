// OpenSim's MultivariatePolynomialFunction: the coefficient order (OpenSim's own table and a
// hand-expanded polynomial), the coefficient count, and exact gradient and Hessian against
// central differences.
#include "signal/multivariate_polynomial.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace musco {
namespace {

MultivariatePolynomial make(int dimension, int order, std::vector<double> c) {
  return MultivariatePolynomial({dimension, order, std::move(c)}, "test");
}

TEST(MultivariatePolynomial, OpenSimOrderForThreeVariablesOfOrderThree) {
  // The table in OpenSim's MultivariatePolynomialFunction documentation (X Y Z per index).
  const std::vector<std::vector<int>> expected = {
      {0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {0, 1, 0}, {0, 1, 1}, {0, 1, 2},
      {0, 2, 0}, {0, 2, 1}, {0, 3, 0}, {1, 0, 0}, {1, 0, 1}, {1, 0, 2}, {1, 1, 0},
      {1, 1, 1}, {1, 2, 0}, {2, 0, 0}, {2, 0, 1}, {2, 1, 0}, {3, 0, 0}};
  EXPECT_EQ(MultivariatePolynomial::exponents(3, 3), expected);
}

TEST(MultivariatePolynomial, CoefficientCounts) {
  EXPECT_EQ(MultivariatePolynomial::numCoefficients(1, 5), 6);
  EXPECT_EQ(MultivariatePolynomial::numCoefficients(2, 5), 21);
  EXPECT_EQ(MultivariatePolynomial::numCoefficients(3, 5), 56);
  EXPECT_EQ(MultivariatePolynomial::numCoefficients(4, 5), 126);
  EXPECT_EQ(MultivariatePolynomial::numCoefficients(3, 0), 1);
  for (int d = 1; d <= 5; ++d)
    for (int p = 0; p <= 6; ++p)
      EXPECT_EQ(static_cast<int>(MultivariatePolynomial::exponents(d, p).size()),
                MultivariatePolynomial::numCoefficients(d, p));
}

TEST(MultivariatePolynomial, HandExpandedPolynomial) {
  // d = 2, p = 2: c0 + c1 y + c2 y² + c3 x + c4 x y + c5 x².
  const MultivariatePolynomial p2 = make(2, 2, {0.5, -1.0, 2.0, 3.0, -4.0, 0.25});
  const double x = 0.3, y = -0.7;
  const double expected = 0.5 - 1.0 * y + 2.0 * y * y + 3.0 * x - 4.0 * x * y + 0.25 * x * x;
  EXPECT_NEAR(p2.calcValue(Eigen::Vector2d(x, y)), expected, 1e-15);
  Eigen::VectorXd g(2);
  Eigen::MatrixXd H(2, 2);
  p2.calcHessian(Eigen::Vector2d(x, y), g, H);
  EXPECT_NEAR(g[0], 3.0 - 4.0 * y + 0.5 * x, 1e-15);
  EXPECT_NEAR(g[1], -1.0 + 4.0 * y - 4.0 * x, 1e-15);
  EXPECT_NEAR(H(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(H(0, 1), -4.0, 1e-15);
  EXPECT_NEAR(H(1, 0), -4.0, 1e-15);
  EXPECT_NEAR(H(1, 1), 4.0, 1e-15);

  // d = 3, p = 2 (header example): c2 multiplies z², c4 y·z, c8 x·y.
  std::vector<double> c(10, 0.0);
  c[2] = 1.5;
  c[4] = -2.0;
  c[8] = 0.75;
  const MultivariatePolynomial p3 = make(3, 2, c);
  const Eigen::Vector3d v(0.2, -0.4, 0.9);
  EXPECT_NEAR(p3.calcValue(v), 1.5 * 0.81 - 2.0 * (-0.4 * 0.9) + 0.75 * (0.2 * -0.4), 1e-15);
}

TEST(MultivariatePolynomial, DerivativesMatchCentralDifferences) {
  for (const int d : {1, 2, 3, 4}) {
    const int p = 5, n = MultivariatePolynomial::numCoefficients(d, p);
    std::vector<double> c(n);
    for (int j = 0; j < n; ++j) c[j] = std::sin(1.7 * j + d);  // every term present
    const MultivariatePolynomial poly = make(d, p, c);
    Eigen::VectorXd x(d), g(d), gp(d), gm(d);
    for (int i = 0; i < d; ++i) x[i] = 0.6 * std::cos(2.3 * i + 0.4);
    Eigen::MatrixXd H(d, d);
    const double value = poly.calcHessian(x, g, H);
    EXPECT_EQ(value, poly.calcValue(x));
    const double h = 1e-5;
    double worstGradient = 0, worstHessian = 0;
    for (int k = 0; k < d; ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      const double fd = (poly.calcValue(xp) - poly.calcValue(xm)) / (2 * h);
      worstGradient = std::max(worstGradient, std::abs(fd - g[k]));
      poly.calcGradient(xp, gp);
      poly.calcGradient(xm, gm);
      for (int l = 0; l < d; ++l)
        worstHessian = std::max(worstHessian, std::abs((gp[l] - gm[l]) / (2 * h) - H(l, k)));
    }
    std::printf("dimension %d, order 5: gradient %.2e, Hessian %.2e from central differences\n", d,
                worstGradient, worstHessian);
    EXPECT_LT(worstGradient, 1e-8);
    EXPECT_LT(worstHessian, 1e-8);
    EXPECT_TRUE(H.isApprox(H.transpose(), 0.0));
  }
}

TEST(MultivariatePolynomial, ZeroArgumentAndOrderZero) {
  // 0⁰ = 1 as in OpenSim (std::pow): the constant term survives x = 0.
  const MultivariatePolynomial p = make(2, 1, {0.7, 2.0, -3.0});  // 0.7 + 2y − 3x
  Eigen::VectorXd g(2);
  EXPECT_EQ(p.calcGradient(Eigen::Vector2d::Zero(), g), 0.7);
  EXPECT_EQ(g[0], -3.0);
  EXPECT_EQ(g[1], 2.0);
  EXPECT_EQ(make(3, 0, {0.25}).calcValue(Eigen::Vector3d(1, 2, 3)), 0.25);
}

TEST(MultivariatePolynomial, WrongCoefficientCount) {
  try {
    MultivariatePolynomial({3, 5, std::vector<double>(55, 0.0)}, "paths.xml:12");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "paths.xml:12: MultivariatePolynomialFunction of dimension 3 and order 5 needs "
                 "C(3+5, 5) = 56 coefficients, found 55");
  }
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

TEST(MultivariatePolynomial, TermsAreTheColumnsOfTheFit) {
  // P(x) = Σ_j c_j t_j(x) and ∂P/∂x_k = Σ_j c_j ∂t_j/∂x_k: the rows a least-squares fit uses.
  const int d = 3, p = 4, n = MultivariatePolynomial::numCoefficients(d, p);
  std::vector<double> c(n);
  for (int j = 0; j < n; ++j) c[j] = std::cos(0.9 * j);
  const MultivariatePolynomial poly = make(d, p, c);
  const Eigen::Vector3d x(0.4, -0.3, 1.1);
  Eigen::VectorXd terms(n), gradient(d);
  Eigen::MatrixXd derivatives;
  MultivariatePolynomial::calcTerms(MultivariatePolynomial::exponents(d, p), x, terms,
                                    &derivatives);
  const Eigen::Map<const Eigen::VectorXd> coefficients(c.data(), n);
  const double value = poly.calcGradient(x, gradient);
  EXPECT_NEAR(terms.dot(coefficients), value, 1e-14);
  EXPECT_LT((derivatives * coefficients - gradient).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(terms[0], 1.0);  // the constant term
}

}  // namespace
}  // namespace musco
