#pragma once
// internal to the Millard curve builders (millard_*.cpp): the two input errors they share,
//   "<Curve>: <property> = <value> must be <expected>"  (a property out of its range), and
//   "<Curve>: <a>, <b> and <c> must be all set or all empty (<n> of 3 set)"  (OpenSim's optional
//   shape properties of a curve, which are given all together or not at all).
#include <fmt/format.h>

#include <string>

#include "common/error.hpp"

namespace musco::internal {

[[noreturn]] inline void failCurveProperty(const char* curve, const char* property, double value,
                                           const std::string& expected) {
  throw Error(fmt::format("{}: {} = {} must be {}", curve, property, value, expected));
}

/// `numSet` of the three optional properties `names` ("a, b and c") of `curve` are set.
inline void checkAllOrNoneSet(const char* curve, const char* names, int numSet) {
  if (numSet != 0 && numSet != 3)
    throw Error(
        fmt::format("{}: {} must be all set or all empty ({} of 3 set)", curve, names, numSet));
}

}  // namespace musco::internal
