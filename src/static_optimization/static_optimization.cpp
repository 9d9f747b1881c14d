#include "static_optimization/static_optimization.hpp"

#include <fmt/format.h>

#include <chrono>
#include <limits>
#include <memory>

#include "common/error.hpp"
#include "common/log.hpp"
#include "common/parallel_for.hpp"
#include "model/actuator_unit_forces.hpp"
#include "model/applied_loads.hpp"
#include "model/coordinate_limit_force.hpp"
#include "model/geometry_batch.hpp"
#include "model/simbody_model.hpp"
#include "muscle/rigid_tendon_force.hpp"
#include "nlp/solver_heap.hpp"
#include "static_optimization/effort_solver.hpp"
#include "static_optimization/frame_kinematics.hpp"
#include "static_optimization/opensim_ipopt_solver.hpp"

namespace musco {
namespace {

std::vector<int> balancedCoordinateIndices(const ModelSpec& spec) {
  std::vector<bool> dependent(spec.coordinates.size(), false);
  for (const CouplerSpec& c : spec.couplers)
    if (c.enforced && c.dependentCoordinate >= 0) dependent[c.dependentCoordinate] = true;
  std::vector<int> balanced;
  for (std::size_t k = 0; k < spec.coordinates.size(); ++k)
    if (!spec.coordinates[k].locked && !spec.coordinates[k].prescribed && !dependent[k])
      balanced.push_back(static_cast<int>(k));
  return balanced;
}

struct Worker {
  Worker(const SimbodyModel& model, const MuscleGeometry& geometry,
         const StaticOptimizationOptions& options)
      : simbody(model.makeWorkspace()), geometry(geometry.makeWorkspace()) {
    if (options.solver == StaticOptimizationSolver::OpenSimIpopt) {
      OpenSimIpoptOptions o;
      o.exponent = options.exponent;
      o.convergenceTolerance = options.convergenceTolerance;
      o.maxIterations = options.maxIterations;
      ipopt = std::make_unique<OpenSimIpoptSolver>(o);
      constraintTolerance = o.constraintTolerance;
    }
  }
  SimbodyModel::Workspace simbody;
  MuscleGeometry::Workspace geometry;
  EffortSolverWorkspace solver;
  std::unique_ptr<OpenSimIpoptSolver> ipopt;
  Eigen::VectorXd q, u, udot, lengths, speeds, b, x, lambda;
  Eigen::MatrixXd arms, unitForces, A;
  double solverSeconds = 0.0;
  double constraintTolerance = 0.0;  ///< opensim-ipopt: Ipopt's, on the accelerations
};

/// A tendon not shorter than its muscle-tendon path leaves a rigid-tendon fiber no length: the
/// rigid-tendon rule (muscle/rigid_tendon_force.hpp) puts the fiber at its minimum length, where
/// the muscle produces almost no active force, and static optimization runs on without it. That
/// is almost always a model error (a tendon_slack_length for another scale), so it is warned,
/// naming the muscle, the frames and the first of them. `musco inverse` refuses such a muscle
/// (DeGrooteFregly2016 has no force there).
void warnAboutTendonsLongerThanPaths(const ModelSpec& spec, const std::vector<int>& muscles,
                                     const std::vector<double>& times,
                                     const Eigen::MatrixXd& pathLengths) {
  for (std::size_t j = 0; j < muscles.size(); ++j) {
    const MuscleSpec& muscle = spec.muscles[muscles[j]];
    int frames = 0, first = -1;
    for (Eigen::Index f = 0; f < pathLengths.rows(); ++f)
      if (pathLengths(f, j) <= muscle.tendonSlackLength) {  // NaN (a frame not solved): false
        if (first < 0) first = static_cast<int>(f);
        ++frames;
      }
    if (frames > 0)
      warning(
          "{}: muscle '{}': tendon_slack_length {} m is not shorter than its path in {} of {} "
          "frames (first at {} s, path {:.4g} m): its fiber is at its minimum length there and "
          "produces almost no active force",
          spec.file, muscle.name, muscle.tendonSlackLength, frames, pathLengths.rows(),
          times[first], pathLengths(first, static_cast<Eigen::Index>(j)));
  }
}

// M_r = C_bᵀ M C_b, the mass matrix of the balanced coordinates, from inverse dynamics (affine
// in u̇: column k of M = τ(u̇ + e_k) − τ(u̇)). Leaves `ws` at the same q and u.
Eigen::MatrixXd calcBalancedMassMatrix(const SimbodyModel& model, SimbodyModel::Workspace& ws,
                                       double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                       const Eigen::VectorXd& udot, const Eigen::VectorXd& tau,
                                       const AppliedLoads* loads, const Eigen::MatrixXd& coupling,
                                       const std::vector<int>& balanced) {
  const Eigen::Index n = q.size();
  Eigen::MatrixXd mass(n, n);
  Eigen::VectorXd a = udot;
  for (Eigen::Index k = 0; k < n; ++k) {
    a[k] += 1.0;
    mass.col(k) = model.calcInverseDynamics(ws, t, q, u, a, loads) - tau;
    a[k] = udot[k];
  }
  Eigen::MatrixXd cb(n, balanced.size());
  for (std::size_t e = 0; e < balanced.size(); ++e) cb.col(e) = coupling.col(balanced[e]);
  return cb.transpose() * mass * cb;
}

}  // namespace

StaticOptimizationResult solveStaticOptimization(const SimbodyModel& model,
                                                 const StaticOptimizationKinematics& kinematics,
                                                 const AppliedLoads* loads,
                                                 const std::vector<int>& rows,
                                                 const StaticOptimizationOptions& options) {
  // Fresh pages cost ~12 µs each here (nlp/solver_heap.hpp): rajagopal80 0.39 -> 0.35 ms per
  // frame on one thread, 0.30 -> 0.27 on two (so_bench.py, three interleaved batches of 3).
  prepareSolverHeap();
  const ModelSpec& spec = model.spec();
  const auto start = std::chrono::steady_clock::now();
  std::vector<int> muscles, actuators;
  for (std::size_t m = 0; m < spec.muscles.size(); ++m)
    if (spec.muscles[m].appliesForce) muscles.push_back(static_cast<int>(m));
  for (std::size_t a = 0; a < spec.actuators.size(); ++a)
    if (spec.actuators[a].appliesForce) actuators.push_back(static_cast<int>(a));
  std::vector<CoordinateLimitForce> limits;
  for (const CoordinateLimitForceSpec& f : spec.limitForces)
    if (f.appliesForce) limits.emplace_back(f, spec);
  const std::vector<int> balanced = balancedCoordinateIndices(spec);
  const int M = static_cast<int>(muscles.size()), A = static_cast<int>(actuators.size());
  const int E = static_cast<int>(balanced.size()), F = static_cast<int>(rows.size());
  const int L = static_cast<int>(limits.size());
  if (M + A < E)
    throw InputError(spec.file, "ForceSet",
                     fmt::format("static optimization needs at least as many actuators as "
                                 "unconstrained coordinates: {} muscles and {} actuators for {} "
                                 "coordinates",
                                 M, A, E));

  std::vector<RigidTendonActiveForce> activeForces;
  for (int m : muscles) activeForces.emplace_back(spec.muscles[m]);
  Eigen::VectorXd lower(M + A), upper(M + A);
  StaticOptimizationResult r;
  for (int j = 0; j < M; ++j) {
    const MuscleSpec& muscle = spec.muscles[muscles[j]];
    lower[j] = muscle.minControl;
    upper[j] = muscle.maxControl;
    r.controlNames.push_back(muscle.name);
  }
  for (int j = 0; j < A; ++j) {
    const ActuatorSpec& act = spec.actuators[actuators[j]];
    lower[M + j] = act.minControl;
    upper[M + j] = act.maxControl;
    r.controlNames.push_back(act.name);
  }
  r.numMuscles = M;
  for (const CoordinateLimitForce& f : limits) r.limitForceNames.push_back(f.getName());
  for (int k : balanced) r.coordinateNames.push_back(spec.coordinates[k].name);
  r.rows = rows;
  r.times.resize(F);
  r.controls.resize(F, M + A);
  r.forces.resize(F, M + A);
  r.limitForces.resize(F, L);
  r.residuals.resize(F, E);
  r.netForces.resize(F, E);
  r.balanceMatrices.resize(F);
  r.multipliers.resize(F, E);
  r.iterations.assign(F, 0);
  r.converged.assign(F, 0);
  r.balanced.assign(F, 0);
  r.solverStatus.assign(F, std::string());
  r.timedOut.assign(F, 0);

  const MuscleGeometry geometry(spec);
  EffortSolverOptions solverOptions;
  solverOptions.exponent = options.exponent;
  r.threads = std::max(
      1, std::min(options.threads > 0 ? options.threads : defaultWorkerCount(), std::max(F, 1)));
  std::vector<std::unique_ptr<Worker>> workers;
  for (int w = 0; w < r.threads; ++w)
    workers.push_back(std::make_unique<Worker>(model, geometry, options));

  const bool limited = options.maxTime > 0;
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(std::min(options.maxTime, 1e9)));
  // Each frame's muscle-tendon path lengths, for the tendon check after the frames.
  Eigen::MatrixXd pathLengths =
      Eigen::MatrixXd::Constant(F, M, std::numeric_limits<double>::quiet_NaN());
  parallelFor(F, r.threads, [&](int f, int worker) {
    Worker& w = *workers[worker];
    const int row = rows[f];
    const double t = kinematics.rowTimes()[row];
    r.times[f] = t;
    if (limited && std::chrono::steady_clock::now() >= deadline) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      r.timedOut[f] = 1;
      r.solverStatus[f] = "not solved: time limit";
      for (Eigen::MatrixXd* m :
           {&r.controls, &r.forces, &r.limitForces, &r.residuals, &r.netForces, &r.multipliers})
        m->row(f).setConstant(nan);
      return;
    }
    w.q = kinematics.q().row(row).transpose();
    w.u = kinematics.u().row(row).transpose();
    w.udot = kinematics.udot().row(row).transpose();
    const Eigen::VectorXd tauId = model.calcInverseDynamics(w.simbody, t, w.q, w.u, w.udot, loads);
    Eigen::VectorXd tau = tauId;
    for (int l = 0; l < L; ++l) {
      const int k = limits[l].getCoordinate();
      const double force = limits[l].calcGeneralizedForce(w.q[k], w.u[k]);
      r.limitForces(f, l) = force;
      tau[k] -= force;
    }
    const BodyKinematics& kin = model.kinematics(w.simbody);
    w.lengths.resize(geometry.numMuscles());
    w.speeds.resize(geometry.numMuscles());
    geometry.calcFrame(kin, w.geometry, w.lengths, w.speeds, &w.arms);
    for (int j = 0; j < M; ++j) pathLengths(f, j) = w.lengths[muscles[j]];
    calcActuatorUnitForces(spec, actuators, kin, w.unitForces);
    const Eigen::MatrixXd coupling = kin.coordinateCoupling();
    const Eigen::VectorXd net = coupling.transpose() * tau;
    const Eigen::MatrixXd gains = coupling.transpose() * w.unitForces;
    w.A.resize(E, M + A);
    w.b.resize(E);
    Eigen::VectorXd fhat(M + A);
    for (int j = 0; j < M; ++j) {
      const int m = muscles[j];
      fhat[j] = options.useMusclePhysiology
                    ? activeForces[j].calcActiveForceAtFullActivation(w.lengths[m], w.speeds[m])
                    : spec.muscles[m].maxIsometricForce;
    }
    for (int j = 0; j < A; ++j) fhat[M + j] = spec.actuators[actuators[j]].optimalForce;
    for (int e = 0; e < E; ++e) {
      const int c = balanced[e];
      w.b[e] = net[c];
      for (int j = 0; j < M; ++j) w.A(e, j) = w.arms(c, muscles[j]) * fhat[j];
      for (int j = 0; j < A; ++j) w.A(e, M + j) = gains(c, j);
    }
    if (w.ipopt) {
      // OpenSim's constraints are u̇_b(x) − q̈_target = M_r⁻¹ (A x − b).
      const Eigen::MatrixXd massMatrix = calcBalancedMassMatrix(
          model, w.simbody, t, w.q, w.u, w.udot, tauId, loads, coupling, balanced);
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(massMatrix);
      const Eigen::MatrixXd accelA = ldlt.solve(w.A);
      const Eigen::VectorXd accelB = ldlt.solve(w.b);
      const OpenSimIpoptStatus status = w.ipopt->solve(accelA, accelB, lower, upper, w.x, w.lambda);
      w.solverSeconds += status.seconds;
      w.lambda = ldlt.solve(w.lambda);  // M_r symmetric: λ_force = M_r⁻ᵀ λ_accel
      r.iterations[f] = status.iterations;
      r.converged[f] = status.converged;
      if (!status.converged) r.solverStatus[f] = status.statusText;
      // Ipopt can stop with an error (restoration failure) at an iterate that already meets
      // the constraints to its own tolerance; OpenSim records it either way.
      r.balanced[f] = (accelA * w.x - accelB).cwiseAbs().maxCoeff() <= w.constraintTolerance;
    } else {
      const auto solveStart = std::chrono::steady_clock::now();
      w.lambda.resize(0);  // every frame from scratch, as OpenSim: results independent of order
      const EffortSolverStatus status =
          solveEffortProblem(w.A, w.b, lower, upper, solverOptions, w.solver, w.x, w.lambda);
      w.solverSeconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - solveStart).count();
      r.iterations[f] = status.iterations;
      r.converged[f] = status.converged;
      r.balanced[f] = status.converged;
      if (!status.converged) r.solverStatus[f] = "no feasible point within the control bounds";
    }
    r.controls.row(f) = w.x.transpose();
    r.forces.row(f) = (w.x.array() * fhat.array()).matrix().transpose();
    r.netForces.row(f) = w.b.transpose();
    r.residuals.row(f) = (w.A * w.x - w.b).transpose();
    r.balanceMatrices[f] = w.A;
    r.multipliers.row(f) = w.lambda.transpose();
  });
  for (const auto& w : workers) r.solverSeconds += w->solverSeconds;
  if (options.useMusclePhysiology)
    warnAboutTendonsLongerThanPaths(spec, muscles, r.times, pathLengths);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

Table activationTable(const StaticOptimizationResult& result) {
  Table table;
  table.name = "Static Optimization";
  table.time = result.times;
  table.labels = result.controlNames;
  table.data = result.controls;
  return table;
}

Table forceTable(const StaticOptimizationResult& result) {
  Table table;
  table.name = "ModelForces";
  table.time = result.times;
  const int M = result.numMuscles;
  const int A = static_cast<int>(result.controlNames.size()) - M;
  const int L = static_cast<int>(result.limitForceNames.size());
  table.labels.assign(result.controlNames.begin(), result.controlNames.begin() + M);
  table.labels.insert(table.labels.end(), result.limitForceNames.begin(),
                      result.limitForceNames.end());
  table.labels.insert(table.labels.end(), result.controlNames.begin() + M,
                      result.controlNames.end());
  table.data.resize(result.forces.rows(), M + L + A);
  table.data.leftCols(M) = result.forces.leftCols(M);
  table.data.middleCols(M, L) = result.limitForces;
  table.data.rightCols(A) = result.forces.rightCols(A);
  return table;
}

}  // namespace musco
