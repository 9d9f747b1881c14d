// The inverse problem as a full-dynamics problem (issue 12 acceptance): the rajagopal18 preset
// (examples/rajagopal18_inverse.toml) with q, u as states tracking the prescribed kinematics
// tightly gives the prescribed-kinematics solution back (muscle-state RMS < 1e-2).
// Implicit mode, q pinned within 1e-6 rad of the splines at every grid point (W_q = 1e2,
// W_u = 0), Ipopt's exact mode with the exact part of the Hessian only (hessian =
// "exact-analytic": Simbody's q/u second differences omitted; with q pinned, the reduced
// Hessian in the muscle and control directions is exact). Measured here: Solve_Succeeded in 23
// iterations (19 s in CI on this 2-core machine), muscle-state RMS 5.41e-3, objective 0.883977
// against the inverse's 0.876389 (+0.9 %: Hermite–Simpson's accelerations of the pinned q are
// not the splines'). With limited-memory Ipopt the same problem does not converge in 130
// iterations (dual infeasibility ~1e3); the full FD Hessian costs ~1 min per iteration.
// MUSCO_TRACK_WQ, _WU, _TOL (the pinning tolerance), _EXPLICIT, _HESSIAN (limited-memory |
// exact | exact-analytic), _IPOPT_TOL, _MAXITER and MUSCO_PROGRESS change the settings for
// experiments; the assertions hold for the defaults.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "../inverse/example_options.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/muscle_redundancy_problem.hpp"
#include "nlp/ipopt_solver.hpp"
#include "track/kinematics_tracking_problem.hpp"

namespace musco {
namespace {

TEST(KinematicsTracking, Rajagopal18FullDynamicsGivesThePrescribedKinematicsSolutionBack) {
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
  if (std::getenv("MUSCO_TRACK_EXPLICIT")) options.implicit = false;
  if (const char* w = std::getenv("MUSCO_TRACK_TOL")) options.valueTolerance = std::atof(w);
  std::string hessian = "exact-analytic";
  if (const char* v = std::getenv("MUSCO_TRACK_HESSIAN")) hessian = v;
  if (hessian == "exact-analytic") options.curvature = DifferencedCurvature::Omitted;
  const KinematicsTrackingProblem t = buildKinematicsTracking(*c, &inverse.trajectory, options);
  IpoptOptions ipopt;
  ipopt.tolerance = o.tolerance;
  ipopt.constraintTolerance = o.constraintTolerance;
  if (const char* v = std::getenv("MUSCO_TRACK_IPOPT_TOL")) ipopt.tolerance = std::atof(v);
  if (const char* v = std::getenv("MUSCO_TRACK_MAXITER")) ipopt.maxIterations = std::atoi(v);
  ipopt.progress = std::getenv("MUSCO_PROGRESS") != nullptr;
  ipopt.hessianApproximation = hessian == "exact-analytic" ? "exact" : hessian;
  const SolveResult r =
      solveWithIpopt(*t.transcription, t.transcription->packTrajectory(t.guess), ipopt);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("ipopt: %s after %d iterations\n", r.statusText.c_str(), r.iterations);
  if (!std::getenv("MUSCO_TRACK_MAXITER")) {
    ASSERT_TRUE(r.success) << r.statusText;
  }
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
  EXPECT_LT(rms, 1e-2);  // the acceptance
  EXPECT_LT(rms, 6e-3);  // the measured 5.41e-3 (docs/solve.md)
  EXPECT_LT(tracking, options.valueTolerance * (1 + 1e-2) + 1e-8);
  // +0.9 % measured: the pinned q's Hermite–Simpson accelerations are not the splines'.
  EXPECT_LT(std::abs(r.objective / inverse.result.objective - 1), 1.2e-2);
}

}  // namespace
}  // namespace musco
