#pragma once
// The synthetic calibration case of issue 17 (docs/calibrate.md "Synthetic recovery"): on
// gait10dof18musc, six right-leg muscles get altered optimal fiber lengths (±15 %) and tendon
// slack lengths (±2 % on long tendons, where ±15 % makes the tendon longer than the path or
// needs hundreds of N·m of reserves; ±10–15 % on vasti_r and glut_max_r). `musco inverse` on
// the altered model gives the "measured" excitations of two trials (two halves of the gait
// cycle); the calibration then starts from the unaltered model and tracks them as EMG.
// Reserves sit on the pelvis, the lumbar joint and the left leg only, so the right leg's
// moments are the muscles' alone (with right-leg reserves the estimates trade parameters
// against reserve effort). Built once per process.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "calibrate/calibration_problem.hpp"
#include "calibrate/calibration_solve.hpp"
#include "calibrate/parameter_identifiability.hpp"
#include "inverse/inverse_pipeline.hpp"

namespace musco::test {

struct SyntheticGait {
  std::string folder, nominalModel, alteredModel, actuators;
  struct Trial {
    std::string name, emg, fiberLengths;
    double t0, t1;
  };
  std::vector<Trial> trials;
  /// The true scale factors (λo, λs) of the altered muscles; every other muscle has (1, 1).
  std::map<std::string, std::pair<double, double>> truth;
  /// The right leg's nine muscles, the ones calibrated.
  std::vector<std::string> calibrated;
  static constexpr int kIntervals = 21;  ///< per trial

  /// The inverse options of trial i on `model` (with its EMG when `withEmg`).
  InverseOptions trialOptions(int i, const std::string& model, bool withEmg) const;
};

/// Writes the altered model, the actuators and the EMG of both trials (once).
const SyntheticGait& syntheticGait();

/// The calibration spec of the synthetic case (λo and λs of `calibrated`).
CalibrationSpec syntheticSpec();

/// The synthetic case calibrated from `model` (the nominal or the altered one), two phases.
struct SyntheticCalibration {
  std::vector<std::unique_ptr<InverseCase>> cases;
  std::unique_ptr<CalibrationProblem> problem;
  CalibrationSolution solution;
  std::vector<ParameterIdentifiability> identifiability;
};
/// `phases`: 2 (calibration_solve.hpp's default), 1 (θ free from the cold guess) or 0 (θ held
/// at its nominal value: the trials' own inverse problems side by side).
/// `fiberLengths`: with the trials' fiber-length targets (bifemsh_r's, from the truth).
SyntheticCalibration calibrateSynthetic(const std::string& model, int phases = 2,
                                        bool fiberLengths = false);

}  // namespace musco::test
