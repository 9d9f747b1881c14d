#pragma once
// The common shape of the multibody OCP functions other than the explicit dynamics: y(z) with a
// dense Jacobian over the columns it reads, split into
//   differenced columns D (q, and u where y is not affine in it): ∂y/∂z_D by central
//     differences through Simbody (dynamics/finite_differences.hpp);
//   linear columns L (accelerations, multipliers, velocity corrections, controls, body-mass
//     parameters): y is affine in each z_L, ∂y/∂z_L supplied exactly by the derived class at z;
//     jointly affine except for the L–L pairs the derived class keeps (a mass times υ);
// and a Hessian over the pairs of D ∪ L that can be nonzero (L–L pairs vanish, and the derived
// class may exclude more), by second-order central differences of wᵀy; with the evaluator's
// DifferencedCurvature::Omitted, only the pairs without a D column. Jacobian values in
// pattern order: row r, then D (in order), then L (in order). Each call evaluates on a
// Workspace of its own from a pool (one per thread calling at once, each with a clone of the
// evaluator), so grid points evaluate in parallel with the same bits as in series.
#include <string>
#include <vector>

#include "common/workspace_pool.hpp"
#include "dynamics/evaluator_workspace.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

class SimbodyFunction : public OcpFunction {
 public:
  /// The differenced and linear columns a derived class computes before constructing the base.
  struct Columns {
    std::vector<int> differenced, linear;
  };
  /// scratch: the derived class's vectors (sizes from declareScratch).
  using Workspace = EvaluatorWorkspace;

  bool dependsOnTime() const override { return dependsOnTime_; }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 protected:
  /// `vanishes(a, b)`: true for a pair (beyond L–L) whose second derivative is exactly 0;
  /// `keepsLinearPair(a, b)`: true for an L–L pair whose second derivative is not 0.
  SimbodyFunction(std::string name, int numInputs, int numOutputs, bool dependsOnTime,
                  MultibodyEvaluator evaluator, std::vector<int> differenced,
                  std::vector<int> linear);
  /// Call once from the derived constructor (after its members are set).
  template <typename Vanishes, typename KeepsLinearPair>
  void declareSparsity(Vanishes&& vanishes, KeepsLinearPair&& keepsLinearPair);
  template <typename Vanishes>
  void declareSparsity(Vanishes&& vanishes) {
    declareSparsity(vanishes, [](int, int) { return false; });
  }

  /// Sizes of the derived class's Workspace::scratch vectors (call from its constructor).
  void declareScratch(std::vector<Eigen::Index> sizes) { scratchSizes_ = std::move(sizes); }

  /// y at z (set ws.evaluator's state from z first).
  virtual void evaluate(Workspace& ws, double t, const double* z, Eigen::VectorXd& y) const = 0;
  /// ∂y/∂z_L (numOutputs × |L|) at z.
  virtual void evaluateLinearColumns(Workspace& ws, double t, const double* z,
                                     Eigen::MatrixXd& out) const = 0;

  /// The prototype every workspace's evaluator is cloned from: for what they share (columns,
  /// sizes, muscles), never evaluated.
  const MultibodyEvaluator& evaluator() const { return prototype_; }
  const std::vector<int>& linearColumns() const { return linear_; }

 private:
  bool dependsOnTime_;
  std::vector<int> differenced_, linear_;
  std::vector<std::pair<int, int>> hessianPairs_;
  std::vector<Eigen::Index> scratchSizes_;
  MultibodyEvaluator prototype_;
  WorkspacePool<Workspace> pool_;
};

template <typename Vanishes, typename KeepsLinearPair>
void SimbodyFunction::declareSparsity(Vanishes&& vanishes, KeepsLinearPair&& keepsLinearPair) {
  std::vector<int> dense = differenced_;
  dense.insert(dense.end(), linear_.begin(), linear_.end());
  SparsityPattern jacobian;
  for (int r = 0; r < numOutputs(); ++r)
    for (int c : dense) jacobian.push_back({r, c});
  auto isLinear = [&](int c) {
    for (int l : linear_)
      if (l == c) return true;
    return false;
  };
  const bool omitted = prototype_.differencedCurvature() == DifferencedCurvature::Omitted;
  SparsityPattern hessian;
  for (const SparsityEntry& e : denseLowerTriangle(dense)) {
    const bool linearPair = isLinear(e.row) && isLinear(e.col);
    if ((linearPair && !keepsLinearPair(e.row, e.col)) || vanishes(e.row, e.col)) continue;
    if (omitted && !(isLinear(e.row) && isLinear(e.col))) continue;
    hessian.push_back(e);
    hessianPairs_.push_back({e.row, e.col});
  }
  setSparsity(std::move(jacobian), std::move(hessian));
}

}  // namespace musco
