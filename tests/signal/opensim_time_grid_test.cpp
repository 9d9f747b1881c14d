// The filtered time grid against OpenSim's inverse-dynamics output times: the frames OpenSim
// wrote are rows of the padded (and, for gait10dof18musc, resampled) grid, chosen with "last row
// with time <= t" (../shared/docs/opensim-algorithms.md §4 steps 3 and 8). gait10dof18musc's
// times are written to 8 decimals, so its steps differ by 1e-8 and OpenSim resampled at the
// minimum step: its output times (−5e-7, 0.01666616, …) exist only on that new grid.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "numeric_rows.hpp"
#include "signal/lowpass_filter.hpp"

using namespace musco;
using musco::test::readNumericRows;

namespace {

void checkFrameTimes(const std::string& coordinates, const std::string& reference, double t0,
                     double t1, bool expectResampled) {
  const auto rows = readNumericRows(std::string(MUSCO_SOURCE_DIR) + "/" + coordinates);
  ASSERT_GE(rows.size(), 4u);
  std::vector<double> time;
  Eigen::MatrixXd data(rows.size(), rows[0].size() - 1);
  for (size_t i = 0; i < rows.size(); ++i) {
    time.push_back(rows[i][0]);
    for (size_t j = 1; j < rows[i].size(); ++j) data(i, j - 1) = rows[i][j];
  }
  const FilteredSignal f = lowpassOpenSim(time, data, 6.0);
  EXPECT_EQ(f.resampled, expectResampled);

  const double ts = std::max(f.time.front(), t0), te = std::min(f.time.back(), t1);
  size_t is = 0, ie = 0;
  for (size_t i = 0; i < f.time.size(); ++i) {
    if (f.time[i] <= ts) is = i;
    if (f.time[i] <= te) ie = i;
  }
  const auto expected = readNumericRows(std::string(MUSCO_SOURCE_DIR) + "/" + reference);
  ASSERT_EQ(ie - is + 1, expected.size());
  double worst = 0;
  for (size_t k = 0; k < expected.size(); ++k)
    worst = std::max(worst, std::fabs(f.time[is + k] - expected[k][0]));
  std::printf("%s: %zu frames, first %.8f, worst time difference to OpenSim %.2e s\n",
              reference.c_str(), expected.size(), f.time[is], worst);
  EXPECT_LE(worst, 5e-9);  // the reference is written with 8 decimals
}

}  // namespace

TEST(OpenSimTimeGrid, Gait10dofResampledGridMatchesInverseDynamicsFrames) {
  checkFrameTimes("data/gait10dof18musc/subject01_walk_IK.mot",
                  "data/gait10dof18musc/reference/subject01_walk_ID.sto", 0.0, 2.5, true);
}

TEST(OpenSimTimeGrid, Rajagopal18PaddedGridMatchesInverseDynamicsFrames) {
  checkFrameTimes("data/rajagopal18/subject_walk_armless_coordinates.mot",
                  "data/rajagopal18/reference/opensim_id.sto", 0.3, 1.2, false);
}
