#pragma once
// The forward problem of a `musco track` solution (`musco track --verify`, Python's
// musco.track(verify=True)): the track case's model, loads and muscles driven by the solution's
// controls from its initial state (verify/solution_forward_problem.hpp).
#include <string>

#include "io/table.hpp"
#include "track/track_case.hpp"
#include "verify/forward_problem.hpp"

namespace musco::cli {

/// InputError naming `solutionFile` when the table lacks a state or control of the case, holds a
/// non-finite value, or is on another grid.
ForwardProblem makeTrackForwardProblem(const TrackCase& c, const Table& solution,
                                       const std::string& solutionFile);

/// The label the verification report gives the problem: "musco track (<model>)".
std::string trackProblemLabel(const TrackCase& c);

}  // namespace musco::cli
