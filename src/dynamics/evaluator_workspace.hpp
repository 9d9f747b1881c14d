#pragma once
// What one call of a multibody OCP function evaluates on: a clone of the function's
// MultibodyEvaluator and the buffers of its finite differences. The functions keep a
// WorkspacePool of these (common/workspace_pool.hpp), one per thread calling at once, instead
// of one evaluator behind a mutex: the transcription evaluates grid points in parallel.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "dynamics/multibody_evaluator.hpp"

namespace musco {

struct EvaluatorWorkspace {
  explicit EvaluatorWorkspace(MultibodyEvaluator e) : evaluator(std::move(e)) {}
  MultibodyEvaluator evaluator;
  Eigen::VectorXd y, plus, minus;        ///< numOutputs each
  Eigen::MatrixXd block;                 ///< numOutputs × differenced columns
  Eigen::MatrixXd linearBlock;           ///< numOutputs × linear columns (SimbodyFunction)
  std::vector<double> z;                 ///< numInputs: the perturbed point
  std::vector<Eigen::VectorXd> scratch;  ///< the owner's own vectors
};

/// A workspace on a clone of `prototype`, its buffers sized.
inline std::unique_ptr<EvaluatorWorkspace> makeEvaluatorWorkspace(
    const MultibodyEvaluator& prototype, int numInputs, int numOutputs, int differenced,
    int linear = 0, const std::vector<Eigen::Index>& scratch = {}) {
  auto ws = std::make_unique<EvaluatorWorkspace>(prototype.clone());
  ws->y.resize(numOutputs);
  ws->plus.resize(numOutputs);
  ws->minus.resize(numOutputs);
  ws->block.resize(numOutputs, differenced);
  ws->linearBlock.resize(numOutputs, linear);
  ws->z.resize(numInputs);
  for (Eigen::Index n : scratch) ws->scratch.emplace_back(n);
  return ws;
}

}  // namespace musco
