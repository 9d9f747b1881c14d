#include "nlp/solve_result.hpp"

namespace musco {

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::Success:
      return "success";
    case SolveStatus::AcceptableLevel:
      return "solved to acceptable level";
    case SolveStatus::MaximumIterations:
      return "maximum iterations exceeded";
    case SolveStatus::Infeasible:
      return "infeasible problem";
    case SolveStatus::RestorationFailed:
      return "restoration failed";
    case SolveStatus::SearchDirectionTooSmall:
      return "search direction too small";
    case SolveStatus::Diverging:
      return "diverging iterates";
    case SolveStatus::NumericalFailure:
      return "numerical failure";
    case SolveStatus::InvalidProblem:
      return "invalid problem";
    case SolveStatus::UserStop:
      return "stopped by user";
    case SolveStatus::MaximumTime:
      return "wall-clock time limit reached";
    case SolveStatus::InternalError:
      return "internal error";
  }
  return "?";
}

}  // namespace musco
