// A path function may declare Jacobian entries that are zero at some grid points whatever z is
// (OcpFunction::jacobianEntryVanishesAt): the transcription leaves exactly those out of the NLP's
// pattern, keeps them everywhere else, and the assembled Jacobian still equals central finite
// differences of the assembled constraints, every actual nonzero declared.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "../ocp/test_problems.hpp"
#include "transcription/transcription.hpp"

namespace musco::testing {
namespace {

// g(z; k) = c_k u + θ with c_k = 0 at every third grid point: its u entry vanishes there.
class GridScaledPath : public OcpFunction {
 public:
  GridScaledPath() : OcpFunction("grid-scaled u", kNz, 1) {
    setSparsity({{0, kU}, {0, kTheta}}, {});
  }
  static double coefficient(int grid) { return grid % 3 == 0 ? 0.0 : 1.0 + grid; }
  void calc(const PointContext& ctx, const double* z, double* values) const override {
    values[0] = coefficient(ctx.grid) * z[kU] + z[kTheta];
  }
  void calcJacobian(const PointContext& ctx, const double*, double* jacobian) const override {
    jacobian[0] = coefficient(ctx.grid);
    jacobian[1] = 1.0;
  }
  void calcHessian(const PointContext&, const double*, const double*, double*) const override {}
  bool jacobianEntryVanishesAt(int grid, int entry) const override {
    return entry == 0 && coefficient(grid) == 0.0;
  }
};

TEST(VanishingJacobianEntries, StayOutOfTheNlpPatternOnlyWhereTheyVanish) {
  OcpProblem problem = nonlinearProblem();
  const int path = static_cast<int>(problem.getPathConstraints().size());
  problem.addPathConstraint(std::make_shared<GridScaledPath>(), {-10.0}, {10.0}, true);
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    SCOPED_TRACE(scheme == Scheme::Trapezoidal ? "trapezoidal" : "hermite-simpson");
    TranscriptionOptions options;
    options.scheme = scheme;
    options.numIntervals = 4;
    auto t = createTranscription(problem, options);
    const NlpLayout& layout = t->getLayout();
    std::set<std::pair<int, int>> declared;
    for (int n = 0; n < t->numJacobianNonzeros(); ++n)
      declared.insert({t->getJacobianRows()[n], t->getJacobianCols()[n]});
    ASSERT_EQ(declared.size(), static_cast<size_t>(t->numJacobianNonzeros()));
    int left = 0;
    for (int k = 0; k < layout.numGridPoints(); ++k) {
      const int row = layout.pathRow(path, k);
      ASSERT_GE(row, 0);
      const bool vanishes = GridScaledPath::coefficient(k) == 0.0;
      left += vanishes;
      EXPECT_EQ(declared.count({row, layout.variable(VariableKind::Control, k, 0)}),
                vanishes ? 0u : 1u)
          << "grid " << k;
      EXPECT_EQ(declared.count({row, layout.variable(VariableKind::State, k, kTheta)}), 1u);
    }
    EXPECT_GE(left, 2);

    // The assembled Jacobian against central differences of the assembled constraints.
    auto ws = t->createWorkspace();
    const int n = t->numVariables(), m = t->numConstraints();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> dist(-1.0, 1.0);
    std::vector<double> x(n);
    for (double& v : x) v = dist(rng);
    std::vector<double> values(t->numJacobianNonzeros());
    t->calcJacobian(ws, x.data(), values.data());
    std::vector<std::vector<double>> J(m, std::vector<double>(n, 0.0));
    for (size_t e = 0; e < values.size(); ++e)
      J[t->getJacobianRows()[e]][t->getJacobianCols()[e]] += values[e];
    const double h = 1e-6;
    std::vector<double> gp(m), gm(m);
    for (int j = 0; j < n; ++j) {
      std::vector<double> xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      t->calcConstraints(ws, xp.data(), gp.data());
      t->calcConstraints(ws, xm.data(), gm.data());
      for (int r = 0; r < m; ++r) {
        const double fd = (gp[r] - gm[r]) / (2 * h);
        EXPECT_NEAR(J[r][j], fd, 1e-6 * (1 + std::abs(fd))) << "row " << r << " col " << j;
        if (std::abs(fd) > 1e-9)
          EXPECT_EQ(declared.count({r, j}), 1u) << "row " << r << " col " << j;
      }
    }
  }
}

}  // namespace
}  // namespace musco::testing
