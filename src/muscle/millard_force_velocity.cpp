#include "muscle/millard_force_velocity.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <utility>

#include "muscle/millard_curve_errors.hpp"

namespace musco {

namespace {

constexpr const char* kForward = "ForceVelocityCurve";
constexpr const char* kInverse = "ForceVelocityInverseCurve";

using internal::failCurveProperty;

// The rules both curves share: isometric slope, eccentric near-vmax slope, curvinesses.
void checkSharedRules(const char* curve, const ForceVelocityParams& p) {
  const double fE = p.maxEccentricVelocityForceMultiplier;
  if (!(p.isometricSlope > 1.0))
    failCurveProperty(curve, "isometric_slope", p.isometricSlope, "> 1");
  if (!(p.eccentricSlopeNearVmax >= p.eccentricSlopeAtVmax && p.eccentricSlopeNearVmax < fE - 1.0))
    failCurveProperty(
        curve, "eccentric_slope_near_vmax", p.eccentricSlopeNearVmax,
        fmt::format("in [eccentric_slope_at_vmax, max_eccentric_velocity_force_multiplier - 1) "
                    "= [{}, {})",
                    p.eccentricSlopeAtVmax, fE - 1.0));
  if (!(p.concentricCurviness >= 0.0 && p.concentricCurviness <= 1.0))
    failCurveProperty(curve, "concentric_curviness", p.concentricCurviness, "in [0, 1]");
  if (!(p.eccentricCurviness >= 0.0 && p.eccentricCurviness <= 1.0))
    failCurveProperty(curve, "eccentric_curviness", p.eccentricCurviness, "in [0, 1]");
}

std::vector<QuinticBezierSegment> makeSegments(const ForceVelocityParams& p, const char* curve) {
  const double kC = p.concentricSlopeAtVmax, kNC = p.concentricSlopeNearVmax,
               kIso = p.isometricSlope, kE = p.eccentricSlopeAtVmax, kNE = p.eccentricSlopeNearVmax,
               fE = p.maxEccentricVelocityForceMultiplier;
  const double cC = scaleCurviness(p.concentricCurviness);
  const double cE = scaleCurviness(p.eccentricCurviness);
  const double yNC = 0.05 * (kNC + kC), yNE = fE - 0.05 * (kNE + kE);
  return {calcCornerSegment(-1.0, 0.0, kC, -0.9, yNC, kNC, cC, curve),
          calcCornerSegment(-0.9, yNC, kNC, 0.0, 1.0, kIso, cC, curve),
          calcCornerSegment(0.0, 1.0, kIso, 0.9, yNE, kNE, cE, curve),
          calcCornerSegment(0.9, yNE, kNE, 1.0, fE, kE, cE, curve)};
}

}  // namespace

SmoothSegmentedFunction makeForceVelocityCurve(const ForceVelocityParams& p) {
  const double fE = p.maxEccentricVelocityForceMultiplier;
  if (!(fE > 1.0))
    failCurveProperty(kForward, "max_eccentric_velocity_force_multiplier", fE, "> 1");
  if (!(p.concentricSlopeAtVmax >= 0.0 && p.concentricSlopeAtVmax < 1.0))
    failCurveProperty(kForward, "concentric_slope_at_vmax", p.concentricSlopeAtVmax, "in [0, 1)");
  if (!(p.concentricSlopeNearVmax > p.concentricSlopeAtVmax && p.concentricSlopeNearVmax <= 1.0))
    failCurveProperty(
        kForward, "concentric_slope_near_vmax", p.concentricSlopeNearVmax,
        fmt::format("in (concentric_slope_at_vmax, 1] = ({}, 1]", p.concentricSlopeAtVmax));
  if (!(p.eccentricSlopeAtVmax >= 0.0 && p.eccentricSlopeAtVmax < fE - 1.0))
    failCurveProperty(
        kForward, "eccentric_slope_at_vmax", p.eccentricSlopeAtVmax,
        fmt::format("in [0, max_eccentric_velocity_force_multiplier - 1) = [0, {})", fE - 1.0));
  checkSharedRules(kForward, p);
  return SmoothSegmentedFunction(kForward, makeSegments(p, kForward), p.concentricSlopeAtVmax,
                                 p.eccentricSlopeAtVmax);
}

SmoothSegmentedFunction makeForceVelocityInverseCurve(const ForceVelocityParams& p) {
  const double significantReal = std::pow(std::numeric_limits<double>::epsilon(), 0.875);
  const double fE = p.maxEccentricVelocityForceMultiplier;
  if (!(p.concentricSlopeAtVmax > significantReal && p.concentricSlopeAtVmax < 1.0))
    failCurveProperty(kInverse, "concentric_slope_at_vmax", p.concentricSlopeAtVmax, "in (0, 1)");
  if (!(p.concentricSlopeNearVmax > p.concentricSlopeAtVmax && p.concentricSlopeNearVmax < 1.0))
    failCurveProperty(
        kInverse, "concentric_slope_near_vmax", p.concentricSlopeNearVmax,
        fmt::format("in (concentric_slope_at_vmax, 1) = ({}, 1)", p.concentricSlopeAtVmax));
  if (!(p.eccentricSlopeAtVmax > significantReal && p.eccentricSlopeAtVmax < fE - 1.0))
    failCurveProperty(
        kInverse, "eccentric_slope_at_vmax", p.eccentricSlopeAtVmax,
        fmt::format("in (0, max_eccentric_velocity_force_multiplier - 1) = (0, {})", fE - 1.0));
  checkSharedRules(kInverse, p);
  std::vector<QuinticBezierSegment> segments = makeSegments(p, kInverse);
  for (QuinticBezierSegment& s : segments) std::swap(s.x, s.y);
  return SmoothSegmentedFunction(kInverse, std::move(segments), 1.0 / p.concentricSlopeAtVmax,
                                 1.0 / p.eccentricSlopeAtVmax);
}

}  // namespace musco
