// `hessian = "exact-analytic"` ([solver] in docs/solve.md): Ipopt's exact mode with the
// multibody functions' pairs of differenced (q, u) columns left out
// (DifferencedCurvature::Omitted).
//  - What is left is exactly the "exact" Hessian restricted to the pairs without q or u: the
//    pattern is a subset with no q/u column, and the values agree on it, for every function of
//    the hanging-mass problem (explicit and implicit, compliant and rigid tendon) and of the
//    body-mass parameter problem (its mass–acceleration pairs stay).
//  - Being an approximation elsewhere, it must still find the same optimum: the hanging mass's
//    minimum time as with the full Hessian.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "solve/problem_file.hpp"
#include "solve/solve_case.hpp"
#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::TempDir;

std::unique_ptr<SolveCase> prepare(const TempDir& dir, const std::string& problem) {
  return prepareSolve(readProblemFile(dir.write("p.toml", problem)));
}

std::string hangingMass(const std::string& mode, const std::string& tendon,
                        const std::string& hessian) {
  return test::hangingMassProblem(mode, tendon, "hermite-simpson",
                                  "hessian = \"" + hessian + "\"\n");
}

std::string massParameter(const std::string& hessian) {
  return "[model]\nfile = \"" + test::pendulumModel() +
         "\"\n[dynamics]\nmode = \"implicit\"\n[transcription]\nnum-intervals = 4\n"
         "[time]\nfinal = 1\n[bounds]\n\"/forceset/tau\" = 0.3\n"
         "[goals.effort]\ntype = \"control-effort\"\n"
         "[parameters]\n\"/bodyset/bob/mass\" = { bounds = [0.2, 5], guess = 2 }\n"
         "[solver]\nhessian = \"" +
         hessian + "\"\n";
}

std::vector<const OcpFunction*> functionsOf(const OcpProblem& ocp) {
  std::vector<const OcpFunction*> f{ocp.getDynamics()};
  for (const auto& p : ocp.getPathConstraints()) f.push_back(p.function.get());
  return f;
}

/// The exact-analytic functions of `analytic` against those of `exact` (the same problem) at
/// a point z of nonzero, varied values; returns the number of pairs compared.
int expectRestriction(const SolveCase& exact, const SolveCase& analytic) {
  const std::vector<const OcpFunction*> full = functionsOf(*exact.ocp),
                                        part = functionsOf(*analytic.ocp);
  EXPECT_EQ(full.size(), part.size());
  const int nz = exact.ocp->numPointVariables();
  std::vector<double> z(nz);
  for (int j = 0; j < nz; ++j) z[j] = exact.guess(1, j) + 0.01 * std::sin(1.0 + j);
  std::vector<int> differenced;  // the q/u state columns of the interleaved layout
  for (int j = 0; j < exact.ocp->numStates(); ++j)
    if (exact.ocp->getVariables(VariableKind::State)[j].name.rfind("/jointset/", 0) == 0)
      differenced.push_back(j);
  auto isDifferenced = [&](int c) {
    return std::find(differenced.begin(), differenced.end(), c) != differenced.end();
  };
  int compared = 0;
  for (size_t f = 0; f < full.size() && f < part.size(); ++f) {
    std::vector<double> w(full[f]->numOutputs());
    for (size_t r = 0; r < w.size(); ++r) w[r] = 0.5 + 0.1 * static_cast<double>(r);
    const PointContext ctx{1, exact.guess.rows() > 1 ? 0.01 : 0.0, false};
    std::vector<double> hf(full[f]->getHessianPattern().size()),
        hp(part[f]->getHessianPattern().size());
    full[f]->calcHessian(ctx, z.data(), w.data(), hf.data());
    part[f]->calcHessian(ctx, z.data(), w.data(), hp.data());
    std::map<std::pair<int, int>, double> fullValues;
    for (size_t e = 0; e < hf.size(); ++e) {
      const SparsityEntry& s = full[f]->getHessianPattern()[e];
      fullValues[{s.row, s.col}] += hf[e];
    }
    EXPECT_LE(hp.size(), hf.size()) << part[f]->getName();
    for (size_t e = 0; e < hp.size(); ++e) {
      const SparsityEntry& s = part[f]->getHessianPattern()[e];
      EXPECT_FALSE(isDifferenced(s.row) || isDifferenced(s.col))
          << part[f]->getName() << ": pair (" << s.row << ", " << s.col << ") has a q/u column";
      const auto it = fullValues.find({s.row, s.col});
      if (it == fullValues.end()) {
        ADD_FAILURE() << part[f]->getName() << ": pair (" << s.row << ", " << s.col
                      << ") not in the exact pattern";
        continue;
      }
      EXPECT_NEAR(hp[e], it->second, 1e-12 * std::max(1.0, std::abs(it->second)))
          << part[f]->getName() << " (" << s.row << ", " << s.col << ")";
      ++compared;
    }
  }
  return compared;
}

TEST(ExactAnalyticHessian, IsTheExactHessianWithoutTheDifferencedPairs) {
  TempDir dir;
  int compared = 0;
  for (const char* mode : {"explicit", "implicit"})
    for (const char* tendon : {"compliant", "rigid"})
      compared += expectRestriction(*prepare(dir, hangingMass(mode, tendon, "exact")),
                                    *prepare(dir, hangingMass(mode, tendon, "exact-analytic")));
  const int beforeMass = compared;
  compared += expectRestriction(*prepare(dir, massParameter("exact")),
                                *prepare(dir, massParameter("exact-analytic")));
  EXPECT_GT(compared - beforeMass, 0) << "the mass–acceleration pair must stay";
  EXPECT_GT(beforeMass, 0);
  std::printf("exact-analytic: %d Hessian pairs equal to the exact Hessian's\n", compared);
}

TEST(ExactAnalyticHessian, FindsTheHangingMassMinimumTime) {
  TempDir dir;
  for (const char* mode : {"explicit", "implicit"}) {
    const SolveSolution exact = solveCase(*prepare(dir, hangingMass(mode, "compliant", "exact")),
                                          false),
                        analytic = solveCase(
                            *prepare(dir, hangingMass(mode, "compliant", "exact-analytic")), false);
    ASSERT_TRUE(exact.result.success) << exact.result.statusText;
    ASSERT_TRUE(analytic.result.success) << analytic.result.statusText;
    const double tf = exact.times.back(), dt = std::abs(analytic.times.back() - tf) / tf;
    std::printf(
        "hanging mass %s: t_f %.10f s (exact, %d iterations) vs %.10f s "
        "(exact-analytic, %d iterations), relative %.1e\n",
        mode, tf, exact.result.iterations, analytic.times.back(), analytic.result.iterations, dt);
    EXPECT_LT(dt, 1e-7);
  }
}

}  // namespace
}  // namespace musco
