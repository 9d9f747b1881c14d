#include "io/osim_upgrade_precision.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace musco::internal {

double roundAsOpenSimUpgrade(double x) {
  if (!std::isfinite(x)) return x;
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);  // std::ostream's default: precision 6, %g
  return std::strtod(text, nullptr);
}

}  // namespace musco::internal
