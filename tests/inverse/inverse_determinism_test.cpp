// The same inverse problem solved twice in one process gives the same solution bit for bit:
// users diff solutions in regression tests. (MUMPS orders the KKT matrix with SCOTCH, whose
// threaded ordering differs from run to run unless it runs on one thread — nlp/ipopt_solver.)
#include <gtest/gtest.h>

#include <cstdio>

#include "inverse/inverse_pipeline.hpp"

namespace musco {
namespace {

TEST(InverseDeterminism, Rajagopal18PresetTwiceIsBitIdentical) {
  const std::string root = MUSCO_SOURCE_DIR;
  InverseOptions o;  // examples/rajagopal18_inverse.toml
  o.model = root + "/models/rajagopal18/subject_walk_armless_18musc.osim";
  o.kinematics = root + "/data/rajagopal18/subject_walk_armless_coordinates.mot";
  o.externalLoads = root + "/data/rajagopal18/subject_walk_armless_external_loads.xml";
  o.weld = {"subtalar_r", "subtalar_l", "mtp_r", "mtp_l"};
  o.ignorePassive = true;
  o.tendon = TendonChoice::Model;
  o.filterHz = 6;
  o.allowExtraColumns = true;
  o.t0 = 0.45;
  o.t1 = 1.0;
  o.meshInterval = 0.025;
  o.tolerance = 1e-4;
  o.constraintTolerance = 1e-4;
  o.progress = false;
  const std::unique_ptr<InverseCase> c = prepareInverse(o);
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
