#pragma once
// A function evaluated at one grid point of an optimal control problem (Crocoddyl's
// calc/calcDiff contract, docs/architecture.md habit 2):
//   y = f(z; i, t),   z ∈ R^n (n = n_x + n_u + n_v, the grid point's variables),  y ∈ R^m
//   calc:         y
//   calcJacobian: ∂y/∂z at the declared Jacobian pattern, in pattern order
//   calcHessian:  ∂²(Σ_k w_k y_k)/∂z² at the declared lower-triangle pattern, in pattern order
// Endpoint functions take z = [z_0 | z_N] (n = 2 (n_x + n_u + n_v)) with context grid = -1.
// All outputs go to caller-provided buffers; implementations must not allocate (they run
// inside Ipopt's callbacks) and must be thread-safe (const, no hidden state).
//
// Note to developers: a new goal or constraint derives from OcpFunction, passes its sizes to
// the constructor, calls setSparsity() once in its constructor, and implements the three
// calc* functions. tests/ocp checks every registered function against finite differences
// (ocp/function_check.hpp) and compares the declared with the actual sparsity.
#include <string>

#include "ocp/sparsity.hpp"

namespace musco {

struct PointContext {
  int grid = 0;           // index into the transcription's gridTimes() (-1: endpoint function)
  double time = 0;        // t of that grid point
  bool midpoint = false;  // a Hermite–Simpson interval midpoint
};

class OcpFunction {
 public:
  OcpFunction(std::string name, int numInputs, int numOutputs);
  virtual ~OcpFunction() = default;

  const std::string& getName() const { return name_; }
  int numInputs() const { return numInputs_; }
  int numOutputs() const { return numOutputs_; }
  const SparsityPattern& getJacobianPattern() const { return jacobianPattern_; }
  const SparsityPattern& getHessianPattern() const { return hessianPattern_; }
  /// False when y does not depend on ctx.time (nor on the grid index as a proxy for time):
  /// required of every function of a problem whose final time is free. Default true.
  virtual bool dependsOnTime() const { return true; }
  /// True when Jacobian entry `entry` (a getJacobianPattern() index) is zero at grid point
  /// `grid` for every z: the transcription leaves it out of the NLP's pattern there, so the
  /// KKT matrix carries no entry that is zero at every iteration. Default false.
  virtual bool jacobianEntryVanishesAt(int grid, int entry) const {
    (void)grid;
    (void)entry;
    return false;
  }
  /// What output i is, for messages ("tfl_r", "pelvis_tilt"); default "row i".
  virtual std::string getOutputName(int i) const { return "row " + std::to_string(i); }

  /// values: numOutputs().
  virtual void calc(const PointContext& ctx, const double* z, double* values) const = 0;
  /// jacobian: getJacobianPattern().size(), in pattern order.
  virtual void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const = 0;
  /// weights: numOutputs(); hessian: getHessianPattern().size(), in pattern order.
  virtual void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                           double* hessian) const = 0;

 protected:
  /// Validates (throws musco::Error naming the function and the bad entry).
  void setSparsity(SparsityPattern jacobian, SparsityPattern hessian);

 private:
  std::string name_;
  int numInputs_;
  int numOutputs_;
  SparsityPattern jacobianPattern_;
  SparsityPattern hessianPattern_;
};

}  // namespace musco
