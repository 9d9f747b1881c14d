// The smooth step of OpenSim's CoordinateLimitForce (model/coordinate_limit_force.hpp) against
// SimTK::Function::Step's closed form. Its generalized force against OpenSim's own force column
// is tests/static_optimization/static_optimization_reference_test.cpp
// (LimitForceMatchesOpenSimsColumn).
#include "model/coordinate_limit_force.hpp"

#include <gtest/gtest.h>

namespace musco {
namespace {

TEST(CoordinateLimitForce, SmoothStepMatchesSimbodysStep) {
  EXPECT_EQ(smoothStep(0, 1, 1, 3, 0.5), 0.0);
  EXPECT_EQ(smoothStep(0, 1, 1, 3, 3.5), 1.0);
  EXPECT_DOUBLE_EQ(smoothStep(0, 1, 1, 3, 2), 0.5);
  EXPECT_DOUBLE_EQ(smoothStep(1, 0, 1, 3, 1.5),
                   1 - 0.25 * 0.25 * 0.25 * (10 - 15 * 0.25 + 6 * 0.0625));
}

}  // namespace
}  // namespace musco
