#pragma once
// Ipopt's convergence history (nlp/solve_result.hpp: one record per iteration, the starting
// point as iteration 0) as two report figures, side by side (section "convergence"):
//   - the objective f(x_k) against the iteration k (the problem's units);
//   - log10 of the primal infeasibility (the largest constraint violation; N·m, N or the
//     constraint's own units), of the dual infeasibility and of the barrier parameter μ,
// so a reader sees whether Ipopt converged steadily, stalled or went through restoration. Only
// `musco inverse --report` has it: a solution file does not record the history.
#include <vector>

#include "nlp/solve_result.hpp"
#include "report/solution_figures.hpp"

namespace musco {

/// Empty when the history is.
std::vector<ReportFigure> makeConvergenceFigures(const std::vector<IterationRecord>& history);

}  // namespace musco
