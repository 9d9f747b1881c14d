// The inverse problem as a full-dynamics problem (issue 12 acceptance): the rajagopal18 preset
// (examples/rajagopal18_inverse.toml) with q, u as states tracking the prescribed kinematics
// tightly gives the prescribed-kinematics solution back (muscle-state RMS < 1e-2).
// DISABLED: not met yet. Implicit mode with q pinned within 1e-6 rad of the splines at every grid
// point (W_q = 1e2, W_u = 0): after 60 limited-memory iterations (135 s on this machine, not
// converged) the muscle-state RMS is 6.9e-3 and the objective 0.8894 (inverse 0.8764), but Ipopt
// does not converge (130 iterations: objective 0.88876, dual infeasibility ~1e3 at tolerances 1e-4
// and 1e-3); with tracking costs only (W_q = 1e4) the kinematics leave the splines and the
// effort drops to 0.77. The exact Hessian costs ~1 min per iteration here (serial Simbody finite
// differences). Run: test_track --gtest_also_run_disabled_tests; MUSCO_TRACK_WQ, _WU, _TOL (the
// pinning tolerance), _EXPLICIT, _IPOPT_TOL, _MAXITER and MUSCO_PROGRESS change the settings.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "../inverse/example_options.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/muscle_redundancy_problem.hpp"
#include "nlp/ipopt_solver.hpp"
#include "track/kinematics_tracking_problem.hpp"
#include "transcription/constraint_violations.hpp"

namespace musco {
namespace {

TEST(KinematicsTracking, DISABLED_Rajagopal18FullDynamicsGivesThePrescribedKinematicsSolutionBack) {
  InverseOptions o = test::rajagopal18Preset();
  o.progress = false;
  const std::unique_ptr<InverseCase> c = prepareInverse(o);
  const InverseSolution inverse = solveInverse(*c);
  ASSERT_TRUE(inverse.result.success);

  const auto start = std::chrono::steady_clock::now();
  KinematicsTrackingOptions options;
  options.implicit = true;
  options.valueWeight = 1e2;
  options.speedWeight = 0;
  options.valueTolerance = 1e-6;
  if (const char* w = std::getenv("MUSCO_TRACK_WQ")) options.valueWeight = std::atof(w);
  if (const char* w = std::getenv("MUSCO_TRACK_WU")) options.speedWeight = std::atof(w);
  if (const char* w = std::getenv("MUSCO_TRACK_EXPLICIT")) options.implicit = false;
  if (const char* w = std::getenv("MUSCO_TRACK_TOL")) options.valueTolerance = std::atof(w);
  const KinematicsTrackingProblem t = buildKinematicsTracking(*c, inverse.trajectory, options);
  if (std::getenv("MUSCO_GUESS_VIOLATIONS"))
    for (const ConstraintViolation& v : findConstraintViolations(
             *t.transcription, t.transcription->packTrajectory(t.guess), 1e-4, 12))
      std::printf("guess violates %s by %.3e (%d rows, %.3f-%.3f s)\n", v.what.c_str(), v.worst,
                  v.rows, v.t0, v.t1);
  if (std::getenv("MUSCO_GUESS_VIOLATIONS")) {
    int offset = 0;
    for (VariableKind kind :
         {VariableKind::State, VariableKind::Control, VariableKind::Algebraic}) {
      const auto& vars = t.ocp->getVariables(kind);
      for (size_t i = 0; i < vars.size(); ++i) {
        const Eigen::VectorXd col = t.guess.col(offset + static_cast<int>(i));
        if (col.minCoeff() < vars[i].bounds.lower || col.maxCoeff() > vars[i].bounds.upper)
          std::printf("guess outside bounds: %s [%g, %g] vs [%g, %g]\n", vars[i].name.c_str(),
                      col.minCoeff(), col.maxCoeff(), vars[i].bounds.lower, vars[i].bounds.upper);
      }
      offset += static_cast<int>(vars.size());
    }
  }
  if (std::getenv("MUSCO_GUESS_VIOLATIONS")) {
    const Transcription& tr = *t.transcription;
    Transcription::Workspace ws = tr.createWorkspace();
    const Eigen::VectorXd x = tr.packTrajectory(t.guess);
    std::vector<double> g(tr.numConstraints()), lo(g.size()), hi(g.size());
    tr.calcConstraints(ws, x.data(), g.data());
    tr.getConstraintBounds(lo.data(), hi.data());
    int worst = 0;
    double w = 0;
    for (size_t r = 0; r < g.size(); ++r) {
      const double o = std::max(lo[r] - g[r], g[r] - hi[r]);
      if (o > w) {
        w = o;
        worst = static_cast<int>(r);
      }
    }
    std::printf("guess: worst row %d (%s) outside by %.3e of %zu rows\n", worst,
                tr.getLayout().describeConstraintRow(worst).what.c_str(), w, g.size());
  }
  IpoptOptions ipopt;
  ipopt.tolerance = o.tolerance;
  ipopt.constraintTolerance = o.constraintTolerance;
  if (const char* v = std::getenv("MUSCO_TRACK_IPOPT_TOL")) ipopt.tolerance = std::atof(v);
  if (const char* v = std::getenv("MUSCO_TRACK_MAXITER")) ipopt.maxIterations = std::atoi(v);
  ipopt.progress = std::getenv("MUSCO_PROGRESS") != nullptr;
  ipopt.hessianApproximation =
      "limited-memory";  // Moco's default; the FD Hessian costs minutes here
  const SolveResult r =
      solveWithIpopt(*t.transcription, t.transcription->packTrajectory(t.guess), ipopt);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("ipopt: %s after %d iterations\n", r.statusText.c_str(), r.iterations);
  if (!std::getenv("MUSCO_TRACK_MAXITER")) ASSERT_TRUE(r.success) << r.statusText;
  const Eigen::MatrixXd Z = t.transcription->unpackTrajectory(r.x.data());

  // Muscle states (activations, normalized tendon forces) against the inverse solution.
  const MuscleLayout& il = c->problem->getLayout();
  double sum = 0, worst = 0;
  int count = 0;
  for (size_t m = 0; m < il.muscles.size(); ++m) {
    const MuscleColumns& to = t.dynamics->muscleColumns(static_cast<int>(m));
    const MuscleColumns& from = il.muscles[m];
    std::vector<std::pair<int, int>> pairs;
    if (from.activationIsState) pairs.push_back({to.activation, from.activation});
    if (from.normTendonForce >= 0) pairs.push_back({to.normTendonForce, from.normTendonForce});
    for (const auto& [a, b] : pairs) {
      const Eigen::VectorXd d = Z.col(a) - inverse.trajectory.col(b);
      sum += d.squaredNorm();
      count += static_cast<int>(d.size());
      worst = std::max(worst, d.cwiseAbs().maxCoeff());
    }
  }
  const double rms = std::sqrt(sum / count);
  double tracking = 0;
  for (int i = 0; i < t.dynamics->numCoordinates(); ++i)
    tracking =
        std::max(tracking, (Z.col(t.dynamics->qColumn(i)) - t.guess.col(t.dynamics->qColumn(i)))
                               .cwiseAbs()
                               .maxCoeff());
  std::printf(
      "rajagopal18 full dynamics, kinematics tracked: %d iterations, %.1f s; muscle-state RMS "
      "vs the prescribed-kinematics solution %.3e (worst %.3e), worst |q - q_ref| %.3e; "
      "objective %.6f (inverse %.6f)\n",
      r.iterations, seconds, rms, worst, tracking, r.objective, inverse.result.objective);
  EXPECT_LT(rms, 1e-2);
}

}  // namespace
}  // namespace musco
