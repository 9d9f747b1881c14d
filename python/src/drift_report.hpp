#pragma once
// The pieces the bindings share for a forward check (musco.verify's forward=, musco.track's and
// musco.solve's verify=): the simulation options of `track_gains` and a full-dynamics
// verification as the dict python/musco/verify.py's DriftReport reads.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "cli/solve_verification.hpp"
#include "common/error.hpp"
#include "verify/forward_simulation.hpp"

namespace musco::python {

/// Open loop, or tracking with the gains (KP, KD) of `track_gains`; InputError for a negative
/// gain (as --track-gains).
inline ForwardOptions forwardOptionsOf(const std::optional<std::pair<double, double>>& gains) {
  ForwardOptions options;
  if (!gains) return options;
  if (!(gains->first >= 0 && gains->second >= 0))
    throw InputError("track_gains: expected two non-negative numbers (KP, KD)");
  options.track = true;
  options.trackKp = gains->first;
  options.trackKd = gains->second;
  return options;
}

/// {"json", "summary", "pass", "failures"}. Call with the GIL held.
inline pybind11::dict driftReportDict(const cli::SolutionVerification& v) {
  pybind11::dict d;
  d["json"] = v.json;
  d["summary"] = v.summary;
  d["pass"] = v.verdict.pass;
  d["failures"] = v.verdict.failures;
  return d;
}

}  // namespace musco::python
