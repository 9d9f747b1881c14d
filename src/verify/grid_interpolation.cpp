#include "verify/grid_interpolation.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace musco {

GridInterpolation::GridInterpolation(std::vector<double> gridTimes, Scheme scheme)
    : scheme_(scheme),
      points_(scheme == Scheme::Trapezoidal ? 1 : 2),
      times_(std::move(gridTimes)) {
  const int G = static_cast<int>(times_.size());
  if (G < points_ + 1 || (G - 1) % points_ != 0)
    throw Error(fmt::format("replay: {} grid points do not fit a {} mesh", G, toString(scheme)));
  for (int k = 1; k < G; ++k)
    if (!(times_[k] > times_[k - 1]))
      throw Error(fmt::format("replay: grid times must increase (t[{}] = {}, t[{}] = {})", k - 1,
                              times_[k - 1], k, times_[k]));
  for (int k = 0; k < G; k += points_) mesh_.push_back(times_[k]);
  if (points_ == 2)
    for (int i = 0; i + 1 < static_cast<int>(mesh_.size()); ++i) {
      const double h = mesh_[i + 1] - mesh_[i];
      const double centre = 0.5 * (mesh_[i] + mesh_[i + 1]);
      if (std::abs(times_[2 * i + 1] - centre) > 1e-9 * h)
        throw Error(fmt::format(
            "replay: grid point {} (t = {}) is not the midpoint of its Hermite–Simpson interval",
            2 * i + 1, times_[2 * i + 1]));
    }
  // Confluent Vandermonde V c = [y_0..y_P; y'_0..y'_P] on nodes τ_j = j/P (τ-derivatives).
  const int nodes = points_ + 1, degree = 2 * nodes;
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(degree, degree);
  for (int j = 0; j < nodes; ++j) {
    const double tau = static_cast<double>(j) / points_;
    for (int p = 0; p < degree; ++p) {
      V(j, p) = std::pow(tau, p);
      if (p > 0) V(nodes + j, p) = p * std::pow(tau, p - 1);
    }
  }
  hermite_ = V.inverse();
}

GridInterpolation::Location GridInterpolation::locate(double t) const {
  const int n = numIntervals();
  int i = static_cast<int>(std::upper_bound(mesh_.begin(), mesh_.end(), t) - mesh_.begin()) - 1;
  i = std::clamp(i, 0, n - 1);
  const double h = mesh_[i + 1] - mesh_[i];
  return {i, (t - mesh_[i]) / h, h};
}

double GridInterpolation::interpolateControl(const Eigen::Ref<const Eigen::VectorXd>& c,
                                             double t) const {
  MUSCO_ASSERT(c.size() == numGridPoints());
  const Location at = locate(t);
  const double s = at.tau;
  if (points_ == 1) return (1 - s) * c[at.interval] + s * c[at.interval + 1];
  const int k = 2 * at.interval;
  return (2 * s - 1) * (s - 1) * c[k] + 4 * s * (1 - s) * c[k + 1] + s * (2 * s - 1) * c[k + 2];
}

Eigen::Vector2d GridInterpolation::interpolateHermite(const Eigen::Ref<const Eigen::VectorXd>& y,
                                                      const Eigen::Ref<const Eigen::VectorXd>& ydot,
                                                      double t) const {
  MUSCO_ASSERT(y.size() == numGridPoints() && ydot.size() == numGridPoints());
  const Location at = locate(t);
  const int nodes = points_ + 1, degree = 2 * nodes, k = points_ * at.interval;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> data(degree);
  for (int j = 0; j < nodes; ++j) {
    data[j] = y[k + j];
    data[nodes + j] = at.length * ydot[k + j];
  }
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> coefficients = hermite_ * data;
  double value = 0, slope = 0;
  for (int p = degree - 1; p >= 0; --p) {  // Horner for p and p'
    slope = slope * at.tau + value;
    value = value * at.tau + coefficients[p];
  }
  return {value, slope / at.length};
}

namespace internal {

Eigen::VectorXd calcThreePointSlopes(const std::vector<double>& t, const Eigen::VectorXd& y) {
  const int n = static_cast<int>(t.size());
  Eigen::VectorXd slopes = Eigen::VectorXd::Zero(n);
  if (n < 2) return slopes;
  if (n == 2) return Eigen::VectorXd::Constant(2, (y[1] - y[0]) / (t[1] - t[0]));
  // Derivative at t[k] of the parabola through (t[a], t[b], t[c]) (Lagrange form).
  auto slopeAt = [&](int k, int a, int b, int c) {
    const double ta = t[a], tb = t[b], tc = t[c], x = t[k];
    return y[a] * ((x - tb) + (x - tc)) / ((ta - tb) * (ta - tc)) +
           y[b] * ((x - ta) + (x - tc)) / ((tb - ta) * (tb - tc)) +
           y[c] * ((x - ta) + (x - tb)) / ((tc - ta) * (tc - tb));
  };
  slopes[0] = slopeAt(0, 0, 1, 2);
  for (int k = 1; k < n - 1; ++k) slopes[k] = slopeAt(k, k - 1, k, k + 1);
  slopes[n - 1] = slopeAt(n - 1, n - 3, n - 2, n - 1);
  return slopes;
}

}  // namespace internal
}  // namespace musco
