#include "model/coupled_coordinates.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace musco {

CoordinateCouplers::CoordinateCouplers(const ModelSpec& spec)
    : numCoordinates_(static_cast<int>(spec.coordinates.size())) {
  for (const CouplerSpec& c : spec.couplers) {
    if (!c.enforced) continue;
    const std::string where = "CoordinateCouplerConstraint '" + c.name + "'";
    if (c.independentCoordinates.size() != 1)
      throw InputError(spec.file, where,
                       "expected exactly one independent coordinate, found " +
                           std::to_string(c.independentCoordinates.size()));
    Coupler k;
    k.independent = c.independentCoordinates[0];
    k.dependent = c.dependentCoordinate;
    if (k.independent < 0 || k.independent >= numCoordinates_ || k.dependent < 0 ||
        k.dependent >= numCoordinates_)
      throw InputError(spec.file, where,
                       "independent or dependent coordinate is not a model coordinate");
    k.scale = c.scaleFactor;
    try {
      k.function = CompiledFunction(c.function, where);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      throw InputError(spec.file, where, e.what());
    }
    couplers_.push_back(std::move(k));
  }
}

bool CoordinateCouplers::isDependent(int coord) const {
  for (const Coupler& c : couplers_)
    if (c.dependent == coord) return true;
  return false;
}

void CoordinateCouplers::complete(Eigen::VectorXd& q, Eigen::VectorXd* u,
                                  Eigen::VectorXd* udot) const {
  MUSCO_ASSERT(udot == nullptr || u != nullptr);
  for (const Coupler& c : couplers_) {
    const int i = c.independent, d = c.dependent;
    const FunctionValue f = c.function.calc(q[i]);
    q[d] = c.scale * f.value;
    if (udot != nullptr) (*udot)[d] = c.scale * (f.d2 * (*u)[i] * (*u)[i] + f.d1 * (*udot)[i]);
    if (u != nullptr) (*u)[d] = c.scale * f.d1 * (*u)[i];
  }
}

Eigen::MatrixXd CoordinateCouplers::calcCoupling(const Eigen::VectorXd& q) const {
  Eigen::MatrixXd C = Eigen::MatrixXd::Identity(numCoordinates_, numCoordinates_);
  for (const Coupler& c : couplers_)
    C(c.dependent, c.independent) = c.scale * c.function.calcDerivative(1, q[c.independent]);
  for (const Coupler& c : couplers_) {
    const double slope = C(c.dependent, c.independent);
    if (slope == 0.0 || !std::isfinite(slope)) continue;
    C.col(c.dependent) = C.col(c.independent) / slope;
  }
  return C;
}

}  // namespace musco
