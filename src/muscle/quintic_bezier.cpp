#include "muscle/quintic_bezier.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace musco {

double calcBezierValue(double u, const BezierPolygon& p) {
  const double v = 1.0 - u;
  const double u2 = u * u, v2 = v * v;
  return v2 * v2 * v * p[0] + 5.0 * u * v2 * v2 * p[1] + 10.0 * u2 * v2 * v * p[2] +
         10.0 * u2 * u * v2 * p[3] + 5.0 * u2 * u2 * v * p[4] + u2 * u2 * u * p[5];
}

double calcBezierDerivativeU(double u, const BezierPolygon& p, int order) {
  const double v = 1.0 - u;
  if (order == 1) {
    const double d0 = p[1] - p[0], d1 = p[2] - p[1], d2 = p[3] - p[2], d3 = p[4] - p[3],
                 d4 = p[5] - p[4];
    return 5.0 * (v * v * v * v * d0 + 4.0 * u * v * v * v * d1 + 6.0 * u * u * v * v * d2 +
                  4.0 * u * u * u * v * d3 + u * u * u * u * d4);
  }
  if (order == 2) {
    const double s0 = p[2] - 2.0 * p[1] + p[0], s1 = p[3] - 2.0 * p[2] + p[1],
                 s2 = p[4] - 2.0 * p[3] + p[2], s3 = p[5] - 2.0 * p[4] + p[3];
    return 20.0 * (v * v * v * s0 + 3.0 * u * v * v * s1 + 3.0 * u * u * v * s2 + u * u * u * s3);
  }
  throw Error(fmt::format("calcBezierDerivativeU: order {} not supported (1 or 2)", order));
}

QuinticBezierSegment calcCornerSegment(double x0, double y0, double k0, double x1, double y1,
                                       double k1, double c, const char* curveName) {
  if (!(c >= 0.0 && c <= 1.0))
    throw Error(fmt::format("{}: scaled curviness {} must be in [0, 1]", curveName, c));
  const double rootEps = std::sqrt(std::numeric_limits<double>::epsilon());
  const double xC =
      std::abs(k0 - k1) > rootEps ? (y1 - y0 - x1 * k1 + x0 * k0) / (k0 - k1) : 0.5 * (x0 + x1);
  const double yC = (xC - x1) * k1 + y1;
  const double a = (xC - x0) * (xC - x0) + (yC - y0) * (yC - y0);
  const double b = (xC - x1) * (xC - x1) + (yC - y1) * (yC - y1);
  const double d = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
  if (!(d > a && d > b))
    throw Error(fmt::format(
        "{}: the corner from ({}, {}, slope {}) to ({}, {}, slope {}) would be S-shaped, not "
        "C-shaped",
        curveName, x0, y0, k0, x1, y1, k1));
  const double ax = x0 + c * (xC - x0), ay = y0 + c * (yC - y0);
  const double bx = x1 + c * (xC - x1), by = y1 + c * (yC - y1);
  return {{x0, ax, ax, bx, bx, x1}, {y0, ay, ay, by, by, y1}};
}

}  // namespace musco
