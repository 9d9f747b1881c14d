#pragma once
// Central finite differences for the derivative tests of signal/.
#include <cmath>
#include <functional>

namespace musco::test {

/// (f(x+h) − f(x−h)) / 2h; error O(h²·f''').
inline double centralDifference(const std::function<double(double)>& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

}  // namespace musco::test
