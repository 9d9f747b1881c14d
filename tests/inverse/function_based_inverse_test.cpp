// Acceptance: OpenSim Moco 4.5's exampleMocoInverse (example3DWalking, 0.48–1.61 s, mesh
// 0.02 s; DeGrooteFregly2016 muscles with rigid tendons, passive fiber forces ignored, active
// force width ×1.5, reserves of optimal force 1, kinematics unfiltered; mtp joints welded at
// their default angle 0, as the coordinates have no mtp columns) solved with the
// model's GeometryPaths and with Moco's FunctionBasedPaths. Both must converge; the RMS
// difference of their activations and excitations (Moco's compareContinuousVariablesRMS:
// sqrt(Σ_columns ∫ Δ² dt / (columns · duration))) is printed and pinned.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "example_options.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/solution_tables.hpp"
#include "io/atomic_file.hpp"
#include "io/function_based_paths.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/joint_welds.hpp"
#include "model/path_fitting.hpp"

namespace musco {
namespace {

/// Moco's compareContinuousVariablesRMS over the columns whose label satisfies `pick`.
template <class Pick>
double rmsDifference(const Table& a, const Table& b, Pick pick, int& columns) {
  double integral = 0;
  columns = 0;
  for (size_t j = 0; j < a.labels.size(); ++j) {
    if (!pick(a.labels[j])) continue;
    const Eigen::Index jb = b.columnIndex(a.labels[j]);
    ++columns;
    for (Eigen::Index i = 0; i + 1 < a.numRows(); ++i) {
      const double d0 = a.data(i, j) - b.data(i, jb), d1 = a.data(i + 1, j) - b.data(i + 1, jb);
      integral += 0.5 * (d0 * d0 + d1 * d1) * (a.time[i + 1] - a.time[i]);
    }
  }
  return std::sqrt(integral / (columns * (a.time.back() - a.time.front())));
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

TEST(FunctionBasedInverse, MocoExampleWithBothPathKinds) {
  const std::unique_ptr<InverseCase> geometry = prepareInverse(test::rajagopal80MocoExample(false));
  const std::unique_ptr<InverseCase> polynomial =
      prepareInverse(test::rajagopal80MocoExample(true));
  const InverseSolution g = solveInverse(*geometry);
  const InverseSolution p = solveInverse(*polynomial);
  std::printf(
      "geometry paths: %s, %d iterations, objective %.6f, precompute %.3f s, solve %.3f s\n",
      g.result.success ? "converged" : "FAILED", g.result.iterations, g.result.objective,
      geometry->precomputeSeconds, g.solveSeconds);
  std::printf(
      "function-based paths: %s, %d iterations, objective %.6f, precompute %.3f s, solve "
      "%.3f s\n",
      p.result.success ? "converged" : "FAILED", p.result.iterations, p.result.objective,
      polynomial->precomputeSeconds, p.solveSeconds);
  ASSERT_TRUE(g.result.success);
  ASSERT_TRUE(p.result.success);
  const Table a = makeSolutionTable(*geometry, g), b = makeSolutionTable(*polynomial, p);
  ASSERT_EQ(a.numRows(), b.numRows());
  std::vector<std::string> muscles;
  for (const MuscleSpec& m : geometry->spec.muscles) muscles.push_back("/forceset/" + m.name);
  int nActivations = 0, nExcitations = 0;
  const double activations = rmsDifference(
      a, b, [](const std::string& l) { return endsWith(l, "/activation"); }, nActivations);
  const double excitations = rmsDifference(
      a, b,
      [&](const std::string& l) {
        return std::find(muscles.begin(), muscles.end(), l) != muscles.end();
      },
      nExcitations);
  std::printf(
      "RMS difference (Moco's compareContinuousVariablesRMS): activations %.4f (%d "
      "columns), excitations %.4f (%d columns); objectives %.6f vs %.6f\n",
      activations, nActivations, excitations, nExcitations, g.result.objective, p.result.objective);
  // Where they differ most: every state and control column's RMS difference, the largest 8
  // (gaslat and the pelvis reserves lead: gaslat's GeometryPath has OpenSim's spurious
  // moment arms about the pelvis rotations, tests/model/function_based_path_test.cpp).
  std::vector<std::pair<double, std::string>> columns;
  for (const std::string& l : a.labels) {
    if (endsWith(l, "/value") || endsWith(l, "/speed")) continue;
    int one = 0;
    columns.emplace_back(rmsDifference(
                             a, b, [&](const std::string& x) { return x == l; }, one),
                         l);
  }
  std::sort(columns.rbegin(), columns.rend());
  std::printf("largest RMS differences:");
  for (int i = 0; i < 8; ++i)
    std::printf(" %s %.3f", columns[i].second.c_str() + 10, columns[i].first);
  std::printf("\n");
  EXPECT_EQ(nActivations, 80);
  EXPECT_EQ(nExcitations, 80);
  // Pinned to the figures measured here (README), within ±2 % (re-measured with the automatic
  // objective scaling of nlp/ipopt_solver.hpp, which stops closer to the optimum).
  EXPECT_NEAR(activations, 0.1078, 0.02 * 0.1078);
  EXPECT_NEAR(excitations, 0.1090, 0.02 * 0.1090);
  EXPECT_EQ(g.result.iterations, 20);
  EXPECT_EQ(p.result.iterations, 15);
  EXPECT_NEAR(g.result.objective, 418.2320, 0.02 * 418.2320);
  EXPECT_NEAR(p.result.objective, 427.4047, 0.02 * 427.4047);

  // Moco's polynomials for every muscle but gaslat_r and gaslat_l, which keep their
  // GeometryPaths: the solution is then within 0.0035 of the GeometryPath one. Those two paths
  // (their pelvis moment arms) make nearly all the difference.
  std::string set = slurp(polynomial->options.functionBasedPaths);
  for (const std::string m : {"gaslat_r", "gaslat_l"}) {
    const std::size_t b = set.find("<FunctionBasedPath name=\"/forceset/" + m + "\">");
    const std::string end = "</FunctionBasedPath>";
    ASSERT_NE(b, std::string::npos) << m;
    set.erase(b, set.find(end, b) + end.size() - b);
  }
  const std::string file = std::string(MUSCO_BINARY_DIR) + "/no_gaslat_FunctionBasedPathSet.xml";
  writeFileAtomically(file, set);
  InverseOptions mixedOptions = test::rajagopal80MocoExample(true);
  mixedOptions.functionBasedPaths = file;
  const std::unique_ptr<InverseCase> mixed = prepareInverse(mixedOptions);
  const InverseSolution x = solveInverse(*mixed);
  ASSERT_TRUE(x.result.success);
  int n = 0;
  const double mixedActivations = rmsDifference(
      a, makeSolutionTable(*mixed, x),
      [](const std::string& l) { return endsWith(l, "/activation"); }, n);
  std::printf(
      "polynomials except gaslat_r/l: objective %.6f; activations %.4f RMS from the "
      "GeometryPath solution\n",
      x.result.objective, mixedActivations);
  EXPECT_NEAR(mixedActivations, 0.0038, 0.05 * 0.0038);  // pinned (README)
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

// The same window with paths musco fitted itself (model/path_fitting: 57 frames of the window,
// every 20th row, 10 samples each), which follow this model's toe paths where Moco's file is
// off by up to 23 mm: the solution stays as far from the GeometryPath one, so the difference
// comes from the path kind (gaslat's pelvis moment arms), not from the fit.
TEST(FunctionBasedInverse, OwnFitLeavesTheDifference) {
  InverseOptions options = test::rajagopal80MocoExample(false);
  ModelSpec spec = readOsim(options.model);
  weldJoints(spec, options.weld);
  KinematicsOptions k;
  k.allowExtraColumns = true;
  const PrescribedKinematics kin(readTable(options.kinematics), spec, k);
  std::vector<double> frames, motion;
  const std::vector<int> rows = kin.selectFrames(*options.t0, *options.t1);
  for (size_t i = 0; i < rows.size(); ++i) {
    motion.push_back(kin.rowTimes()[rows[i]]);
    if (i % 20 == 0) frames.push_back(motion.back());
  }
  PathFitOptions fit;
  fit.samplesPerFrame = 10;
  const PathFitResult r = fitFunctionBasedPaths(spec, kin, frames, motion, fit);
  ASSERT_EQ(r.paths.size(), 80u);
  for (const FittedPath& p : r.paths) spec.muscles[p.muscle].functionBasedPath = p.path;
  const std::string file = std::string(MUSCO_BINARY_DIR) + "/own_fit_FunctionBasedPathSet.xml";
  writeFileAtomically(file, formatFunctionBasedPathSet(spec));

  const std::unique_ptr<InverseCase> geometry = prepareInverse(options);
  options.functionBasedPaths = file;
  const std::unique_ptr<InverseCase> own = prepareInverse(options);
  const InverseSolution g = solveInverse(*geometry), o = solveInverse(*own);
  ASSERT_TRUE(g.result.success);
  ASSERT_TRUE(o.result.success);
  const Table a = makeSolutionTable(*geometry, g), b = makeSolutionTable(*own, o);
  int n = 0;
  const double activations = rmsDifference(
      a, b, [](const std::string& l) { return endsWith(l, "/activation"); }, n);
  std::printf(
      "musco's own fit: %d iterations, objective %.6f; activations %.4f RMS from the "
      "GeometryPath solution (%d columns)\n",
      o.result.iterations, o.result.objective, activations, n);
  // Pinned (README), ±2 %: 0.1147 with the fit's default moment arms −dL/dq (0.1075 when fitted
  // to OpenSim's unit-tension moment arms, as PolynomialPathFitter; Moco's fit: 0.1078). The
  // GeometryPath solution uses the unit-tension moment arms, which on gaslat differ from −dL/dq
  // by 7.5 mm RMS (tests/model/path_fitting_test.cpp).
  EXPECT_NEAR(activations, 0.1147, 0.02 * 0.1147);
}

}  // namespace
}  // namespace musco
