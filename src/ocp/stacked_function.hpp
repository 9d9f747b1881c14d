#pragma once
// Several functions of the same grid-point variables as one (architecture.md: "stack several
// dynamics blocks"), e.g. the multibody dynamics rows of q, u with the muscles' activation and
// tendon rows:
//   y[map_i(r)] = f_i(z)[r]   for every row r of f_i with map_i(r) ≥ 0
// Each output row of the stack comes from exactly one function. A row a function maps to −1
// is not its own: the function must have no Jacobian entry there and its value is ignored
// (so functions whose rows are indexed by state, like inverse/muscle_dynamics_function, stack
// without renumbering). Jacobian: the functions' patterns, rows mapped, in function order.
// Hessian: ∂²(Σ_r w_r y_r) = Σ_i ∂²(Σ_r w_{map_i(r)} f_i[r]) (w = 0 on unmapped rows) over the
// union of the patterns, shared entries summed. The per-part buffers come from a pool, one set
// per thread calling at once (common/workspace_pool.hpp).
#include <memory>
#include <vector>

#include "common/workspace_pool.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

class StackedFunction : public OcpFunction {
 public:
  struct Part {
    std::shared_ptr<const OcpFunction> function;
    std::vector<int> rows;  ///< per output of `function`: its row in the stack, or −1
  };
  /// Throws Error when the parts disagree on numInputs, a row is out of range, covered twice
  /// or not at all, or a part has Jacobian entries on a row it maps to −1.
  StackedFunction(std::string name, int numOutputs, std::vector<Part> parts);

  bool dependsOnTime() const override { return dependsOnTime_; }
  std::string getOutputName(int i) const override;
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  std::vector<Part> parts_;
  std::vector<std::pair<int, int>> owner_;     ///< per stack row: (part, its row)
  std::vector<std::vector<int>> hessianSlot_;  ///< per part, per Hessian entry: stack entry
  std::vector<size_t> jacobianOffset_;         ///< per part: its first Jacobian value
  bool dependsOnTime_ = false;
  struct Buffers {  // per part
    std::vector<std::vector<double>> values, weights, hessians;
  };
  std::unique_ptr<Buffers> createBuffers() const;
  WorkspacePool<Buffers> pool_;
};

}  // namespace musco
