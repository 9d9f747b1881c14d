#pragma once
// OpenSim's per-frame optimizer for static optimization (../shared/docs/opensim-algorithms.md
// §5.3 item 6), for results that match OpenSim's to its own tolerances rather than the exact
// optimum (static_optimization/effort_solver.hpp):
//   minimise  Σ_j |x_j|^p      subject to  A x − b = 0,   l ≤ x ≤ u          (p > 1)
// with OpenSim's optimizer itself: SimTK::Optimizer(InteriorPoint), i.e. the Ipopt bundled in
// Debian's libSimTKmath 3.7 (dense LAPACK linear solver) — Debian's Ipopt 3.11.9 with MUMPS and
// the same options stops at other iterates (up to 10 N from OpenSim's forces, measured). Set up
// as StaticOptimization::record does: analytic gradient p|x|^{p−1} sgn(x), the constant
// Jacobian A, convergence tolerance 1e-4 (Simbody copies it to tol, dual_inf_tol,
// compl_inf_tol and the acceptable_* variants), constraint tolerance 1e-4, max 100
// iterations, limited-memory history 500, warm_start (no effect on a new optimizer),
// obj_scaling_factor 1, nlp_scaling_max_gradient 1, diagnostics 0, and the start x = 0 (Ipopt
// pushes it inside the bounds). A new optimizer per solve, as OpenSim creates one per frame.
// Ipopt stops at the first iterate within those tolerances, so the answer is near, not at, the
// optimum; how near depends on the units of A and b (the gradient-based scaling and the stop
// tests act on them): OpenSim's constraints are accelerations (rad/s² or m/s²).
//
// No multipliers: SimTK::Optimizer does not report them (λ comes back NaN; the exact solver,
// static_optimization/effort_solver.hpp, gives them).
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

/// OpenSim's per-frame optimizer. One per thread; the solves themselves run one at a time
/// across threads (a process-wide mutex: the bundled Ipopt is not documented as reentrant).
/// Construction throws musco::Error if the process resolves Ipopt's C names to another
/// library than libSimTKmath.
class OpenSimIpoptSolver {
 public:
  explicit OpenSimIpoptSolver(const OpenSimIpoptOptions& options = {});
  ~OpenSimIpoptSolver();
  OpenSimIpoptSolver(const OpenSimIpoptSolver&) = delete;
  OpenSimIpoptSolver& operator=(const OpenSimIpoptSolver&) = delete;

  /// x (resized to n) is Ipopt's last iterate (recorded even when Ipopt fails, as OpenSim
  /// does), lambda (size E) NaN (no multipliers, see above). Bounds may be ±∞. Throws musco::Error
  /// for inconsistent sizes, l > u or p ≤ 1.
  OpenSimIpoptStatus solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                           const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                           Eigen::VectorXd& x, Eigen::VectorXd& lambda);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace musco
