#pragma once
// OpenSim's MultivariatePolynomialFunction (OpenSim 4.5, Common/MultivariatePolynomialFunction):
// a polynomial of total degree ≤ p (`order`) in d variables (`dimension`),
//
//   P(x) = Σ_{j=0}^{N−1} c_j · Π_{i=0}^{d−1} x_i^{e_ji},   N = C(d + p, p) coefficients,
//
// with the exponent tuples e_j = (e_j0, …, e_j,d−1) in OpenSim's order: every tuple with
// Σ_i e_ji ≤ p, sorted lexicographically with e_0 the most significant and the last variable
// varying fastest ("ascending powers starting from the last component"). For d = 3, p = 2:
//
//   j   0  1  2  3  4  5  6  7  8  9
//   e  000 001 002 010 011 020 100 101 110 200     i.e. c_2 multiplies z², c_4 y·z, c_8 x·y
//
// (the reverse of the univariate PolynomialFunction, which lists the highest power first).
// Derivatives, exact:
//   ∂P/∂x_k        = Σ_j c_j e_jk x_k^{e_jk − 1} Π_{i≠k} x_i^{e_ji}
//   ∂²P/∂x_k∂x_l   = Σ_j c_j ∂²(Π_i x_i^{e_ji})/∂x_k∂x_l   (symmetric d × d)
// Evaluation sums the nonzero terms, each by repeated multiplication (0⁰ = 1, as std::pow);
// it allocates nothing and keeps no state, so one polynomial serves any number of threads.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "io/model_spec.hpp"

namespace musco {

class MultivariatePolynomial {
 public:
  /// Throws InputError(`where`, …) unless dimension ≥ 1, order ≥ 0 and the coefficient count is
  /// C(dimension + order, order); `where` is "file:line: <element>" of the function.
  MultivariatePolynomial(const MultivariatePolynomialSpec& spec, const std::string& where);

  /// C(d + p, p): the coefficient count of dimension d and order p.
  static int numCoefficients(int dimension, int order);
  /// OpenSim's exponent tuples, in coefficient order (size numCoefficients × dimension).
  static std::vector<std::vector<int>> exponents(int dimension, int order);

  /// The terms t_j(x) = Π_i x_i^{e_ji} for the tuples e_j of `exponents` (size N) and, if
  /// `derivatives` is not null, ∂t_j/∂x_k (dimension × N): the columns of a least-squares fit of
  /// the coefficients (P = Σ_j c_j t_j is linear in c).
  static void calcTerms(const std::vector<std::vector<int>>& exponents,
                        const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> values, Eigen::MatrixXd* derivatives);

  int dimension() const { return dimension_; }
  int order() const { return order_; }
  const std::vector<double>& coefficients() const { return coefficients_; }

  double calcValue(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// P and ∇P (size d).
  double calcGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> gradient) const;
  /// P, ∇P and ∇²P (d × d).
  double calcHessian(const Eigen::Ref<const Eigen::VectorXd>& x,
                     Eigen::Ref<Eigen::VectorXd> gradient,
                     Eigen::Ref<Eigen::MatrixXd> hessian) const;

 private:
  int dimension_ = 0, order_ = 0;
  std::vector<double> coefficients_;
  std::vector<double> termCoefficients_;  ///< the nonzero c_j
  std::vector<int> termExponents_;        ///< their exponent tuples, d per term (row-major)
};

}  // namespace musco
