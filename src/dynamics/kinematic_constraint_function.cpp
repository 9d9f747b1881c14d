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
  declareScratch({n});  // the speeds or accelerations G multiplies
}

void KinematicConstraintFunction::evaluate(Workspace& ws, double t, const double* z,
                                           Eigen::VectorXd& y) const {
  MultibodyEvaluator& e = ws.evaluator;
  Eigen::VectorXd& v = ws.scratch[0];
  e.setState(t, z);
  switch (level_) {
    case ConstraintLevel::Position:
      y = e.calcConstraintErrors();
      return;
    case ConstraintLevel::Velocity:
      for (int i = 0; i < v.size(); ++i) v[i] = z[e.columns().u[i]];
      y.noalias() = e.calcConstraintJacobian() * v;
      return;
    case ConstraintLevel::Acceleration:
      for (int i = 0; i < v.size(); ++i) v[i] = z[accelerations_[i]];
      y = e.calcConstraintBias();
      y.noalias() += e.calcConstraintJacobian() * v;
      return;
  }
}

void KinematicConstraintFunction::evaluateLinearColumns(Workspace& ws, double t, const double* z,
                                                        Eigen::MatrixXd& out) const {
  if (level_ == ConstraintLevel::Position) return;
  ws.evaluator.setState(t, z);
  out = ws.evaluator.calcConstraintJacobian();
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
  declareScratch({static_cast<Eigen::Index>(corrections_.size())});  // γ
}

void VelocityCorrectionFunction::evaluate(Workspace& ws, double t, const double* z,
                                          Eigen::VectorXd& y) const {
  Eigen::VectorXd& gamma = ws.scratch[0];
  ws.evaluator.setState(t, z);
  for (size_t k = 0; k < corrections_.size(); ++k) gamma[k] = z[corrections_[k]];
  y.noalias() = ws.evaluator.calcConstraintJacobian().transpose() * gamma;
}

void VelocityCorrectionFunction::evaluateLinearColumns(Workspace& ws, double t, const double* z,
                                                       Eigen::MatrixXd& out) const {
  ws.evaluator.setState(t, z);
  out = ws.evaluator.calcConstraintJacobian().transpose();
}

}  // namespace musco
