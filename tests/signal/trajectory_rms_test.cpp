// Moco's trajectory RMS (signal/trajectory_rms.hpp) on cases with closed forms.
#include "signal/trajectory_rms.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace musco {
namespace {

SampledTrajectory makeTable(int n, double t0, double t1, double offset) {
  SampledTrajectory t;
  t.values.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double time = t0 + (t1 - t0) * i / (n - 1);
    t.time.push_back(time);
    t.values(i, 0) = 0.2 + 0.1 * time * time + offset;  // quadratics are reproduced exactly
    t.values(i, 1) = 1.0 - time;
  }
  return t;
}

SampledTrajectory column(SampledTrajectory t, int c) {
  t.values = t.values.col(c).eval();
  return t;
}

TEST(MocoTrajectoryRms, ConstantOffsetOnOneOfTwoColumns) {
  const SampledTrajectory a = makeTable(45, 0.45, 1.0, 0.0);
  const SampledTrajectory b = makeTable(31, 0.45, 1.0, 0.01);  // other times, same interval
  EXPECT_NEAR(calcMocoTrajectoryRms(a, b), 0.01 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(calcMocoTrajectoryRms(column(a, 0), column(b, 0)), 0.01, 1e-12);
  EXPECT_NEAR(calcMocoTrajectoryRms(a, a), 0.0, 1e-15);
}

TEST(MocoTrajectoryRms, OutsideItsRangeATrajectoryCountsAsZero) {
  // b covers only the first half of a's interval: over the second half the whole of a counts.
  const SampledTrajectory a = makeTable(101, 0.0, 1.0, 0.0);
  const SampledTrajectory b = makeTable(51, 0.0, 0.5, 0.0);
  const double rms = calcMocoTrajectoryRms(column(a, 1), column(b, 1));
  // ∫_{0.5}^{1} (1 − t)² dt = 1/24 by the trapezoidal rule on 101 points, where the sample at
  // t = 0.5 still has b (difference 0, not 0.25): 1/24 − h/2·0.25, plus the rule's error
  // h²/12·(f′(1) − f′(0.5)) = h²/12, exact for a quadratic; T = 1, C = 1.
  EXPECT_NEAR(rms, std::sqrt(1.0 / 24.0 - 0.005 * 0.25 + 1e-4 / 12), 1e-12);
}

TEST(MocoTrajectoryRms, EndsDifferingByPrintingPrecisionStillMatch) {
  // OpenSim prints times to 8 decimals: the same frames recomputed differ by up to 5e-9 s. Moco
  // would count the whole first sample of one table as 0; within kTimeRangeSlack it counts.
  const SampledTrajectory a = makeTable(151, 0.0, 2.5, 0.0);
  SampledTrajectory b = a;
  b.time.front() -= 4e-9;
  b.time.back() += 4e-9;
  EXPECT_LT(calcMocoTrajectoryRms(a, b), 1e-9);
  b.time.front() -= 1e-2;  // beyond the slack: charged as Moco charges it
  EXPECT_GT(calcMocoTrajectoryRms(a, b), 1e-3);
}

TEST(MocoTrajectoryRms, MismatchedSizesNameTheTrajectory) {
  const SampledTrajectory a = makeTable(10, 0, 1, 0);
  SampledTrajectory b = column(makeTable(10, 0, 1, 0), 0);
  b.what = "ours.sto";
  try {
    calcMocoTrajectoryRms(a, b);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ours.sto"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace musco
