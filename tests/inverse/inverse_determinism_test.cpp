// The same inverse problem solved twice in one process gives the same solution bit for bit:
// users diff solutions in regression tests. (MUMPS orders the KKT matrix with SCOTCH, whose
// threaded ordering differs from run to run unless it runs on one thread — nlp/ipopt_solver.)
#include <gtest/gtest.h>

#include <cstdio>

#include "example_options.hpp"
#include "inverse/inverse_pipeline.hpp"

namespace musco {
namespace {

TEST(InverseDeterminism, Rajagopal18PresetTwiceIsBitIdentical) {
  const std::unique_ptr<InverseCase> c = prepareInverse(test::rajagopal18Preset());
  const InverseSolution first = solveInverse(*c);
  const InverseSolution second = solveInverse(*c);
  ASSERT_EQ(first.trajectory.rows(), second.trajectory.rows());
  ASSERT_EQ(first.trajectory.cols(), second.trajectory.cols());
  const double largest = (first.trajectory - second.trajectory).cwiseAbs().maxCoeff();
  std::printf("rajagopal18 preset solved twice: %d and %d iterations, largest difference %.3g\n",
              first.result.iterations, second.result.iterations, largest);
  EXPECT_EQ(first.result.iterations, second.result.iterations);
  EXPECT_EQ(largest, 0.0);
  EXPECT_EQ(first.result.objective, second.result.objective);
}

}  // namespace
}  // namespace musco
