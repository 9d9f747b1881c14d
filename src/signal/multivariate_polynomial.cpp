#include "signal/multivariate_polynomial.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

namespace {

double power(double x, int e) {
  double y = 1.0;
  for (int i = 0; i < e; ++i) y *= x;
  return y;
}

/// ∂ⁿ(Π_i x_i^{e_i}) / ∂x_k ∂x_l, one derivative for each of k, l that is ≥ 0 (k = l: the
/// second derivative in x_k); 0 where an exponent runs out.
double monomialDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, const int* e, int d,
                          int k = -1, int l = -1) {
  double y = 1.0;
  for (int i = 0; i < d; ++i) {
    int p = e[i];
    if (i == k) y *= p--;
    if (i == l) y *= p--;
    if (p < 0) return 0.0;
    y *= power(x[i], p);
  }
  return y;
}

/// Appends every tuple (prefix, e_level, …) with total ≤ order, last component fastest.
void appendExponents(std::vector<int>& prefix, int order, int dimension,
                     std::vector<std::vector<int>>& out) {
  const int used = [&] {
    int s = 0;
    for (int e : prefix) s += e;
    return s;
  }();
  if (static_cast<int>(prefix.size()) == dimension) {
    out.push_back(prefix);
    return;
  }
  for (int e = 0; e <= order - used; ++e) {
    prefix.push_back(e);
    appendExponents(prefix, order, dimension, out);
    prefix.pop_back();
  }
}

}  // namespace

int MultivariatePolynomial::numCoefficients(int dimension, int order) {
  return static_cast<int>(multivariatePolynomialSize(dimension, order));
}

std::vector<std::vector<int>> MultivariatePolynomial::exponents(int dimension, int order) {
  std::vector<std::vector<int>> out;
  std::vector<int> prefix;
  appendExponents(prefix, order, dimension, out);
  return out;
}

void MultivariatePolynomial::calcTerms(const std::vector<std::vector<int>>& e,
                                       const Eigen::Ref<const Eigen::VectorXd>& x,
                                       Eigen::Ref<Eigen::VectorXd> values,
                                       Eigen::MatrixXd* derivatives) {
  const int n = static_cast<int>(e.size()), dimension = static_cast<int>(x.size());
  MUSCO_ASSERT(values.size() == n);
  if (derivatives) derivatives->resize(dimension, n);
  for (int j = 0; j < n; ++j) {
    values[j] = monomialDerivative(x, e[j].data(), dimension);
    if (derivatives)
      for (int k = 0; k < dimension; ++k)
        (*derivatives)(k, j) = e[j][k] > 0 ? monomialDerivative(x, e[j].data(), dimension, k) : 0.0;
  }
}

MultivariatePolynomial::MultivariatePolynomial(const MultivariatePolynomialSpec& spec,
                                               const std::string& where)
    : dimension_(spec.dimension), order_(spec.order), coefficients_(spec.coefficients) {
  if (dimension_ < 1 || dimension_ > 32)
    throw InputError(
        fmt::format("{}: MultivariatePolynomialFunction dimension {}: expected 1 "
                    "to 32 arguments",
                    where, dimension_));
  if (order_ < 0 || order_ > 20)
    throw InputError(fmt::format("{}: MultivariatePolynomialFunction order {}: expected 0 to 20",
                                 where, order_));
  const int n = numCoefficients(dimension_, order_);
  if (static_cast<int>(coefficients_.size()) != n)
    throw InputError(fmt::format(
        "{}: MultivariatePolynomialFunction of dimension {} and order {} needs C({}+{}, {}) = {} "
        "coefficients, found {}",
        where, dimension_, order_, dimension_, order_, order_, n, coefficients_.size()));
  const std::vector<std::vector<int>> e = exponents(dimension_, order_);
  for (int j = 0; j < n; ++j) {
    if (coefficients_[j] == 0.0) continue;
    termCoefficients_.push_back(coefficients_[j]);
    termExponents_.insert(termExponents_.end(), e[j].begin(), e[j].end());
  }
}

double MultivariatePolynomial::calcValue(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  MUSCO_ASSERT(x.size() == dimension_);
  double value = 0.0;
  const int* e = termExponents_.data();
  for (double c : termCoefficients_) {
    value += c * monomialDerivative(x, e, dimension_);
    e += dimension_;
  }
  return value;
}

double MultivariatePolynomial::calcGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                                            Eigen::Ref<Eigen::VectorXd> gradient) const {
  MUSCO_ASSERT(x.size() == dimension_ && gradient.size() == dimension_);
  gradient.setZero();
  double value = 0.0;
  const int* e = termExponents_.data();
  for (double c : termCoefficients_) {
    value += c * monomialDerivative(x, e, dimension_);
    for (int k = 0; k < dimension_; ++k)
      if (e[k] > 0) gradient[k] += c * monomialDerivative(x, e, dimension_, k);
    e += dimension_;
  }
  return value;
}

double MultivariatePolynomial::calcHessian(const Eigen::Ref<const Eigen::VectorXd>& x,
                                           Eigen::Ref<Eigen::VectorXd> gradient,
                                           Eigen::Ref<Eigen::MatrixXd> hessian) const {
  MUSCO_ASSERT(hessian.rows() == dimension_ && hessian.cols() == dimension_);
  const double value = calcGradient(x, gradient);
  hessian.setZero();
  const int* e = termExponents_.data();
  for (double c : termCoefficients_) {
    for (int k = 0; k < dimension_; ++k)
      for (int l = k; l < dimension_; ++l)
        if (e[k] > 0 && e[l] > 0) hessian(k, l) += c * monomialDerivative(x, e, dimension_, k, l);
    e += dimension_;
  }
  for (int k = 0; k < dimension_; ++k)
    for (int l = 0; l < k; ++l) hessian(k, l) = hessian(l, k);
  return value;
}

}  // namespace musco
