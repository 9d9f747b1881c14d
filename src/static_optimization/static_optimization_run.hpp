#pragma once
// One static-optimization run as `musco static-optimization` and Python's
// musco.static_optimization take it: the options checked (messages name the command-line
// option), the kinematics of a coordinates table for a loaded model, its external loads, the
// rows of the window [t0, t1] every `stepInterval`-th, and solveStaticOptimization over them
// (static_optimization.hpp). Model edits (welds, reserves, actuators) are the caller's.
#include <optional>
#include <string>

#include "io/model_spec.hpp"
#include "io/table.hpp"
#include "static_optimization/static_optimization.hpp"

namespace musco {

struct StaticOptimizationRunOptions {
  std::string externalLoads;     ///< ExternalLoads .xml, or empty
  std::string solver = "exact";  ///< "exact" or "opensim-ipopt"
  double filter = -1.0;          ///< low-pass cut-off of the whole table (Hz), -1: none
  double exponent = 2.0, convergenceTolerance = 1e-4;
  std::optional<double> t0, t1;   ///< default: the table's first and last row
  std::optional<double> maxTime;  ///< wall-clock limit (s), checked before each frame
  int stepInterval = 1, threads = 0, maxIterations = 100;
  bool physiology = true, allowExtraColumns = false;
};

/// InputError naming the option (`--exponent 1: expected a number > 1`) on a value out of range.
void checkStaticOptimizationRunOptions(const StaticOptimizationRunOptions& o);

/// Checks the options, prepares the solver heap, and solves every selected row.
StaticOptimizationResult runStaticOptimization(const ModelSpec& spec, const Table& coordinates,
                                               const StaticOptimizationRunOptions& o);

}  // namespace musco
