// GcvFit::Interpolate (GCVSPL with smoothing parameter 0, one factorisation for all columns)
// against OpenSim's call, SimTK::SplineFitter<Real>::fitFromErrorVariance(d, t, y, 0.0), on every
// column of the sample tables, at the knots and the midpoints between them.
//
// "Within rounding" is measured, not assumed: the same figures are computed for SplineFitter
// against itself after moving every sample by one ulp (a fixed pseudo-random sign per sample).
// Values agree to a few ulps of the column's largest value; derivatives of an interpolating
// spline through dense samples amplify rounding by ~1/h^k, and there the fast path differs from
// OpenSim by no more than OpenSim differs from itself under a one-ulp change of its input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "numeric_rows.hpp"
#include "signal/gcvspl.hpp"
#include "signal/spline.hpp"

using namespace musco;

namespace {

constexpr int kMaxOrder = 2;

struct Figures {
  double worst[kMaxOrder + 1] = {0, 0, 0};  // max over columns of max|a − b| / scale
};

// max_k |a_k − b_k| / scale per order, folded into `figures`. The scale of derivative `order` is
// max_k |b_k|, but at least max|y| / span^order: a constant column (gait10dof18musc's COP height)
// has derivatives that are pure rounding noise, which must not be its own yardstick.
void fold(const std::vector<double>& a, const std::vector<double>& b, int numT, double yScale,
          double span, Figures& figures) {
  for (int order = 0; order <= kMaxOrder; ++order) {
    double scale = yScale / std::pow(span, order), difference = 0;
    for (int k = 0; k < numT; ++k) {
      scale = std::max(scale, std::fabs(b[order * numT + k]));
      difference = std::max(difference, std::fabs(a[order * numT + k] - b[order * numT + k]));
    }
    if (scale > 0) figures.worst[order] = std::max(figures.worst[order], difference / scale);
  }
}

void compareWithSplineFitter(const std::string& file, int requestedDegree) {
  const auto rows = test::readNumericRows(std::string(MUSCO_SOURCE_DIR) + "/" + file);
  ASSERT_GE(rows.size(), 8u) << file;
  const int n = static_cast<int>(rows.size()), numColumns = static_cast<int>(rows[0].size()) - 1;
  std::vector<double> time(n);
  Eigen::MatrixXd data(n, numColumns);
  for (int i = 0; i < n; ++i) {
    time[i] = rows[i][0];
    for (int j = 0; j < numColumns; ++j) data(i, j) = rows[i][j + 1];
  }
  const int degree = interpolatingDegree(requestedDegree, n);
  const SplineSet fast(degree, time, data, file, GcvFit::Interpolate);

  std::vector<double> points;
  for (int i = 0; i < n; ++i) {
    points.push_back(time[i]);
    if (i + 1 < n) points.push_back(0.5 * (time[i] + time[i + 1]));
  }
  const int numT = static_cast<int>(points.size());
  std::mt19937 random(12345);
  Figures fastVsOpenSim, openSimVsPerturbed;
  std::vector<double> reference((kMaxOrder + 1) * numT), other((kMaxOrder + 1) * numT);
  for (int j = 0; j < numColumns; ++j) {
    const std::vector<double> y(data.col(j).data(), data.col(j).data() + n);
    const double yScale = data.col(j).cwiseAbs().maxCoeff(), span = time.back() - time.front();
    internal::splineFitterReference(degree, n, time.data(), y.data(), numT, points.data(),
                                    kMaxOrder, reference.data());
    for (int order = 0; order <= kMaxOrder; ++order)
      for (int k = 0; k < numT; ++k)
        other[order * numT + k] = fast.calcDerivative(order, j, points[k]);
    fold(other, reference, numT, yScale, span, fastVsOpenSim);

    std::vector<double> perturbed = y;
    for (double& v : perturbed) v = std::nextafter(v, (random() & 1) ? HUGE_VAL : -HUGE_VAL);
    internal::splineFitterReference(degree, n, time.data(), perturbed.data(), numT, points.data(),
                                    kMaxOrder, other.data());
    fold(other, reference, numT, yScale, span, openSimVsPerturbed);
  }
  std::printf(
      "%s (%d rows x %d columns, degree %d), max relative difference value / d1 / d2:\n"
      "  Interpolate vs SplineFitter          %.2e / %.2e / %.2e\n"
      "  SplineFitter vs itself, y +- 1 ulp   %.2e / %.2e / %.2e\n",
      file.c_str(), n, numColumns, degree, fastVsOpenSim.worst[0], fastVsOpenSim.worst[1],
      fastVsOpenSim.worst[2], openSimVsPerturbed.worst[0], openSimVsPerturbed.worst[1],
      openSimVsPerturbed.worst[2]);
  EXPECT_LE(fastVsOpenSim.worst[0], 1e-14) << file;
  for (int order = 1; order <= kMaxOrder; ++order)
    EXPECT_LE(fastVsOpenSim.worst[order], std::max(1e-13, 2 * openSimVsPerturbed.worst[order]))
        << file << " order " << order;
}

}  // namespace

TEST(GcvSplineInterpolate, MatchesSplineFitterOnRajagopal18Tables) {
  compareWithSplineFitter("data/rajagopal18/subject_walk_armless_coordinates.mot", 5);
  compareWithSplineFitter("data/rajagopal18/subject_walk_armless_grfs.mot", 3);
}

TEST(GcvSplineInterpolate, MatchesSplineFitterOnRajagopal80Tables) {
  compareWithSplineFitter("data/rajagopal80/coordinates.sto", 5);
  compareWithSplineFitter("data/rajagopal80/grf_walk.mot", 3);
}

TEST(GcvSplineInterpolate, MatchesSplineFitterOnGait10dofTables) {
  compareWithSplineFitter("data/gait10dof18musc/subject01_walk_IK.mot", 5);
  compareWithSplineFitter("data/gait10dof18musc/subject01_walk_grf.mot", 3);
  compareWithSplineFitter("data/gait10dof18musc/subject01_walk_IK.mot", 7);
  compareWithSplineFitter("data/gait10dof18musc/subject01_walk_IK.mot", 1);
}
