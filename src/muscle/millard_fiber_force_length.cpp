#include "muscle/millard_fiber_force_length.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "muscle/millard_curve_errors.hpp"

namespace musco {

namespace {
constexpr const char* kName = "FiberForceLengthCurve";

[[noreturn]] void fail(const char* property, double value, const std::string& expected) {
  internal::failCurveProperty(kName, property, value, expected);
}
}  // namespace

SmoothSegmentedFunction makeFiberForceLengthCurve(const FiberForceLengthParams& p) {
  const int nSet = int(p.stiffnessAtLowForce.has_value()) +
                   int(p.stiffnessAtOneNormForce.has_value()) + int(p.curviness.has_value());
  internal::checkAllOrNoneSet(
      kName, "stiffness_at_low_force, stiffness_at_one_norm_force and curviness", nSet);
  const double e0 = p.strainAtZeroForce, e1 = p.strainAtOneNormForce;
  if (!(e1 > e0))
    fail("strain_at_one_norm_force", e1, fmt::format("> strain_at_zero_force ({})", e0));
  const double kIso = nSet == 3 ? *p.stiffnessAtOneNormForce : 2.0 / (e1 - e0);
  const double kLow = nSet == 3 ? *p.stiffnessAtLowForce : 0.2;
  const double kappa = nSet == 3 ? *p.curviness : 0.75;
  if (!(kIso > 1.0 / (e1 - e0)))
    fail(
        "stiffness_at_one_norm_force", kIso,
        fmt::format("> 1/(strain_at_one_norm_force - strain_at_zero_force) = {}", 1.0 / (e1 - e0)));
  if (!(kLow > 0.0 && kLow < 1.0 / (e1 - e0)))
    fail("stiffness_at_low_force", kLow,
         fmt::format("in (0, 1/(strain_at_one_norm_force - strain_at_zero_force)) = (0, {})",
                     1.0 / (e1 - e0)));
  if (!(kappa >= 0.0 && kappa <= 1.0)) fail("curviness", kappa, "in [0, 1]");

  const double c = scaleCurviness(kappa);
  const double xz = 1.0 + e0, xi = 1.0 + e1;
  const double delta = std::min(0.1 / kIso, 0.1 * (xi - xz));
  const double xLow = xz + delta, yLow = kLow * delta / 2.0;
  std::vector<QuinticBezierSegment> segments{
      calcCornerSegment(xz, 0.0, 0.0, xLow, yLow, kLow, c, kName),
      calcCornerSegment(xLow, yLow, kLow, xi, 1.0, kIso, c, kName)};
  return SmoothSegmentedFunction(kName, std::move(segments), 0.0, kIso);
}

}  // namespace musco
