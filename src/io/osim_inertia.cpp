#include "io/osim_inertia.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace musco {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// SimTK::SignificantReal = ε^(7/8).
const double kSignificantReal = std::pow(kEps, 7.0 / 8.0);

std::string list(const std::array<double, 6>& I) {
  return fmt::format("{:g} {:g} {:g} {:g} {:g} {:g}", I[0], I[1], I[2], I[3], I[4], I[5]);
}

}  // namespace

bool isValidInertia(const std::array<double, 6>& I) {
  const double xx = I[0], yy = I[1], zz = I[2], xy = I[3], xz = I[4], yz = I[5];
  if (!(xx >= -kSignificantReal && yy >= -kSignificantReal && zz >= -kSignificantReal))
    return false;
  const double slop = std::max(xx + yy + zz, 1.0) * std::sqrt(kEps);
  if (!(xx + yy + slop >= zz && xx + zz + slop >= yy && yy + zz + slop >= xx)) return false;
  return xx + slop >= std::abs(2 * yz) && yy + slop >= std::abs(2 * xz) &&
         zz + slop >= std::abs(2 * xy);
}

OpenSimInertia calcOpenSimInertia(double mass, const std::array<double, 6>& fileInertia) {
  for (double v : fileInertia)
    if (!std::isfinite(v))
      throw std::invalid_argument("inertia must be finite numbers, got " + list(fileInertia));
  if (!std::isfinite(mass)) throw std::invalid_argument("mass must be a finite number");
  OpenSimInertia out;
  out.inertia = fileInertia;
  const bool nonzero =
      std::any_of(fileInertia.begin(), fileInertia.end(), [](double v) { return v != 0; });
  if (std::abs(mass) <= kEps) {
    out.inertia.fill(0.0);
    if (nonzero)
      out.replacement =
          "massless with inertia " + list(fileInertia) + ": inertia set to zero, as OpenSim does";
    return out;
  }
  if (isValidInertia(fileInertia)) return out;
  const double d = std::sqrt(fileInertia[0] * fileInertia[0] + fileInertia[1] * fileInertia[1] +
                             fileInertia[2] * fileInertia[2]) /
                   std::sqrt(3.0);
  out.inertia = {d, d, d, 0.0, 0.0, 0.0};
  out.replacement = "invalid inertia " + list(fileInertia) +
                    " (not a physical inertia matrix): replaced, as OpenSim does, by the sphere "
                    "Ixx = Iyy = Izz = " +
                    fmt::format("{:.17g}", d) + " kg m^2, products 0";
  return out;
}

}  // namespace musco
