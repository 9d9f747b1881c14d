#include "dynamics/multibody_explicit_dynamics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "ocp/sparsity.hpp"

namespace musco {

namespace {

constexpr double kJacobianStep = 1e-6;
constexpr double kHessianStep = 1e-4;

double stepFor(double value, double relative) { return relative * std::max(1.0, std::abs(value)); }

}  // namespace

MultibodyExplicitDynamics::MultibodyExplicitDynamics(const SimbodyModel& model,
                                                     std::vector<int> independent,
                                                     const Eigen::VectorXd& lockedValues,
                                                     int numInputs, MultibodyColumns columns,
                                                     std::vector<CoordinateActuation> actuators,
                                                     const AppliedLoads* loads)
    : OcpFunction("multibody dynamics", numInputs, 2 * static_cast<int>(independent.size())),
      model_(model),
      loads_(loads),
      columns_(std::move(columns)),
      actuators_(std::move(actuators)),
      n_(static_cast<int>(independent.size())) {
  if (static_cast<int>(columns_.q.size()) != n_ || static_cast<int>(columns_.u.size()) != n_)
    throw Error(
        fmt::format("multibody dynamics: {} independent coordinates but {} q and {} u "
                    "columns",
                    n_, columns_.q.size(), columns_.u.size()));
  for (const CoordinateActuation& a : actuators_)
    if (a.column < 0 || a.column >= numInputs || a.coordinate < 0 ||
        a.coordinate >= model.numCoordinates())
      throw Error("multibody dynamics: an actuator's column or coordinate is out of range");
  fd_ = std::make_unique<ForwardDynamics>(model, loads, std::move(independent), lockedValues);
  fdColumns_ = columns_.q;
  fdColumns_.insert(fdColumns_.end(), columns_.u.begin(), columns_.u.end());

  SparsityPattern jacobian;
  for (int i = 0; i < n_; ++i) jacobian.push_back({i, columns_.u[i]});
  std::vector<int> dense = fdColumns_;
  for (const CoordinateActuation& a : actuators_) dense.push_back(a.column);
  for (int r = 0; r < n_; ++r)
    for (int c : dense) jacobian.push_back({n_ + r, c});
  SparsityPattern hessian;
  const std::vector<int> controls(dense.begin() + 2 * n_, dense.end());
  auto isControl = [&](int c) {
    return std::find(controls.begin(), controls.end(), c) != controls.end();
  };
  for (const SparsityEntry& e : denseLowerTriangle(dense)) {
    if (isControl(e.row) && isControl(e.col)) continue;  // u̇ is affine in the controls
    hessian.push_back(e);
    hessianPairs_.push_back({e.row, e.col});
  }
  setSparsity(std::move(jacobian), std::move(hessian));
  q_.resize(n_);
  u_.resize(n_);
  Q_.resize(n_);
  udot_.resize(n_);
  plus_.resize(n_);
  minus_.resize(n_);
  pp_.resize(n_);
  pm_.resize(n_);
  mp_.resize(n_);
  mm_.resize(n_);
  z_.resize(numInputs);
}

std::string MultibodyExplicitDynamics::getOutputName(int i) const {
  const int j = i % n_;
  const std::string& name = model_.spec().coordinates[fd_->independentCoordinates()[j]].name;
  return (i < n_ ? "qdot " : "udot ") + name;
}

void MultibodyExplicitDynamics::calcAccelerationsLocked(double t, const double* z,
                                                        Eigen::Ref<Eigen::VectorXd> udot) const {
  for (int i = 0; i < n_; ++i) {
    q_[i] = z[columns_.q[i]];
    u_[i] = z[columns_.u[i]];
  }
  fd_->setState(t, q_, u_);
  Q_.setZero();
  unit_ = Eigen::VectorXd::Zero(model_.numCoordinates());
  for (const CoordinateActuation& a : actuators_) {
    unit_.setZero();
    unit_[a.coordinate] = a.optimalForce * z[a.column];
    Q_ += fd_->projectToIndependent(unit_);
  }
  fd_->calcAccelerations(Q_, udot);
}

void MultibodyExplicitDynamics::calc(const PointContext& ctx, const double* z,
                                     double* values) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (int i = 0; i < n_; ++i) values[i] = z[columns_.u[i]];
  calcAccelerationsLocked(ctx.time, z, udot_);
  for (int i = 0; i < n_; ++i) values[n_ + i] = udot_[i];
}

void MultibodyExplicitDynamics::calcJacobian(const PointContext& ctx, const double* z,
                                             double* jacobian) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const int nd = 2 * n_ + static_cast<int>(actuators_.size());  // entries per u̇ row
  for (int i = 0; i < n_; ++i) jacobian[i] = 1.0;
  double* rows = jacobian + n_;  // u̇ row r, dense column d at rows[r·nd + d]
  std::copy(z, z + numInputs(), z_.begin());
  for (int d = 0; d < 2 * n_; ++d) {
    const int c = fdColumns_[d];
    const double h = stepFor(z[c], kJacobianStep);
    z_[c] = z[c] + h;
    calcAccelerationsLocked(ctx.time, z_.data(), plus_);
    z_[c] = z[c] - h;
    calcAccelerationsLocked(ctx.time, z_.data(), minus_);
    z_[c] = z[c];
    for (int r = 0; r < n_; ++r) rows[r * nd + d] = (plus_[r] - minus_[r]) / (2 * h);
  }
  // Exact control columns: M_r⁻¹ F_a C_Iᵀ e_c, at the unperturbed state.
  calcAccelerationsLocked(ctx.time, z, udot_);
  for (size_t a = 0; a < actuators_.size(); ++a) {
    unit_.setZero();
    unit_[actuators_[a].coordinate] = actuators_[a].optimalForce;
    const Eigen::VectorXd column = fd_->solveMass(fd_->projectToIndependent(unit_));
    for (int r = 0; r < n_; ++r) rows[r * nd + 2 * n_ + static_cast<int>(a)] = column[r];
  }
}

void MultibodyExplicitDynamics::calcHessian(const PointContext& ctx, const double* z,
                                            const double* weights, double* hessian) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::copy(z, z + numInputs(), z_.begin());
  calcAccelerationsLocked(ctx.time, z, udot_);
  const Eigen::Map<const Eigen::VectorXd> w(weights + n_, n_);
  const double f0 = w.dot(udot_);
  for (size_t e = 0; e < hessianPairs_.size(); ++e) {
    const auto [a, b] = hessianPairs_[e];
    const double ha = stepFor(z[a], kHessianStep), hb = stepFor(z[b], kHessianStep);
    auto at = [&](double da, double db, Eigen::VectorXd& out) {
      z_[a] += da;
      z_[b] += db;
      calcAccelerationsLocked(ctx.time, z_.data(), out);
      z_[a] = z[a];
      z_[b] = z[b];
      return w.dot(out);
    };
    if (a == b) {
      hessian[e] = (at(ha, 0, plus_) - 2 * f0 + at(-ha, 0, minus_)) / (ha * ha);
    } else {
      hessian[e] = (at(ha, hb, pp_) - at(ha, -hb, pm_) - at(-ha, hb, mp_) + at(-ha, -hb, mm_)) /
                   (4 * ha * hb);
    }
  }
}

}  // namespace musco
