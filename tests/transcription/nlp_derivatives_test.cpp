// (e) The whole assembled NLP against central finite differences of its own assembled
// functions at a random point, for every transcription: gradient, constraint Jacobian and the
// Hessian of the Lagrangian with random multipliers; the declared structures must equal the
// actual nonzeros and contain no duplicates.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "../ocp/test_problems.hpp"
#include "transcription/transcription.hpp"

namespace musco::testing {
namespace {

struct Case {
  const char* name;
  TranscriptionOptions options;
};

std::vector<Case> cases() {
  TranscriptionOptions trap, hs, hsInterp;
  trap.scheme = Scheme::Trapezoidal;
  hs.scheme = hsInterp.scheme = Scheme::HermiteSimpson;
  trap.numIntervals = hs.numIntervals = hsInterp.numIntervals = 3;
  hsInterp.interpolateMidpointControls = true;
  return {{"trapezoidal", trap}, {"hermite-simpson", hs}, {"hermite-simpson interp", hsInterp}};
}

using Dense = std::vector<std::vector<double>>;
using Entries = std::set<std::pair<int, int>>;

Entries nonzeros(const Dense& m, double tol, bool lower) {
  Entries e;
  for (size_t r = 0; r < m.size(); ++r)
    for (size_t c = 0; c < m[r].size(); ++c)
      if ((!lower || c <= r) && std::abs(m[r][c]) > tol) e.insert({int(r), int(c)});
  return e;
}

Entries declared(const std::vector<int>& rows, const std::vector<int>& cols) {
  Entries e;
  for (size_t k = 0; k < rows.size(); ++k) e.insert({rows[k], cols[k]});
  return e;
}

TEST(NlpDerivatives, MatchFiniteDifferencesAndDeclaredSparsity) {
  const OcpProblem problem = nonlinearProblem();
  for (const Case& test : cases()) {
    SCOPED_TRACE(test.name);
    auto t = createTranscription(problem, test.options);
    auto ws = t->createWorkspace();
    const int n = t->numVariables(), m = t->numConstraints();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> dist(-1.0, 1.0);
    std::vector<double> x(n), lambda(m);
    for (double& v : x) v = dist(rng);
    for (double& v : lambda) v = dist(rng);
    const double sigma = 0.7;

    std::vector<double> grad(n), g(m), jac(t->numJacobianNonzeros()), hess(t->numHessianNonzeros());
    t->calcGradient(ws, x.data(), grad.data());
    t->calcJacobian(ws, x.data(), jac.data());
    t->calcHessian(ws, x.data(), sigma, lambda.data(), hess.data());
    Dense J(m, std::vector<double>(n, 0.0)), H(n, std::vector<double>(n, 0.0));
    for (size_t k = 0; k < jac.size(); ++k)
      J[t->getJacobianRows()[k]][t->getJacobianCols()[k]] += jac[k];
    for (size_t k = 0; k < hess.size(); ++k) {
      ASSERT_GE(t->getHessianRows()[k], t->getHessianCols()[k]);
      H[t->getHessianRows()[k]][t->getHessianCols()[k]] += hess[k];
    }
    EXPECT_EQ(declared(t->getJacobianRows(), t->getJacobianCols()).size(), jac.size());
    EXPECT_EQ(declared(t->getHessianRows(), t->getHessianCols()).size(), hess.size());

    // ∇L = σ∇J + Jᵀλ from the exact first derivatives.
    auto lagrangianGradient = [&](const std::vector<double>& at) {
      std::vector<double> gr(n), jv(jac.size()), out(n);
      t->calcGradient(ws, at.data(), gr.data());
      t->calcJacobian(ws, at.data(), jv.data());
      for (int j = 0; j < n; ++j) out[j] = sigma * gr[j];
      for (size_t k = 0; k < jv.size(); ++k)
        out[t->getJacobianCols()[k]] += lambda[t->getJacobianRows()[k]] * jv[k];
      return out;
    };
    Dense Jfd(m, std::vector<double>(n)), Hfd(n, std::vector<double>(n));
    double gradErr = 0, jacErr = 0, hessErr = 0;
    std::vector<double> xp = x, xm = x, gp(m), gm(m);
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6;
      xp[j] = x[j] + h;
      xm[j] = x[j] - h;
      const double fd =
          (t->calcObjective(ws, xp.data()) - t->calcObjective(ws, xm.data())) / (2 * h);
      gradErr = std::max(gradErr, std::abs(fd - grad[j]));
      t->calcConstraints(ws, xp.data(), gp.data());
      t->calcConstraints(ws, xm.data(), gm.data());
      for (int r = 0; r < m; ++r) {
        Jfd[r][j] = (gp[r] - gm[r]) / (2 * h);
        jacErr = std::max(jacErr, std::abs(Jfd[r][j] - J[r][j]));
      }
      const auto lp = lagrangianGradient(xp), lm = lagrangianGradient(xm);
      for (int r = 0; r < n; ++r) Hfd[r][j] = (lp[r] - lm[r]) / (2 * h);
      xp[j] = xm[j] = x[j];
    }
    for (int r = 0; r < n; ++r)
      for (int c = 0; c <= r; ++c) hessErr = std::max(hessErr, std::abs(Hfd[r][c] - H[r][c]));
    std::printf("%-24s n %d m %d nnz(J) %d nnz(H) %d  errors: grad %.1e jac %.1e hess %.1e\n",
                test.name, n, m, t->numJacobianNonzeros(), t->numHessianNonzeros(), gradErr, jacErr,
                hessErr);
    EXPECT_LT(gradErr, 1e-7);
    EXPECT_LT(jacErr, 1e-7);
    EXPECT_LT(hessErr, 1e-6);
    EXPECT_EQ(nonzeros(Jfd, 1e-8, false), declared(t->getJacobianRows(), t->getJacobianCols()));
    EXPECT_EQ(nonzeros(Hfd, 1e-8, true), declared(t->getHessianRows(), t->getHessianCols()));

    t->calcConstraints(ws, x.data(), g.data());
    for (double v : g) EXPECT_TRUE(std::isfinite(v));
  }
}

}  // namespace
}  // namespace musco::testing
