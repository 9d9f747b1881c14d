#pragma once
// OpenSim's Static Optimization (../shared/docs/opensim-algorithms.md §5), frame by frame:
// at each selected kinematics row i (static_optimization/frame_kinematics.hpp: q, u = S_q′, q̈ =
// S_u′),
//   minimise Σ_j |x_j|^p  over the controls x of every muscle and actuator that applies force
//   subject to, for each balanced coordinate e (not locked, not a coupler dependent),
//     Σ_m r_em F̂_m x_m + Σ_a g_ea x_a = [Cᵀ (τ_ID(q, u, q̈) − τ_passive)]_e
//   and x_j ∈ [min_control_j, max_control_j],
// where τ_ID = M q̈ + C − Jᵀ(gravity + external loads) (SimbodyModel, constraints ignored),
// τ_passive the CoordinateLimitForces (model/coordinate_limit_force.hpp), r the moment arms
// (already Cᵀ-projected, MuscleGeometry), g = Cᵀ × the generalized force of a unit control
// (model/actuator_unit_forces.hpp), C the coupling matrix. The muscles' passive fiber force is not
// included (OpenSim overrides the whole tension with x F̂). F̂_m = the rigid-tendon active fiber
// force along the tendon at a = 1 and the row's L_MT, L̇_MT (rigid_tendon_force.hpp) with
// physiology on, F_max with it off. Rows in parallel (one workspace per thread; results do not
// depend on the thread count), each solved by
//  - StaticOptimizationSolver::Exact (the default): static_optimization/effort_solver.hpp, the
//  optimum to 1e-10;
//  - StaticOptimizationSolver::OpenSimIpopt: static_optimization/opensim_ipopt_solver.hpp,
//  OpenSim's SimTK::Optimizer
//    (tolerance 1e-4, L-BFGS, start x = 0) on OpenSim's form of the constraints, accelerations:
//    M_r⁻¹(A x − b) = 0 with M_r = C_bᵀ M C_b the mass matrix of the balanced coordinates (C_b
//    their coupling vectors). Ipopt stops short of the optimum the way OpenSim's does (muscles
//    near their lower bound stay a few 1e-3 above it), which is what matches OpenSim's forces.
//    Its solves run one at a time (MUMPS is not reentrant); the rest of each frame is parallel.
// Outputs per frame: x (the activation table), x F̂ (muscles) and x·F_opt (actuators) (the force
// table, with the limit forces' generalized forces), and the balance residual A x − b.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "io/table.hpp"

namespace musco {

class SimbodyModel;
class AppliedLoads;
class StaticOptimizationKinematics;

enum class StaticOptimizationSolver { Exact, OpenSimIpopt };

struct StaticOptimizationOptions {
  double exponent = 2.0;  ///< p > 1 (OpenSim's activation_exponent)
  StaticOptimizationSolver solver = StaticOptimizationSolver::Exact;
  double convergenceTolerance = 1e-4;  ///< OpenSimIpopt: optimizer_convergence_criterion
  int maxIterations = 100;             ///< OpenSimIpopt: optimizer_max_iterations
  bool useMusclePhysiology = true;
  /// Worker threads; ≤ 0: one per hardware thread (defaultWorkerCount). The results are the
  /// same bit for bit for any count
  /// (tests/static_optimization/static_optimization_threads_test.cpp).
  int threads = 0;
  /// Wall-clock limit on the frame loop, seconds (≤ 0: none), checked before each frame: frames
  /// not started by then are left unsolved (NaN rows, timedOut set).
  double maxTime = 0;
};

struct StaticOptimizationResult {
  std::vector<double> times;
  std::vector<int> rows;                  ///< kinematics rows of the frames
  std::vector<std::string> controlNames;  ///< muscles, then actuators (ModelSpec order)
  int numMuscles = 0;
  std::vector<std::string> limitForceNames;
  std::vector<std::string> coordinateNames;  ///< balanced coordinates
  Eigen::MatrixXd controls;                  ///< frames × controls: x
  Eigen::MatrixXd forces;                    ///< frames × controls: x F̂ (N) or x F_opt
  Eigen::MatrixXd limitForces;               ///< frames × limit forces (N·m or N)
  Eigen::MatrixXd residuals;                 ///< frames × balanced coordinates: A x − b
  Eigen::MatrixXd netForces;                 ///< frames × balanced coordinates: b
  Eigen::MatrixXd multipliers;  ///< frames × balanced coordinates: λ, ∂(optimal Σ|x|^p)/∂b
  std::vector<Eigen::MatrixXd> balanceMatrices;  ///< per frame: A (coordinates × controls)
  std::vector<int> iterations;                   ///< solver iterations per frame
  std::vector<char> converged;                   ///< per frame: the solver reported success
  /// per frame: x meets the equations of motion — exact: = converged; opensim-ipopt:
  /// |u̇(x) − q̈_target| ≤ Ipopt's constraint tolerance (1e-4), also when Ipopt stopped with an
  /// error there (it records the last iterate, as OpenSim does).
  std::vector<char> balanced;
  std::vector<std::string> solverStatus;  ///< per frame: empty if converged, else why not
  std::vector<char> timedOut;  ///< per frame: not solved, StaticOptimizationOptions::maxTime
  double seconds = 0.0;        ///< wall time of the frame loop (ID, geometry, solve)
  int numExternalForces = 0;   ///< of the external loads applied (static_optimization_run.hpp)
  double solverSeconds = 0.0;  ///< summed over frames, the per-frame solver alone (CPU time)
  int threads = 1;
};

/// `spec` must be the ModelSpec `model` was built from (after any edits); `loads` may be null;
/// `rows` index kinematics.rowTimes(). Throws InputError when there are fewer controls than
/// balanced coordinates, or for a muscle whose curves are invalid.
StaticOptimizationResult solveStaticOptimization(const SimbodyModel& model,
                                                 const StaticOptimizationKinematics& kinematics,
                                                 const AppliedLoads* loads,
                                                 const std::vector<int>& rows,
                                                 const StaticOptimizationOptions& options = {});

/// OpenSim's `…_activation.sto`: time, then one column per muscle and actuator (their names).
Table activationTable(const StaticOptimizationResult& result);
/// OpenSim's `…_force.sto`: time, muscles, limit forces, actuators (their names).
Table forceTable(const StaticOptimizationResult& result);

}  // namespace musco
