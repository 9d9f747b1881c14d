#pragma once
// The ForwardProblem (forward_problem.hpp) of a `musco solve` solution: the model the problem
// file names, edited as it says (solve/solve_model.hpp), and the solution's states and controls
// as verify/solution_forward_problem.hpp reads them.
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
