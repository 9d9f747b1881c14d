#include "muscle/millard_active_force_length.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "muscle/millard_curve_errors.hpp"

namespace musco {

namespace {
constexpr const char* kName = "ActiveForceLengthCurve";
}  // namespace

SmoothSegmentedFunction makeActiveForceLengthCurve(const ActiveForceLengthParams& p) {
  const double rootEps = std::sqrt(std::numeric_limits<double>::epsilon());
  const double x0 = p.minNormActiveFiberLength, x1 = p.transitionNormFiberLength, x2 = 1.0,
               x3 = p.maxNormActiveFiberLength, s = p.shallowAscendingSlope, yLow = p.minimumValue;
  auto fail = [](const char* property, double value, const std::string& expected) {
    internal::failCurveProperty(kName, property, value, expected);
  };
  if (!(x0 >= 0.0)) fail("min_norm_active_fiber_length", x0, ">= 0");
  if (!(x1 > x0 + rootEps))
    fail("transition_norm_fiber_length", x1,
         fmt::format("> min_norm_active_fiber_length ({})", x0));
  if (!(1.0 > x1 + rootEps)) fail("transition_norm_fiber_length", x1, "< 1");
  if (!(x3 > 1.0 + rootEps)) fail("max_norm_active_fiber_length", x3, "> 1");
  if (!(yLow >= 0.0)) fail("minimum_value", yLow, ">= 0");
  if (!(s >= 0.0 && s < (1.0 - yLow) / (1.0 - x1)))
    fail("shallow_ascending_slope", s,
         fmt::format("in [0, (1 - minimum_value)/(1 - transition_norm_fiber_length)) = [0, {})",
                     (1.0 - yLow) / (1.0 - x1)));

  const double c = scaleCurviness(1.0);
  const double delta = 0.05 * x2, xs = x2 - delta;
  const double y1 = 1.0 - s * (xs - x1);
  const double x01 = 0.5 * (x0 + x1), y01 = 0.5 * y1, k01 = 1.25 * y1 / (x1 - x0);
  const double x1s = 0.5 * (x1 + xs), y1s = 0.5 * (y1 + 1.0);
  const double x23 = 0.5 * (x2 + delta + x3), y23 = 0.5, k23 = -1.0 / ((x3 - delta) - (x2 + delta));
  std::vector<QuinticBezierSegment> segments{
      calcCornerSegment(x0, yLow, 0.0, x01, y01, k01, c, kName),
      calcCornerSegment(x01, y01, k01, x1s, y1s, s, c, kName),
      calcCornerSegment(x1s, y1s, s, x2, 1.0, 0.0, c, kName),
      calcCornerSegment(x2, 1.0, 0.0, x23, y23, k23, c, kName),
      calcCornerSegment(x23, y23, k23, x3, yLow, 0.0, c, kName)};
  return SmoothSegmentedFunction(kName, std::move(segments), 0.0, 0.0);
}

}  // namespace musco
