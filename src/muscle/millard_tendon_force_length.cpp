#include "muscle/millard_tendon_force_length.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "muscle/millard_curve_errors.hpp"

namespace musco {

namespace {
constexpr const char* kName = "TendonForceLengthCurve";

[[noreturn]] void fail(const char* property, double value, const std::string& expected) {
  internal::failCurveProperty(kName, property, value, expected);
}
}  // namespace

SmoothSegmentedFunction makeTendonForceLengthCurve(const TendonForceLengthParams& p) {
  const int nSet = int(p.stiffnessAtOneNormForce.has_value()) +
                   int(p.normForceAtToeEnd.has_value()) + int(p.curviness.has_value());
  internal::checkAllOrNoneSet(
      kName, "stiffness_at_one_norm_force, norm_force_at_toe_end and curviness", nSet);
  const double e = p.strainAtOneNormForce;
  if (!(e > 0.0)) fail("strain_at_one_norm_force", e, "> 0");
  const double k = nSet == 3 ? *p.stiffnessAtOneNormForce : 1.375 / e;
  const double fToe = nSet == 3 ? *p.normForceAtToeEnd : 2.0 / 3.0;
  const double kappa = nSet == 3 ? *p.curviness : 0.5;
  const double significantReal = std::pow(std::numeric_limits<double>::epsilon(), 0.875);
  if (!(k > 1.0 / e && k > 1000.0 * significantReal))
    fail("stiffness_at_one_norm_force", k,
         fmt::format("> 1/strain_at_one_norm_force = {}", 1.0 / e));
  if (!(fToe > 1000.0 * significantReal && fToe < 1.0))
    fail("norm_force_at_toe_end", fToe, "in (0, 1)");
  if (!(kappa >= 0.0 && kappa <= 1.0)) fail("curviness", kappa, "in [0, 1]");

  const double c = scaleCurviness(kappa);
  const double xIso = 1.0 + e;
  const double xToe = xIso + (fToe - 1.0) / k;
  const double xFoot = 1.0 + (xToe - 1.0) / 10.0;
  const double yMid = fToe / 2.0, xMid = xIso + (yMid - 1.0) / k;
  const double kMid = yMid / (xMid - xFoot);
  const double xC = 0.5 * (xFoot + xMid), yC = kMid * (xC - xFoot);
  std::vector<QuinticBezierSegment> segments{
      calcCornerSegment(1.0, 0.0, 0.0, xC, yC, kMid, c, kName),
      calcCornerSegment(xC, yC, kMid, xToe, fToe, k, c, kName)};
  return SmoothSegmentedFunction(kName, std::move(segments), 0.0, k);
}

}  // namespace musco
