#pragma once
// A `musco calibrate` manifest (docs/calibrate.md): the trials of one subject, each a `musco
// inverse` problem, and what to estimate.
//
//   setup = "gait10dof18musc_inverse.toml"   # optional: a musco inverse setup file, all trials
//   tendon = "implicit"                      # any other top-level key: an inverse option of
//   mesh-interval = 0.02                     #   every trial (wins over the setup file)
//   [calibrate]
//   muscles = ["soleus_r", "gasmed_r"]       # required
//   parameters = ["optimal_fiber_length", "tendon_slack_length"]   # and/or "tendon_stiffness"
//   optimal-fiber-length-bounds = [0.7, 1.3] # scale factors of the nominal value
//   tendon-slack-length-bounds = [0.8, 1.2]
//   tendon-stiffness-bounds = [0.5, 2.0]
//   regularization = 0.01                    # w_θ (calibrate/calibration_problem.hpp)
//   fiber-length-weight = 1000               # W_L of the trials' fiber-length targets
//   [[trial]]
//   name = "walk1"                           # required, unique: names its solution file
//   setup = "walk1.toml"                     # optional: this trial's own setup file
//   t0 = 0.62                                # required, with t1: the trial's window
//   t1 = 1.22
//   fiber-lengths = "walk1_us.sto"           # optional: fiber-length targets (m), columns named
//                                            #   by muscle (calibrate/fiber_length_targets.hpp)
//   emg = "walk1_emg.sto"                    # any other key: an inverse option of this trial
//
// Relative paths are relative to the file that holds them. The mesh: every trial's window is
// cut into the same number of intervals N = ceil(max window / mesh-interval), so the trials
// share one normalised grid (each trial's interval is then at most mesh-interval).
#include <string>
#include <vector>

#include "calibrate/calibration_problem.hpp"
#include "inverse/inverse_options.hpp"

namespace musco::cli {

struct CalibrationTrialOptions {
  std::string name;
  InverseOptions inverse;
  std::string fiberLengths;  ///< empty: none
};

struct CalibrationManifest {
  std::string file;
  std::vector<CalibrationTrialOptions> trials;
  CalibrationSpec spec;
};

/// Throws InputError "file:line: …" for invalid TOML, an unknown key, a missing or duplicate
/// trial name, a trial without t0 and t1, an invalid inverse option (naming the trial) and a
/// bad [calibrate] value.
CalibrationManifest readCalibrationManifest(const std::string& path);

}  // namespace musco::cli
