#include "dynamics/multibody_implicit_residual.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "common/error.hpp"
#include "dynamics/body_mass_parameters.hpp"

namespace musco {

namespace {

std::vector<int> concatenate(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<int> massColumns(const MultibodyEvaluator& e) {
  std::vector<int> c;
  if (const BodyMassParameters* m = e.bodyMasses())
    for (const BodyMassParameter& p : m->parameters()) c.push_back(p.column);
  return c;
}

}  // namespace

MultibodyImplicitResidual::Columns MultibodyImplicitResidual::columnsOf(
    const MultibodyEvaluator& e, const std::vector<int>& accelerations,
    const std::vector<int>& multipliers) {
  return {concatenate(e.columns().q, e.columns().u),
          concatenate(concatenate(concatenate(accelerations, multipliers), e.forceColumns()),
                      massColumns(e))};
}

MultibodyImplicitResidual::MultibodyImplicitResidual(MultibodyEvaluator evaluator, int numInputs,
                                                     std::vector<int> accelerations,
                                                     std::vector<int> multipliers)
    : MultibodyImplicitResidual(std::move(evaluator), numInputs, accelerations, multipliers,
                                columnsOf(evaluator, accelerations, multipliers)) {}

MultibodyImplicitResidual::MultibodyImplicitResidual(MultibodyEvaluator&& evaluator, int numInputs,
                                                     const std::vector<int>& accelerations,
                                                     const std::vector<int>& multipliers,
                                                     Columns columns)
    : SimbodyFunction("multibody residual", numInputs, evaluator.numIndependent(),
                      evaluator.dependsOnTime(), std::move(evaluator),
                      std::move(columns.differenced), std::move(columns.linear)),
      n_(this->evaluator().numIndependent()),
      accelerations_(accelerations),
      multipliers_(multipliers),
      masses_(massColumns(this->evaluator())) {
  if (static_cast<int>(accelerations_.size()) != n_)
    throw Error(
        fmt::format("multibody residual: {} independent coordinates but {} "
                    "acceleration columns",
                    n_, accelerations_.size()));
  if (static_cast<int>(multipliers_.size()) != this->evaluator().numConstraintRows())
    throw Error(fmt::format("multibody residual: {} constraint rows but {} multiplier columns",
                            this->evaluator().numConstraintRows(), multipliers_.size()));
  const std::vector<int>& u = this->evaluator().columns().u;
  const std::vector<int>& linear = linearColumns();
  auto in = [](const std::vector<int>& set, int c) {
    return std::find(set.begin(), set.end(), c) != set.end();
  };
  // M_r, G, C_I and the moment arms depend on q only: u–linear pairs vanish, except a rigid
  // tendon's activation column, whose gain s_m(lMT, vMT) depends on u through vMT, and u–m
  // (velocity products scale with the mass); of the linear pairs only m–υ remains (d_p is
  // affine in υ).
  std::vector<int> speedDependent = masses_;
  if (const MuscleForces* m = this->evaluator().muscles())
    for (int k = 0; k < m->numMuscles(); ++k)
      if (m->muscles()[k].normTendonForce < 0) speedDependent.push_back(m->linearColumn(k));
  auto qOnly = [&](int c) { return in(linear, c) && !in(speedDependent, c); };
  declareSparsity([&](int a, int b) { return (in(u, a) && qOnly(b)) || (in(u, b) && qOnly(a)); },
                  [&](int a, int b) {
                    return (in(masses_, a) && in(accelerations_, b)) ||
                           (in(masses_, b) && in(accelerations_, a));
                  });
  declareScratch({n_, n_, n_, n_});
}

MultibodyImplicitResidual::MultibodyImplicitResidual(
    const SimbodyModel& model, std::vector<int> independent, const Eigen::VectorXd& lockedValues,
    int numInputs, MultibodyColumns columns, std::vector<int> accelerations,
    std::vector<CoordinateActuation> actuators, const AppliedLoads* loads)
    : MultibodyImplicitResidual(
          MultibodyEvaluator(model, std::move(independent), lockedValues, numInputs,
                             std::move(columns), std::move(actuators), loads),
          numInputs, std::move(accelerations)) {}

void MultibodyImplicitResidual::evaluate(Workspace& ws, double t, const double* z,
                                         Eigen::VectorXd& r) const {
  MultibodyEvaluator& e = ws.evaluator;
  Eigen::VectorXd& upsilon = ws.scratch[kUpsilon];
  e.setState(t, z);
  for (int i = 0; i < n_; ++i) upsilon[i] = z[accelerations_[i]];
  e.forwardDynamics().calcReducedInverseDynamics(upsilon, r);
  addMassTerms(ws, z, r);
  r -= e.calcAppliedForces(z);
  if (!multipliers_.empty()) {
    const Eigen::MatrixXd& G = e.calcConstraintJacobian();
    for (size_t k = 0; k < multipliers_.size(); ++k) r += G.row(k).transpose() * z[multipliers_[k]];
  }
}

void MultibodyImplicitResidual::evaluateLinearColumns(Workspace& ws, double t, const double* z,
                                                      Eigen::MatrixXd& out) const {
  MultibodyEvaluator& e = ws.evaluator;
  Eigen::VectorXd& upsilon = ws.scratch[kUpsilon];
  Eigen::VectorXd& base = ws.scratch[kBase];
  Eigen::VectorXd& column = ws.scratch[kColumn];
  Eigen::VectorXd& reduced = ws.scratch[kReduced];
  e.setState(t, z);
  ForwardDynamics& fd = e.forwardDynamics();
  // ∂r/∂υ_j = M_r e_j = r(υ = e_j) − r(υ = 0) of the affine inverse dynamics.
  // With body masses as parameters, M_r(m) = M_r(m⁰) + Σ_p (m_p − m_p⁰) ∂d_p/∂υ: the mass terms
  // are in both evaluations.
  upsilon.setZero();
  fd.calcReducedInverseDynamics(upsilon, base);
  addMassTerms(ws, z, base);
  for (int j = 0; j < n_; ++j) {
    upsilon.setZero();
    upsilon[j] = 1.0;
    fd.calcReducedInverseDynamics(upsilon, column);
    addMassTerms(ws, z, column);
    out.col(j) = column - base;
  }
  int col = n_;
  if (!multipliers_.empty()) {
    const Eigen::MatrixXd& G = e.calcConstraintJacobian();
    for (size_t k = 0; k < multipliers_.size(); ++k) out.col(col++) = G.row(k).transpose();
  }
  for (size_t k = 0; k < e.forceColumns().size(); ++k)
    out.col(col++) = -e.calcForceDirection(static_cast<int>(k));
  if (BodyMassParameters* m = e.bodyMasses()) {  // ∂r/∂m_p = d_p at the point's υ
    for (int i = 0; i < n_; ++i) upsilon[i] = z[accelerations_[i]];
    fd.calcReducedInverseDynamics(upsilon, reduced);
    for (size_t p = 0; p < masses_.size(); ++p)
      out.col(col++) = m->calcDirection(static_cast<int>(p), upsilon, reduced);
  }
}

void MultibodyImplicitResidual::addMassTerms(Workspace& ws, const double* z,
                                             Eigen::VectorXd& r) const {
  BodyMassParameters* m = ws.evaluator.bodyMasses();
  if (!m) return;
  Eigen::VectorXd& reduced = ws.scratch[kReduced];
  reduced = r;
  for (size_t p = 0; p < masses_.size(); ++p)
    r += (z[masses_[p]] - m->referenceMass(static_cast<int>(p))) *
         m->calcDirection(static_cast<int>(p), ws.scratch[kUpsilon], reduced);
}

}  // namespace musco
