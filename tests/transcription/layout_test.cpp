// (f) The NLP layout: every (kind, grid, component) index unique and the set contiguous;
// constraint blocks tile [0, m); it prints itself; mesh and grid times.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "../ocp/test_problems.hpp"
#include "common/error.hpp"
#include "transcription/transcription.hpp"

namespace musco::testing {
namespace {

TEST(NlpLayout, IndicesAreUniqueAndContiguous) {
  const OcpProblem problem = nonlinearProblem();
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    TranscriptionOptions options;
    options.scheme = scheme;
    options.numIntervals = 4;
    options.interpolateMidpointControls = true;
    auto t = createTranscription(problem, options);
    const NlpLayout& L = t->getLayout();
    std::set<int> vars;
    for (int k = 0; k < L.numGridPoints(); ++k)
      for (VariableKind kind :
           {VariableKind::State, VariableKind::Control, VariableKind::Algebraic})
        for (int j = 0; j < L.numOf(kind); ++j)
          EXPECT_TRUE(vars.insert(L.variable(kind, k, j)).second);
    EXPECT_EQ(static_cast<int>(vars.size()), L.numVariables());
    EXPECT_EQ(*vars.begin(), 0);
    EXPECT_EQ(*vars.rbegin(), L.numVariables() - 1);

    std::vector<int> rows;
    auto block = [&](int first, int size) {
      ASSERT_GE(first, 0);
      for (int r = first; r < first + size; ++r) rows.push_back(r);
    };
    int pathBlocks = 0;
    for (int k = 0; k < L.numGridPoints(); ++k)
      for (int c = 0; c < 2; ++c)
        if (L.pathRow(c, k) >= 0) {
          block(L.pathRow(c, k), 1);
          ++pathBlocks;
        }
    for (int i = 1; i <= L.numIntervals(); ++i)
      for (int s = 0; s < L.numStencils(); ++s)
        block(L.stencilRow(i, s), L.numOf(L.getStencil(s).kind));
    block(L.endpointRow(0), 2);
    std::sort(rows.begin(), rows.end());
    ASSERT_EQ(static_cast<int>(rows.size()), L.numConstraints());
    for (int r = 0; r < L.numConstraints(); ++r) EXPECT_EQ(rows[r], r);

    const int P = scheme == Scheme::Trapezoidal ? 1 : 2;
    EXPECT_EQ(L.numGridPoints(), 4 * P + 1);
    // residual everywhere (atMidpoints), "theta plus u" at the 5 mesh points only
    EXPECT_EQ(pathBlocks, L.numGridPoints() + 5);
    EXPECT_EQ(L.numStencils(), scheme == Scheme::Trapezoidal ? 1 : 3);

    std::ostringstream out;
    L.print(out);
    std::printf("%s", out.str().c_str());
    EXPECT_NE(out.str().find(fmt::format("NLP layout: {} variables, {} constraints; 4 intervals",
                                         L.numVariables(), L.numConstraints())),
              std::string::npos);
    EXPECT_NE(out.str().find("endpoint nonlinear endpoint"), std::string::npos);
    EXPECT_EQ(
        L.variableName(L.variable(VariableKind::Control, 1, 0)),
        scheme == Scheme::Trapezoidal ? "control 'u' @ grid 1" : "control 'u' @ grid 1 (midpoint)");
    EXPECT_EQ(L.constraintName(L.stencilRow(2, 0) + 1),
              scheme == Scheme::Trapezoidal ? "trapezoidal defect of state 'omega' @ interval 2"
                                            : "hermite defect of state 'omega' @ interval 2");
  }
}

TEST(Mesh, IntervalCountAndGridTimes) {
  TranscriptionOptions options;
  options.meshInterval = 0.025;
  EXPECT_EQ(Mesh::create(options, 0.45, 1.0).numIntervals, 22);  // the Moco preset
  options.meshInterval = 0.02;
  EXPECT_EQ(Mesh::create(options, 0.45, 1.0).numIntervals, 28);  // ceil(27.5)
  const std::vector<double> hs = gridTimes(options, 0.45, 1.0);
  ASSERT_EQ(hs.size(), 57u);
  EXPECT_DOUBLE_EQ(hs[1], 0.45 + 0.55 / 56);  // midpoint of interval 1
  EXPECT_EQ(hs.back(), 1.0);
  options.scheme = Scheme::Trapezoidal;
  EXPECT_EQ(gridTimes(options, 0.45, 1.0).size(), 29u);
}

TEST(Transcription, ChecksTheProblemsGrid) {
  OcpProblem problem = doubleIntegrator();
  TranscriptionOptions options;
  options.numIntervals = 5;
  problem.setGridTimes(gridTimes(options, 0.0, 1.0));
  EXPECT_NO_THROW(createTranscription(problem, options));
  options.scheme = Scheme::Trapezoidal;
  try {
    createTranscription(problem, options);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "transcription: the problem was built on 11 grid points, the trapezoidal "
                 "transcription with 5 intervals uses 6");
  }
}

TEST(Transcription, BoundsAndQuadrature) {
  const OcpProblem problem = nonlinearProblem();
  TranscriptionOptions options;
  options.numIntervals = 2;
  auto t = createTranscription(problem, options);
  const NlpLayout& L = t->getLayout();
  std::vector<double> lo(t->numVariables()), up(t->numVariables());
  t->getVariableBounds(lo.data(), up.data());
  const int last = L.numGridPoints() - 1;
  EXPECT_EQ(lo[L.variable(VariableKind::State, 0, 0)], 0.1);  // initial theta fixed
  EXPECT_EQ(up[L.variable(VariableKind::State, 0, 0)], 0.1);
  EXPECT_EQ(lo[L.variable(VariableKind::State, 1, 0)], -3);
  EXPECT_EQ(up[L.variable(VariableKind::State, last, 1)], 1);  // final omega
  EXPECT_TRUE(std::isinf(up[L.variable(VariableKind::State, 1, 1)]));
  std::vector<double> gl(t->numConstraints()), gu(t->numConstraints());
  t->getConstraintBounds(gl.data(), gu.data());
  EXPECT_EQ(gu[L.pathRow(1, 0)], 5.0);
  EXPECT_EQ(gl[L.endpointRow(0)], -1.0);
  double sum = 0;
  for (double q : t->quadratureWeights()) sum += q;
  EXPECT_NEAR(sum, 1.1, 1e-14);  // window 0.2..1.3
  EXPECT_NEAR(t->quadratureWeights()[1], 4.0 / 6.0 * 0.55, 1e-15);
  const Eigen::MatrixXd Z = t->unpackTrajectory(t->initialGuess().data());
  EXPECT_EQ(Z(3, 3), 0.4);
  EXPECT_EQ(t->packTrajectory(Z), t->initialGuess());
}

}  // namespace
}  // namespace musco::testing
