#pragma once
// Coordinates driven by OpenSim CoordinateCouplerConstraints (opensim-formats.md §3.1):
//   q_d = s·f(q_i),  u_d = s·f'(q_i)·u_i,  u̇_d = s·(f''(q_i)·u_i² + f'(q_i)·u̇_i),
// for each enforced coupler with dependent d, independent i, function f and scale factor s,
// applied in ModelSpec order. OpenSim restricts couplers to one independent coordinate.
//
// Coupling matrix C (n × n) at q, OpenSim's MomentArmSolver coupling vectors (opensim-
// algorithms.md §3 step 2): column k is the velocity direction that moves coordinate k with
// u_k = 1 while every enforced coupler holds:
//   C(k, k) = 1; C(d, k) = s·f'(q_k) for every dependent d of k; if k is itself the dependent
//   of i with s·f'(q_i) ≠ 0, column k is column i divided by s·f'(q_i) (so C(i, k) =
//   1/(s·f'(q_i))); all else 0 (locked and unrelated coordinates).
#include <Eigen/Dense>
#include <vector>

#include "io/model_spec.hpp"
#include "signal/function_eval.hpp"

namespace musco {

class CoordinateCouplers {
 public:
  /// Throws InputError (naming ModelSpec::file and the coupler) for an enforced coupler without
  /// exactly one independent coordinate, with an out-of-range coordinate or a bad function.
  explicit CoordinateCouplers(const ModelSpec& spec);

  int numCouplers() const { return static_cast<int>(couplers_.size()); }
  /// True if coordinate `coord` is the dependent coordinate of an enforced coupler.
  bool isDependent(int coord) const;

  /// Overwrites the dependents in q (and u, udot when not null; udot needs u).
  void complete(Eigen::VectorXd& q, Eigen::VectorXd* u, Eigen::VectorXd* udot) const;

  Eigen::MatrixXd calcCoupling(const Eigen::VectorXd& q) const;

 private:
  struct Coupler {
    int independent = -1, dependent = -1;
    double scale = 1.0;
    CompiledFunction function;
  };
  int numCoordinates_ = 0;
  std::vector<Coupler> couplers_;  ///< enforced couplers only, in ModelSpec order
};

}  // namespace musco
