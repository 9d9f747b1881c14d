#pragma once
// Continuous inputs for a forward replay from values at a transcription's grid points
// (transcription/mesh.hpp: mesh times T_i = t_{iP}, P = 1 trapezoidal, 2 Hermite–Simpson;
// interval i = [T_i, T_{i+1}], h_i = T_{i+1} − T_i, local time τ = (t − T_i)/h_i ∈ [0, 1]).
//
// Controls, as the transcription implies:
//   trapezoidal     c(t) = (1 − τ) c_i + τ c_{i+1}         (the trapezoidal rule integrates
//                                                           f(c) exactly for linear c)
//   Hermite–Simpson c(t) = (2τ − 1)(τ − 1) c_i + 4τ(1 − τ) c̄_i + τ(2τ − 1) c_{i+1}
//                   (the quadratic through mesh point, midpoint, mesh point: Simpson's rule
//                   is exact for it; midpoint controls are free variables of the NLP, so
//                   linear interpolation would ignore c̄_i)
// Both are continuous in t with kinks at mesh points.
//
// Signals known with their time derivatives (lMT with vMT): the Hermite interpolant p of
// degree 2P + 1 on each interval matching the values and derivatives at the interval's P + 1
// grid points, so p' is the velocity the replay uses and lMT, vMT stay consistent.
// Interpolation error for a smooth y (Cauchy remainder, product over the interval's nodes):
//   P = 1 (cubic):   |y − p| ≤ h⁴/384 · max|y⁽⁴⁾|,          |y' − p'| = O(h³)
//   P = 2 (quintic): |y − p| ≤ h⁶/311040 · max|y⁽⁶⁾|,       |y' − p'| = O(h⁵)
// far below the transcriptions' own errors (O(h²), O(h⁴)).
// Outside [t_0, t_{G−1}] the first or last interval's polynomial is extrapolated.
#include <Eigen/Core>
#include <vector>

#include "transcription/mesh.hpp"
#include "verify/verify_export.hpp"

namespace musco {

namespace internal {
/// dy/dt at every sample from the parabola through it and its two neighbours (one-sided
/// parabolas at the ends): second-order accurate on non-uniform grids.
MUSCO_VERIFY_API Eigen::VectorXd calcThreePointSlopes(const std::vector<double>& t,
                                                      const Eigen::VectorXd& y);
}  // namespace internal

class MUSCO_VERIFY_API GridInterpolation {
 public:
  struct Location {
    int interval;   ///< i
    double tau;     ///< (t − T_i)/h_i
    double length;  ///< h_i
  };

  /// Throws Error unless the times increase and fit the scheme (Hermite–Simpson: an odd count
  /// ≥ 3 with every midpoint at its interval's centre to 1e-9·h).
  GridInterpolation(std::vector<double> gridTimes, Scheme scheme);

  Scheme getScheme() const { return scheme_; }
  int numGridPoints() const { return static_cast<int>(times_.size()); }
  int numIntervals() const { return static_cast<int>(mesh_.size()) - 1; }
  int pointsPerInterval() const { return points_; }
  const std::vector<double>& getGridTimes() const { return times_; }

  Location locate(double t) const;
  /// c(t) from c at every grid point (G samples).
  double interpolateControl(const Eigen::Ref<const Eigen::VectorXd>& samples, double t) const;
  /// (p(t), p'(t)) from y and ẏ at every grid point.
  Eigen::Vector2d interpolateHermite(const Eigen::Ref<const Eigen::VectorXd>& values,
                                     const Eigen::Ref<const Eigen::VectorXd>& derivatives,
                                     double t) const;

 private:
  Scheme scheme_;
  int points_;
  std::vector<double> times_, mesh_;
  // Inverse confluent Vandermonde: polynomial coefficients from [y_j; h·ẏ_j].
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> hermite_;
};

}  // namespace musco
