#include "model/function_based_path.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

FunctionBasedPath::FunctionBasedPath(const ModelSpec& model, const FunctionBasedPathSpec& spec,
                                     const std::string& name)
    : name_(name),
      numCoordinates_(static_cast<int>(model.coordinates.size())),
      spec_(spec),
      polynomial_(spec.length, spec.origin) {
  const int d = polynomial_.dimension();
  if (static_cast<int>(spec.coordinates.size()) != d ||
      static_cast<int>(spec.frozenValues.size()) != d)
    throw InputError(fmt::format("{}: {} coordinate_paths for a polynomial of dimension {}",
                                 spec.origin, spec.coordinates.size(), d));
  for (int c : spec.coordinates)
    if (c >= numCoordinates_)
      throw InputError(fmt::format("{}: coordinate index {} out of range", spec.origin, c));
  if (!spec.momentArms.empty() && static_cast<int>(spec.momentArms.size()) != d)
    throw InputError(fmt::format("{}: {} moment arm functions for {} coordinates", spec.origin,
                                 spec.momentArms.size(), d));
  for (const MultivariatePolynomialSpec& r : spec.momentArms) {
    momentArms_.emplace_back(r, spec.origin + " moment_arm_functions");
    if (r.dimension != d)
      throw InputError(fmt::format("{}: a moment arm function of dimension {} (expected {})",
                                   spec.origin, r.dimension, d));
  }
  if (spec.lengtheningSpeed) {
    speed_.emplace(*spec.lengtheningSpeed, spec.origin + " lengthening_speed_function");
    if (spec.lengtheningSpeed->dimension != 2 * d)
      throw InputError(fmt::format("{}: a lengthening speed function of dimension {} (expected {})",
                                   spec.origin, spec.lengtheningSpeed->dimension, 2 * d));
  }
}

FunctionBasedPath::Workspace FunctionBasedPath::makeWorkspace() const {
  Workspace ws;
  ws.x.resize(polynomial_.dimension());
  ws.dPdx.resize(polynomial_.dimension());
  ws.r.resize(polynomial_.dimension());
  ws.state.resize(2 * polynomial_.dimension());
  ws.unitTensionForce = Eigen::VectorXd::Zero(numCoordinates_);
  return ws;
}

void FunctionBasedPath::calcArguments(const Eigen::Ref<const Eigen::VectorXd>& q,
                                      Eigen::Ref<Eigen::VectorXd> x) const {
  MUSCO_ASSERT(q.size() == numCoordinates_);
  for (int i = 0; i < polynomial_.dimension(); ++i) {
    const int c = spec_.coordinates[i];
    x[i] = c >= 0 ? q[c] : spec_.frozenValues[i];
  }
}

double FunctionBasedPath::calcLength(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Eigen::VectorXd x(polynomial_.dimension());
  calcArguments(q, x);
  return polynomial_.calcValue(x);
}

double FunctionBasedPath::calcLengthGradient(const Eigen::Ref<const Eigen::VectorXd>& q,
                                             Eigen::Ref<Eigen::VectorXd> gradient) const {
  const int d = polynomial_.dimension();
  Eigen::VectorXd x(d), dPdx(d);
  calcArguments(q, x);
  const double l = polynomial_.calcGradient(x, dPdx);
  gradient.setZero();
  for (int i = 0; i < d; ++i)
    if (spec_.coordinates[i] >= 0) gradient[spec_.coordinates[i]] += dPdx[i];
  return l;
}

double FunctionBasedPath::calcLengthHessian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                            Eigen::Ref<Eigen::VectorXd> gradient,
                                            Eigen::Ref<Eigen::MatrixXd> hessian) const {
  const int d = polynomial_.dimension();
  Eigen::VectorXd x(d), dPdx(d);
  Eigen::MatrixXd d2Pdx2(d, d);
  calcArguments(q, x);
  const double l = polynomial_.calcHessian(x, dPdx, d2Pdx2);
  gradient.setZero();
  hessian.setZero();
  for (int i = 0; i < d; ++i) {
    const int c = spec_.coordinates[i];
    if (c < 0) continue;
    gradient[c] += dPdx[i];
    for (int j = 0; j < d; ++j)
      if (spec_.coordinates[j] >= 0) hessian(c, spec_.coordinates[j]) += d2Pdx2(i, j);
  }
  return l;
}

double FunctionBasedPath::calcFrame(const BodyKinematics& kin, Workspace& ws, double& speed) const {
  const int d = polynomial_.dimension();
  for (int i = 0; i < d; ++i) {
    const int c = spec_.coordinates[i];
    ws.x[i] = c >= 0 ? kin.coordinateValue(c) : spec_.frozenValues[i];
    ws.state[d + i] = c >= 0 ? kin.coordinateSpeed(c) : 0.0;
  }
  double l = 0.0;
  if (momentArms_.empty()) {
    l = polynomial_.calcGradient(ws.x, ws.dPdx);
    ws.r = -ws.dPdx;
  } else {
    l = polynomial_.calcValue(ws.x);
    for (int i = 0; i < d; ++i) ws.r[i] = momentArms_[i].calcValue(ws.x);
  }
  ws.unitTensionForce.setZero();
  speed = 0.0;
  for (int i = 0; i < d; ++i) {
    const int c = spec_.coordinates[i];
    if (c >= 0) ws.unitTensionForce[c] += ws.r[i];
    speed -= ws.r[i] * ws.state[d + i];
  }
  if (speed_) {
    ws.state.head(d) = ws.x;
    speed = speed_->calcValue(ws.state);
  }
  return l;
}

}  // namespace musco
