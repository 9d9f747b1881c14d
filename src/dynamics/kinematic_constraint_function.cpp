#include "dynamics/kinematic_constraint_function.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

namespace {

const char* nameOf(ConstraintLevel level) {
  switch (level) {
    case ConstraintLevel::Position:
      return "kinematic constraint (position)";
    case ConstraintLevel::Velocity:
      return "kinematic constraint (velocity)";
    case ConstraintLevel::Acceleration:
      return "kinematic constraint (acceleration)";
  }
  return "kinematic constraint";
}

}  // namespace

KinematicConstraintFunction::Columns KinematicConstraintFunction::columnsOf(
    const MultibodyEvaluator& e, ConstraintLevel level, const std::vector<int>& accelerations) {
  Columns c;
  c.differenced = e.columns().q;
  if (level == ConstraintLevel::Velocity) c.linear = e.columns().u;
  if (level == ConstraintLevel::Acceleration) {
    c.differenced.insert(c.differenced.end(), e.columns().u.begin(), e.columns().u.end());
    c.linear = accelerations;
  }
  return c;
}

KinematicConstraintFunction::KinematicConstraintFunction(MultibodyEvaluator evaluator,
                                                         int numInputs, ConstraintLevel level,
                                                         std::vector<int> accelerations)
    : KinematicConstraintFunction(std::move(evaluator), numInputs, level, accelerations,
                                  columnsOf(evaluator, level, accelerations)) {}

KinematicConstraintFunction::KinematicConstraintFunction(MultibodyEvaluator&& evaluator,
                                                         int numInputs, ConstraintLevel level,
                                                         const std::vector<int>& accelerations,
                                                         Columns columns)
    : SimbodyFunction(nameOf(level), numInputs, evaluator.numConstraintRows(),
                      evaluator.dependsOnTime(), std::move(evaluator),
                      std::move(columns.differenced), std::move(columns.linear)),
      level_(level),
      accelerations_(accelerations) {
  const int n = this->evaluator().numIndependent();
  if (level == ConstraintLevel::Acceleration && static_cast<int>(accelerations_.size()) != n)
    throw Error(fmt::format("{}: {} independent coordinates but {} acceleration columns", getName(),
                            n, accelerations_.size()));
  if (this->evaluator().numConstraintRows() == 0)
    throw Error(fmt::format("{}: the model has no kinematic constraints", getName()));
  declareSparsity([](int, int) { return false; });
  v_.resize(n);
}

void KinematicConstraintFunction::evaluate(double t, const double* z, Eigen::VectorXd& y) const {
  MultibodyEvaluator& e = evaluator();
  e.setState(t, z);
  switch (level_) {
    case ConstraintLevel::Position:
      y = e.calcConstraintErrors();
      return;
    case ConstraintLevel::Velocity:
      for (int i = 0; i < v_.size(); ++i) v_[i] = z[e.columns().u[i]];
      y.noalias() = e.calcConstraintJacobian() * v_;
      return;
    case ConstraintLevel::Acceleration:
      for (int i = 0; i < v_.size(); ++i) v_[i] = z[accelerations_[i]];
      y = e.calcConstraintBias();
      y.noalias() += e.calcConstraintJacobian() * v_;
      return;
  }
}

void KinematicConstraintFunction::evaluateLinearColumns(double t, const double* z,
                                                        Eigen::MatrixXd& out) const {
  if (level_ == ConstraintLevel::Position) return;
  evaluator().setState(t, z);
  out = evaluator().calcConstraintJacobian();
}

VelocityCorrectionFunction::VelocityCorrectionFunction(MultibodyEvaluator evaluator, int numInputs,
                                                       std::vector<int> corrections)
    : VelocityCorrectionFunction(std::move(evaluator), numInputs, corrections,
                                 evaluator.columns().q) {}

VelocityCorrectionFunction::VelocityCorrectionFunction(MultibodyEvaluator&& evaluator,
                                                       int numInputs,
                                                       const std::vector<int>& corrections,
                                                       std::vector<int> q)
    : SimbodyFunction("velocity correction", numInputs, evaluator.numIndependent(),
                      evaluator.dependsOnTime(), std::move(evaluator), std::move(q), corrections),
      corrections_(corrections) {
  if (static_cast<int>(corrections_.size()) != this->evaluator().numConstraintRows())
    throw Error(fmt::format("velocity correction: {} constraint rows but {} γ columns",
                            this->evaluator().numConstraintRows(), corrections_.size()));
  declareSparsity([](int, int) { return false; });
  gamma_.resize(static_cast<Eigen::Index>(corrections_.size()));
}

void VelocityCorrectionFunction::evaluate(double t, const double* z, Eigen::VectorXd& y) const {
  evaluator().setState(t, z);
  for (size_t k = 0; k < corrections_.size(); ++k) gamma_[k] = z[corrections_[k]];
  y.noalias() = evaluator().calcConstraintJacobian().transpose() * gamma_;
}

void VelocityCorrectionFunction::evaluateLinearColumns(double t, const double* z,
                                                       Eigen::MatrixXd& out) const {
  evaluator().setState(t, z);
  out = evaluator().calcConstraintJacobian().transpose();
}

}  // namespace musco
