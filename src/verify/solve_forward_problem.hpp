#pragma once
// The ForwardProblem (forward_problem.hpp) of a `musco solve` solution: the model the problem
// file names, edited as it says (solve/solve_model.hpp), its independent coordinates integrated
// from the solution's first row, driven by the solution's /forceset/<actuator> controls
// interpolated as the problem's transcription implies; the reference is the solution's own
// /jointset/<joint>/<coord>/value and /speed states (exact at the grid times; between them q
// is the Hermite interpolant of value and speed, u the control interpolant), so the drift of
// every state, values and speeds, is measured against the solution's trajectory. Locked
// coordinates hold their default values, as in the solve.
//
// Muscles (DeGrooteFregly2016, as the solve converts them): /forceset/<m> drives each by its
// excitation; /forceset/<m>/activation (with activation dynamics) and
// /forceset/<m>/normalized_tendon_force (compliant tendons, solved in implicit mode, integrated
// here with the explicit tendon dynamics as the inverse verification does) are the initial
// muscle states from the first row and are compared with the solution at every grid time.
#include <memory>
#include <string>

#include "verify/forward_problem.hpp"
#include "verify/verify_export.hpp"

namespace musco {

struct SolveModel;
struct Table;

/// Owns the model the problem points into.
struct MUSCO_VERIFY_API SolveForwardCase {
  SolveForwardCase();
  ~SolveForwardCase();
  std::string problemFile, solutionFile;
  std::unique_ptr<SolveModel> model;
  ForwardProblem problem;
};

/// Throws InputError naming the problem file (as `musco solve` does) or the solution file and
/// its column: a state or control of the model missing from the table, a column that is none
/// (implicit mode's /accel derivatives excepted), a grid of another transcription or mesh, or a
/// non-finite value.
MUSCO_VERIFY_API std::unique_ptr<SolveForwardCase> makeSolveForwardCase(
    const std::string& problemFile, const std::string& solutionFile, const Table& solution);

}  // namespace musco
