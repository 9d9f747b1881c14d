#include "muscle/thelen_curves.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace musco {

ThelenValueSlope calcThelenActiveForceLength(double normFiberLength, double kShapeActive) {
  const double d = normFiberLength - 1.0;
  const double f = std::exp(-d * d / kShapeActive);
  return {f, -2.0 * d / kShapeActive * f};
}

namespace {

// The rational branch of g, valid for 0 ≤ F < A F_len.
ThelenValueSlope calcRationalBranch(double a, double aFl, double f,
                                    const ThelenForceVelocityParams& p) {
  double b, db;
  if (f <= aFl) {
    b = aFl + f / p.af;
    db = 1.0 / p.af;
  } else {
    b = (2.0 + 2.0 / p.af) * (aFl * p.flen - f) / (p.flen - 1.0);
    db = -(2.0 + 2.0 / p.af) / (p.flen - 1.0);
  }
  const double k = 0.25 + 0.75 * a;
  return {k * (f - aFl) / b, k * (b - (f - aFl) * db) / (b * b)};
}

}  // namespace

ThelenValueSlope calcThelenNormFiberVelocity(double activation, double fL, double normFiberForce,
                                             const ThelenForceVelocityParams& p) {
  const double aFl = activation * fL;
  const double fEcc = p.linearThreshold * aFl * p.flen;
  if (normFiberForce > 0.0 && normFiberForce < fEcc)
    return calcRationalBranch(activation, aFl, normFiberForce, p);
  const double f0 = normFiberForce <= 0.0 ? 0.0 : fEcc;
  const ThelenValueSlope g0 = calcRationalBranch(activation, aFl, f0, p);
  return {g0.value + g0.slope * (normFiberForce - f0), g0.slope};
}

double calcThelenForceVelocityInverse(double activation, double fL, double normFiberVelocity,
                                      const ThelenForceVelocityParams& p, double tolerance,
                                      int maxIterations) {
  const double aFl = activation * fL;
  double f = aFl;
  ThelenValueSlope g = calcThelenNormFiberVelocity(activation, fL, f, p);
  double residual = g.value - normFiberVelocity;
  for (int it = 0; std::abs(residual) >= tolerance && it < maxIterations; ++it) {
    f -= residual / g.slope;
    g = calcThelenNormFiberVelocity(activation, fL, f, p);
    residual = g.value - normFiberVelocity;
  }
  if (!(std::abs(residual) < tolerance))
    throw Error(fmt::format(
        "Thelen2003Muscle: force-velocity inversion did not converge (a = {}, f_L = {}, "
        "normalized fiber velocity = {}, residual {})",
        activation, fL, normFiberVelocity, residual));
  return std::max(0.0, f / aFl);
}

}  // namespace musco
