#pragma once
// Reads a trial's fiber-length targets (docs/calibrate.md): a table (.sto/.mot) whose columns are
// muscle names and whose values are fiber lengths in metres (e.g. from ultrasound), resampled
// onto the trial's grid times by linear interpolation between the samples (no filter: the
// measurement is a length, not an envelope). Every column must name a muscle of the problem,
// the samples must cover the trial's window and be finite and positive; otherwise InputError
// naming the file and the column.
#include <string>
#include <vector>

#include "calibrate/fiber_length_residual.hpp"

namespace musco {

std::vector<FiberLengthTarget> loadFiberLengthTargets(const std::string& file,
                                                      const std::vector<std::string>& muscleNames,
                                                      const std::vector<double>& gridTimes);

}  // namespace musco
