#pragma once
// The verdict on a forward simulation whose reference is the solution itself (a `musco solve`
// solution integrated from its own initial state with its own controls): the solution passes
// when the simulation reaches the end and every compared state stays within `tolerance` of the
// solution at every grid time, max_k |y_s(t_k) − y_sol,s(t_k)| ≤ tolerance (rad or m for values,
// rad/s or m/s for speeds). A converged solution drifts by its transcription error amplified
// by the dynamics' sensitivity; changed controls drift by their effect (README, `musco verify`: the
// figures measured on the bundled examples).
#include <string>
#include <vector>

#include "verify/forward_simulation.hpp"
#include "verify/verify_export.hpp"

namespace musco {

struct DriftVerdict {
  double tolerance = 0;
  bool pass = false;
  std::vector<std::string> failures;  ///< one line per failed state (or the failed integration)
};

MUSCO_VERIFY_API DriftVerdict judgeDrift(const ForwardReport& report, double tolerance);

/// {"pass", "failures", "problem", "solution", "drift_tolerance", "forward": toJson(report)}.
MUSCO_VERIFY_API std::string toJson(const DriftVerdict& verdict, const ForwardReport& report,
                                    const std::string& problemFile, const std::string& solutionFile,
                                    int indent = 2);

}  // namespace musco
