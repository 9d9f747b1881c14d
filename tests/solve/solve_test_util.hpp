#pragma once
// Problem files for the `musco solve` tests: the pendulum swing-up of examples/ and variants,
// written into a test's temporary folder with the model's absolute path.
#include <string>

#include "../cli/run_musco.hpp"

namespace musco::test {

inline std::string pendulumModel() { return sourcePath("models/pendulum/single_pendulum.osim"); }

/// The swing-up: θ from 0 to π, at rest at both ends, in `time` (a TOML value), least effort.
/// `extra` is appended (more tables or goals).
inline std::string swingUpProblem(const std::string& time = "final = 2",
                                  const std::string& goals =
                                      "[goals.effort]\n"
                                      "type = \"control-effort\"\n",
                                  const std::string& extra = "") {
  return "[model]\nfile = \"" + pendulumModel() +
         "\"\n\n[transcription]\nscheme = \"hermite-simpson\"\nnum-intervals = 30\n\n"
         "[time]\ninitial = 0\n" +
         time +
         "\n\n[bounds]\n"
         "\"/jointset/pin/theta/value\" = { bounds = [-10, 10], initial = 0, final = "
         "3.141592653589793 }\n"
         "\"/jointset/pin/theta/speed\" = { bounds = [-50, 50], initial = 0, final = 0 }\n"
         "\"/forceset/tau\" = { bounds = [-1, 1] }\n\n" +
         goals +
         "\n[solver]\ntolerance = 1e-6\nconstraint-tolerance = 1e-8\nhessian = \"exact\"\n" + extra;
}

}  // namespace musco::test
