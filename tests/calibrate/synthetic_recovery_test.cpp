// Issue 17's acceptance: parameters altered on gait10dof18musc are recovered from two trials
// where the calibration calls them identifiable, and the ones it does not are named with the
// reason (tests/calibrate/synthetic_gait.hpp for the case).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "synthetic_gait.hpp"

namespace musco {
namespace {

double truthOf(const CalibrationParameter& p) {
  const auto& truth = test::syntheticGait().truth;
  const auto it = truth.find(p.muscle);
  if (it == truth.end()) return 1.0;
  return p.kind == MuscleParameter::OptimalFiberLength ? it->second.first : it->second.second;
}

TEST(SyntheticRecovery, IdentifiableParametersWithinTwoPercentFromTwoTrials) {
  const test::SyntheticCalibration c = test::calibrateSynthetic(test::syntheticGait().nominalModel);
  ASSERT_TRUE(c.solution.result.success) << c.solution.result.statusText;
  const auto& parameters = c.problem->getParameters();
  ASSERT_EQ(parameters.size(), 18u);
  int identifiable = 0, alteredRecovered = 0;
  double worst = 0;
  std::vector<std::string> notIdentifiable;
  for (size_t p = 0; p < parameters.size(); ++p) {
    const double truth = truthOf(parameters[p]), estimate = c.solution.estimates[p];
    const double error = std::abs(estimate / truth - 1.0);
    const ParameterIdentifiability& id = c.identifiability[p];
    std::printf("%-13s %-21s truth %.3f estimate %.4f error %5.2f%%  S_c %.3f  %s\n",
                parameters[p].muscle.c_str(), toString(parameters[p].kind), truth, estimate,
                100 * error, id.conditionalSensitivity,
                id.identifiable ? "identifiable" : id.reason.c_str());
    if (id.identifiable) {
      ++identifiable;
      worst = std::max(worst, error);
      EXPECT_LT(error, 0.02) << parameters[p].muscle << " " << toString(parameters[p].kind);
      if (truth != 1.0) ++alteredRecovered;
    } else {
      notIdentifiable.push_back(parameters[p].muscle + " " + toString(parameters[p].kind) + ": " +
                                id.reason);
    }
  }
  std::printf("identifiable %d of %zu, worst error %.2f%%; altered recovered %d of 12\n",
              identifiable, parameters.size(), 100 * worst, alteredRecovered);
  // Every altered parameter is identifiable and recovered; the short head of biceps femoris (a
  // small knee flexor beside the hamstrings) is not, through its moment arms.
  EXPECT_EQ(alteredRecovered, 12);
  EXPECT_EQ(notIdentifiable,
            (std::vector<std::string>{"bifemsh_r optimal_fiber_length: moment-arm-limited",
                                      "bifemsh_r tendon_slack_length: moment-arm-limited"}));
}

// Started at the truth, the calibration stays there (the two-phase solve of
// calibration_solve.hpp; one phase from the cold guess drifted up to 17 %).
TEST(SyntheticRecovery, StaysAtTheTruthWhenStartedThere) {
  const test::SyntheticCalibration c = test::calibrateSynthetic(test::syntheticGait().alteredModel);
  ASSERT_TRUE(c.solution.result.success) << c.solution.result.statusText;
  double worst = 0;
  for (size_t p = 0; p < c.problem->getParameters().size(); ++p)
    if (c.identifiability[p].identifiable)
      worst = std::max(worst, std::abs(c.solution.estimates[p] - 1.0));
  std::printf("worst identifiable drift from the truth: %.2f%%\n", 100 * worst);
  EXPECT_LT(worst, 0.02);
}

// Why two phases: from the cold guess with θ free, Ipopt settles in another local minimum above
// the truth's objective (docs/calibrate.md: 1.0104 against 1.0034, θ up to 18 % off).
TEST(SyntheticRecovery, OnePhaseFromTheColdGuessLeavesTheTruth) {
  const std::string truth = test::syntheticGait().alteredModel;
  const test::SyntheticCalibration held = test::calibrateSynthetic(truth, 0);
  const test::SyntheticCalibration one = test::calibrateSynthetic(truth, 1);
  ASSERT_TRUE(held.solution.result.success && one.solution.result.success);
  double drift = 0;
  for (double e : one.solution.estimates) drift = std::max(drift, std::abs(e - 1.0));
  std::printf("objective at the truth %.4f; one phase %.4f, drift up to %.1f%%\n",
              held.solution.result.objective, one.solution.result.objective, 100 * drift);
  EXPECT_NEAR(held.solution.result.objective, 1.0034, 0.003);
  EXPECT_GT(one.solution.result.objective, held.solution.result.objective + 0.003);
  EXPECT_GT(drift, 0.10);
}

// Fiber-length targets ("ultrasound", from the truth) of bifemsh_r, the one muscle the EMG alone
// cannot calibrate, recover its parameters too.
TEST(SyntheticRecovery, FiberLengthTargetsRecoverWhatTheMomentsCannot) {
  const test::SyntheticCalibration c =
      test::calibrateSynthetic(test::syntheticGait().nominalModel, 2, true);
  ASSERT_TRUE(c.solution.result.success) << c.solution.result.statusText;
  double worst = 0;
  for (size_t p = 0; p < c.problem->getParameters().size(); ++p) {
    const CalibrationParameter& q = c.problem->getParameters()[p];
    const double error = std::abs(c.solution.estimates[p] / truthOf(q) - 1.0);
    std::printf("%-13s %-21s error %5.2f%%  S_c %.3f  %s\n", q.muscle.c_str(), toString(q.kind),
                100 * error, c.identifiability[p].conditionalSensitivity,
                c.identifiability[p].identifiable ? "identifiable" : "not");
    EXPECT_TRUE(c.identifiability[p].identifiable) << q.muscle << " " << toString(q.kind);
    worst = std::max(worst, error);
  }
  std::printf("worst error %.2f%%\n", 100 * worst);
  EXPECT_LT(worst, 0.02);
}

}  // namespace
}  // namespace musco
