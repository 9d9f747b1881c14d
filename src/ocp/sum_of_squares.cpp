#include "ocp/sum_of_squares.hpp"

namespace musco {

SumOfSquares::SumOfSquares(std::string name, int numInputs, std::vector<SquaredTerm> terms)
    : OcpFunction(std::move(name), numInputs, 1), terms_(std::move(terms)) {
  SparsityPattern jacobian, hessian;
  for (const SquaredTerm& t : terms_) {
    jacobian.push_back({0, t.col});
    hessian.push_back({t.col, t.col});
  }
  setSparsity(std::move(jacobian), std::move(hessian));
}

void SumOfSquares::calc(const PointContext&, const double* z, double* values) const {
  double sum = 0;
  for (const SquaredTerm& t : terms_) {
    const double d = z[t.col] - t.reference;
    sum += t.weight * d * d;
  }
  values[0] = sum;
}

void SumOfSquares::calcJacobian(const PointContext&, const double* z, double* jacobian) const {
  for (size_t k = 0; k < terms_.size(); ++k)
    jacobian[k] = 2.0 * terms_[k].weight * (z[terms_[k].col] - terms_[k].reference);
}

void SumOfSquares::calcHessian(const PointContext&, const double*, const double* weights,
                               double* hessian) const {
  for (size_t k = 0; k < terms_.size(); ++k) hessian[k] = 2.0 * terms_[k].weight * weights[0];
}

}  // namespace musco
