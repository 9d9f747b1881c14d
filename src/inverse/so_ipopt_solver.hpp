#pragma once
// OpenSim's per-frame optimizer for static optimization (../shared/docs/opensim-algorithms.md
// §5.3 item 6), for results that match OpenSim's to its own tolerances rather than the exact
// optimum (so_effort_solver.hpp):
//   minimise  Σ_j |x_j|^p      subject to  A x − b = 0,   l ≤ x ≤ u          (p > 1)
// with Ipopt (3.11.9, C++ TNLP API only: platform.md trap 2; MUMPS) set up as
// SimTK::InteriorPointOptimizer is by OpenSim's StaticOptimization: analytic gradient
// p|x|^{p−1} sgn(x), the constant Jacobian A, hessian_approximation limited-memory with
// limited_memory_max_history 500, tol = dual_inf_tol = compl_inf_tol = acceptable_tol =
// acceptable_dual_inf_tol = acceptable_compl_inf_tol = convergenceTolerance (1e-4),
// constr_viol_tol = acceptable_constr_viol_tol = constraintTolerance (1e-4), mu_strategy
// adaptive, max_iter 100, obj_scaling_factor 1, nlp_scaling_max_gradient 1, print_level 0, and
// the start x = 0 (Ipopt pushes it inside the bounds). Every other option is Ipopt's default.
// Ipopt stops at the first iterate within those tolerances, so the answer is near, not at, the
// optimum; how near depends on the units of A and b (the gradient-based scaling and the stop
// tests act on them): OpenSim's constraints are accelerations (rad/s² or m/s²).
//
// The multipliers returned are the λ of so_effort_solver.hpp: ∇f(x) − Aᵀλ = μ (bound
// multipliers), i.e. minus Ipopt's constraint multipliers.
#include <Eigen/Core>
#include <memory>
#include <string>

namespace musco {

struct OpenSimIpoptOptions {
  double exponent = 2.0;               ///< p > 1 (activation_exponent)
  double convergenceTolerance = 1e-4;  ///< optimizer_convergence_criterion
  double constraintTolerance = 1e-4;   ///< Simbody's default constraint tolerance
  int maxIterations = 100;             ///< optimizer_max_iterations
  int limitedMemoryHistory = 500;
  int printLevel = 0;  ///< Ipopt's own output, 0..12 (diagnostics only)
};

struct OpenSimIpoptStatus {
  bool converged = false;  ///< Solve_Succeeded or Solved_To_Acceptable_Level
  int iterations = 0;
  std::string statusText;  ///< Ipopt's return status
  double objective = 0.0;  ///< Σ|x|^p at the returned x
  double seconds = 0.0;    ///< inside Ipopt (excludes the wait for another thread's solve)
};

/// One Ipopt application, reused frame after frame (every solve starts from scratch, as a new
/// SimTK::Optimizer does). One per thread; Debian's sequential MUMPS is not reentrant, so the
/// solves themselves run one at a time across threads (a process-wide mutex).
class OpenSimIpoptSolver {
 public:
  explicit OpenSimIpoptSolver(const OpenSimIpoptOptions& options = {});
  ~OpenSimIpoptSolver();
  OpenSimIpoptSolver(const OpenSimIpoptSolver&) = delete;
  OpenSimIpoptSolver& operator=(const OpenSimIpoptSolver&) = delete;

  /// x (resized to n) is Ipopt's last iterate (recorded even when Ipopt fails, as OpenSim
  /// does), lambda (size E) the multipliers. Bounds may be ±∞. Throws musco::Error for
  /// inconsistent sizes, l > u or p ≤ 1.
  OpenSimIpoptStatus solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                           const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                           Eigen::VectorXd& x, Eigen::VectorXd& lambda);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace musco
