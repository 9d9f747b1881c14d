// The force balance declares an entry vanishing at a grid point where its precomputed coefficient
// is exactly zero, and the transcription leaves it out of the KKT pattern there. On the rajagopal80
// study (examples/rajagopal80_inverse.toml) those are the gastrocnemii's moment arms about the
// pelvis and hip coordinates, below the precompute's round-off floor at most grid points and a
// fraction of a millimetre at the rest (OpenSim's unit-tension moment arm on a wrapped path):
// 1482 entries, the figure src/transcription/transcription.cpp and docs/scaling.md quote. Every
// such entry is zero in the function's own Jacobian at the guess, and every other entry is in
// the NLP.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "example_options.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/muscle_redundancy_problem.hpp"
#include "transcription/transcription.hpp"

namespace musco {
namespace {

TEST(ForceBalanceSparsity, TheStudysZeroMomentArmsStayOutOfTheKktPattern) {
  const std::unique_ptr<InverseCase> c = prepareInverse(test::rajagopal80Study());
  const OcpFunction& balance = c->problem->getForceBalance();
  const Transcription& t = *c->transcription;
  const NlpLayout& layout = t.getLayout();
  ASSERT_EQ(&balance, c->problem->getOcp().getPathConstraints()[0].function.get());
  std::set<std::pair<int, int>> declared;
  for (int n = 0; n < t.numJacobianNonzeros(); ++n)
    declared.insert({t.getJacobianRows()[n], t.getJacobianCols()[n]});

  const Eigen::MatrixXd guess = c->problem->calcInitialGuess();
  const SparsityPattern& pattern = balance.getJacobianPattern();
  std::vector<double> z(guess.cols()), jacobian(pattern.size());
  std::set<std::string> muscles, coordinates;
  int vanishing = 0;
  for (int k = 0; k < layout.numGridPoints(); ++k) {
    for (int j = 0; j < guess.cols(); ++j) z[j] = guess(k, j);
    balance.calcJacobian({k, t.gridTimes()[k], layout.isMidpoint(k)}, z.data(), jacobian.data());
    const int row = layout.pathRow(0, k);
    for (size_t n = 0; n < pattern.size(); ++n) {
      const bool inNlp =
          declared.count({row + pattern[n].row, layout.pointOffset(k) + pattern[n].col}) == 1;
      if (!balance.jacobianEntryVanishesAt(k, static_cast<int>(n))) {
        EXPECT_TRUE(inNlp) << "grid " << k << " entry " << n;
        continue;
      }
      ++vanishing;
      EXPECT_EQ(jacobian[n], 0.0) << "grid " << k << " entry " << n;
      EXPECT_FALSE(inNlp) << "grid " << k << " entry " << n;
      const std::string variable = layout.variableName(layout.pointOffset(k) + pattern[n].col);
      muscles.insert(variable.substr(0, variable.find(" @")));
      coordinates.insert(balance.getOutputName(pattern[n].row));
    }
  }
  EXPECT_EQ(vanishing, 1482);
  for (const std::string& m : muscles) EXPECT_NE(m.find("/forceset/gas"), std::string::npos) << m;
  for (const std::string& q : coordinates)
    EXPECT_TRUE(q.rfind("pelvis_", 0) == 0 || q.rfind("hip_", 0) == 0) << q;
}

}  // namespace
}  // namespace musco
