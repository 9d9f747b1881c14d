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
}

FunctionBasedPath::Workspace FunctionBasedPath::makeWorkspace() const {
  Workspace ws;
  ws.x.resize(polynomial_.dimension());
  ws.dPdx.resize(polynomial_.dimension());
  ws.gradient = Eigen::VectorXd::Zero(numCoordinates_);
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
  }
  const double l = polynomial_.calcGradient(ws.x, ws.dPdx);
  ws.gradient.setZero();
  speed = 0.0;
  for (int i = 0; i < d; ++i) {
    const int c = spec_.coordinates[i];
    if (c < 0) continue;
    ws.gradient[c] += ws.dPdx[i];
    speed += ws.dPdx[i] * kin.coordinateSpeed(c);
  }
  return l;
}

}  // namespace musco
