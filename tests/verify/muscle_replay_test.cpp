// Replay of solved synthetic problems: the replay reproduces the collocation solution, its
// error falls as the mesh is refined (observed orders printed), CVODES and IDAS agree, and a
// tampered solution is caught with the guilty muscle named.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "solved_synthetic.hpp"
#include "verify/verify_report.hpp"

namespace musco::testing {
namespace {

class ReplayConvergence : public ::testing::TestWithParam<Scheme> {};

TEST_P(ReplayConvergence, ErrorsAreSmallAndFallWithTheMesh) {
  const Scheme scheme = GetParam();
  const int meshes[] = {10, 20, 40};  // h = 0.05, 0.025, 0.0125 s over 0.5 s
  std::vector<VerifyReport> reports;
  for (int n : meshes) {
    const SolvedSynthetic s = solveSynthetic(meshOptions(scheme, n));
    reports.push_back(verifySolution(*s.problem, s.trajectory, s.options));
    const VerifyReport& r = reports.back();
    std::cout << toString(scheme) << " n = " << n << " (" << s.iterations << " iterations)\n"
              << formatSummary(r);
    EXPECT_TRUE(r.cvodes.succeeded());
    EXPECT_TRUE(r.idas.succeeded());
    // Both integrators integrate the same dynamics to rtol 1e-8: they agree to 1e-5.
    EXPECT_LT(r.cvodesIdasDifference.overall.activationMax, 1e-5);
    EXPECT_LT(r.cvodesIdasDifference.overall.tendonForceMax, 1e-5);
    EXPECT_LT(r.idas.worstInitialResidual, 1e-12);
  }
  // From h = 0.025 s (finer than the default 0.02 s is checked below) the verdict passes.
  for (int i = 1; i < 3; ++i) {
    const ReplayErrors& e = reports[i].cvodesErrors.overall;
    EXPECT_LT(e.activationRms, 1e-3) << "n = " << meshes[i];
    EXPECT_LT(e.tendonForceRms, 1e-3) << "n = " << meshes[i];
    EXPECT_TRUE(reports[i].pass) << formatSummary(reports[i]);
  }
  for (int i = 0; i + 1 < 3; ++i) {
    const ReplayErrors &c = reports[i].cvodesErrors.overall,
                       &f = reports[i + 1].cvodesErrors.overall;
    std::cout << toString(scheme) << " observed order n = " << meshes[i] << " -> " << meshes[i + 1]
              << ": activation rms " << std::log2(c.activationRms / f.activationRms)
              << ", tendon force rms " << std::log2(c.tendonForceRms / f.tendonForceRms)
              << ", activation max " << std::log2(c.activationMax / f.activationMax)
              << ", tendon force max " << std::log2(c.tendonForceMax / f.tendonForceMax) << "\n";
    // The errors are dominated by the solutions' boundary layers (at t0, where a(t0) = e(t0)
    // and the excitation transient is ~τa = 15 ms wide, and at tf), so the observed orders are
    // ~1–2 for both schemes at these meshes, below the schemes' asymptotic orders.
    EXPECT_GT(std::log2(c.activationRms / f.activationRms), 0.5);
    EXPECT_GT(std::log2(c.tendonForceRms / f.tendonForceRms), 0.5);
  }
}

INSTANTIATE_TEST_SUITE_P(BothTranscriptions, ReplayConvergence,
                         ::testing::Values(Scheme::Trapezoidal, Scheme::HermiteSimpson),
                         [](const auto& info) {
                           return std::string(info.param == Scheme::Trapezoidal ? "Trapezoidal"
                                                                                : "HermiteSimpson");
                         });

class DefaultMesh : public ::testing::TestWithParam<Scheme> {};

TEST_P(DefaultMesh, PassesAtTheDefaultMeshInterval) {
  TranscriptionOptions options;  // mesh_interval 0.02 s
  options.scheme = GetParam();
  const SolvedSynthetic s = solveSynthetic(options);
  const VerifyReport r = verifySolution(*s.problem, s.trajectory, s.options);
  std::cout << formatSummary(r);
  EXPECT_TRUE(r.pass);
  EXPECT_LT(r.cvodesErrors.overall.activationRms, 1e-3);
  EXPECT_LT(r.cvodesErrors.overall.tendonForceRms, 1e-3);
  EXPECT_LT(r.idasErrors.overall.tendonForceRms, 1e-3);
  for (int e = 0; e < r.cvodesJointMomentRms.size(); ++e)
    std::cout << "joint moment RMS error at " << r.coordinateNames[e] << ": solution "
              << r.solutionJointMomentRms[e] << ", cvodes " << r.cvodesJointMomentRms[e]
              << ", idas " << r.idasJointMomentRms[e] << " (net RMS " << r.netForceRms[e] << ")\n";
  EXPECT_LT(r.solutionJointMomentRms[0], 1e-6);
  EXPECT_LT(r.cvodesJointMomentRms[0], 1e-2 * r.netForceRms[0]);
  EXPECT_GT(r.cvodes.total.steps, 0);
  EXPECT_GT(r.cvodes.total.jacobianEvaluations, 0);
  EXPECT_EQ(r.cvodes.total.finiteDifferenceEvaluations, 0);
  EXPECT_EQ(r.idas.total.finiteDifferenceEvaluations, 0);
}

INSTANTIATE_TEST_SUITE_P(BothTranscriptions, DefaultMesh,
                         ::testing::Values(Scheme::Trapezoidal, Scheme::HermiteSimpson),
                         [](const auto& info) {
                           return std::string(info.param == Scheme::Trapezoidal ? "Trapezoidal"
                                                                                : "HermiteSimpson");
                         });

TEST(VerifySolution, DetectsATamperedExcitationAndNamesTheMuscle) {
  const SolvedSynthetic s = solveSynthetic(meshOptions(Scheme::HermiteSimpson, 20));
  Eigen::MatrixXd tampered = s.trajectory;
  const int muscle = 1;  // flexor_b
  const int k = 14;      // a mesh point (grid point 2i) inside the window
  const int column = s.problem->getLayout().muscles[muscle].excitation;
  tampered(k, column) = std::min(1.0, tampered(k, column) + 0.6);
  const VerifyReport clean = verifySolution(*s.problem, s.trajectory, s.options);
  const VerifyReport r = verifySolution(*s.problem, tampered, s.options);
  std::cout << formatSummary(r);
  EXPECT_TRUE(clean.pass);
  EXPECT_FALSE(r.pass);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_NE(r.failures.front().find("worst muscle 'flexor_b'"), std::string::npos)
      << r.failures.front();
  EXPECT_GT(r.cvodesErrors.muscles[muscle].activationMax, 1e-2);
  EXPECT_GT(r.cvodesErrors.muscles[muscle].activationMax,
            100 * clean.cvodesErrors.muscles[muscle].activationMax);
  // The other muscles' replays are untouched by flexor_b's excitation.
  EXPECT_DOUBLE_EQ(r.cvodesErrors.muscles[0].activationRms,
                   clean.cvodesErrors.muscles[0].activationRms);
}

TEST(VerifySolution, MusclesWithoutActivationDynamicsReplayOnlyTheirTendon) {
  // flexor_a: a = e with a compliant tendon (one state, x); extensor: a = e and a rigid tendon
  // (nothing to integrate).
  const TranscriptionOptions options = meshOptions(Scheme::HermiteSimpson, 20);
  SyntheticCase c = syntheticCase(options);
  for (int m : {0, 2}) {
    DeGrooteFregly2016Parameters p = c.muscles[m].getParameters();
    p.ignoreActivationDynamics = true;
    c.muscles[m] = DeGrooteFregly2016Muscle(p);
  }
  const SolvedSynthetic s = solveCase(c, options);
  const VerifyReport r = verifySolution(*s.problem, s.trajectory, s.options);
  std::cout << formatSummary(r);
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.cvodesErrors.muscles[0].activationMax, 0.0);   // a = e, taken from the solution
  EXPECT_GT(r.cvodesErrors.muscles[0].tendonForceMax, 0.0);  // x was integrated
  EXPECT_LT(r.cvodesErrors.muscles[0].tendonForceRms, 1e-3);
  EXPECT_GT(r.cvodes.statistics[0].steps, 0);
  EXPECT_EQ(r.cvodes.statistics[2].steps, 0);
  EXPECT_EQ(r.idas.statistics[2].steps, 0);
  EXPECT_EQ(r.cvodesErrors.muscles[2].activationMax, 0.0);
  EXPECT_EQ(r.cvodesErrors.muscles[2].tendonForceMax, 0.0);
  EXPECT_LT(r.cvodesIdasDifference.overall.tendonForceMax, 1e-5);
}

TEST(VerifySolution, WritesTheReportAsJson) {
  const SolvedSynthetic s = solveSynthetic(meshOptions(Scheme::Trapezoidal, 10));
  const VerifyReport r = verifySolution(*s.problem, s.trajectory, s.options);
  const nlohmann::json j = nlohmann::json::parse(toJson(r));
  EXPECT_EQ(j["pass"].get<bool>(), r.pass);
  EXPECT_EQ(j["scheme"], "trapezoidal");
  EXPECT_EQ(j["num_grid_points"], 11);
  for (const char* integrator : {"cvodes", "idas", "cvodes_idas_difference"})
    for (const char* key :
         {"activation_rms", "activation_max", "tendon_force_rms", "tendon_force_max"}) {
      ASSERT_TRUE(j[integrator]["overall"].contains(key)) << integrator << " " << key;
      for (const char* muscle : {"flexor_a", "flexor_b", "extensor"})
        ASSERT_TRUE(j[integrator]["muscles"][muscle].contains(key)) << integrator << " " << muscle;
    }
  EXPECT_DOUBLE_EQ(j["cvodes"]["overall"]["tendon_force_rms"].get<double>(),
                   r.cvodesErrors.overall.tendonForceRms);
  EXPECT_DOUBLE_EQ(j["joint_moment_rms"]["cvodes"]["hinge"].get<double>(),
                   r.cvodesJointMomentRms[0]);
  EXPECT_EQ(j["statistics"]["idas"]["total"]["steps"].get<long>(), r.idas.total.steps);
  EXPECT_TRUE(j["statistics"]["cvodes"]["muscles"]["flexor_a"].contains("error_test_failures"));
  EXPECT_TRUE(j["statistics"]["cvodes"]["total"].contains("nonlinear_convergence_failures"));
  EXPECT_TRUE(j["failures"].is_array());
}

TEST(VerifySolution, RejectsOptionsOfAnotherGrid) {
  const SolvedSynthetic s = solveSynthetic(meshOptions(Scheme::Trapezoidal, 10));
  try {
    verifySolution(*s.problem, s.trajectory, meshOptions(Scheme::HermiteSimpson, 10));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not the hermite-simpson grid"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(verifySolution(*s.problem, s.trajectory.topRows(5), s.options), Error);
}

}  // namespace
}  // namespace musco::testing

namespace musco::testing {
namespace {

// The joint-moment threshold's muscle scale: Σ_m |r_em|·Fmax,m, here constant in time
// (synthetic hinge: |r| = 0.04, 0.03, 0.035 m, Fmax = 800 N each).
TEST(VerifySolution, MuscleMomentScaleIsTheSumOfMaximalMuscleMoments) {
  TranscriptionOptions options;
  SyntheticCase c = syntheticCase(options);
  MuscleRedundancyProblem problem(c.muscles, c.actuators, c.data);
  const Eigen::VectorXd scale = calcMuscleMomentScale(problem);
  ASSERT_EQ(scale.size(), 1);
  EXPECT_NEAR(scale[0], (0.04 + 0.03 + 0.035) * 800.0, 1e-9);
}

}  // namespace
}  // namespace musco::testing
