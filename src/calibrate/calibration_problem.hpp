#pragma once
// Muscle-parameter calibration across trials (issue 17; docs/calibrate.md): the inverse
// problems of several trials of one subject in one OCP that shares per-muscle parameters
//   θ_m = (λo_m, λs_m, kT_m):  lopt = λo lopt₀,  lTs = λs lTs₀,  kT the tendon stiffness,
//   minimise  Σ_i J_i(z_i; θ) + w_θ Σ_m [ (λo_m − 1)² + (λs_m − 1)² + ((kT_m − kT₀,m)/kT₀,m)² ]
//   subject to every trial's own constraints, its tendon equilibrium with θ
//   (calibrated_tendon_equilibrium.hpp), and θ within bounds,
// where J_i is trial i's inverse objective (effort, reserves, ζ term, EMG tracking when it has
// EMG), plus, for a trial with fiber-length targets, W_L ∫ Σ_m ((lM_m − L_m)/lopt₀,m)² dt
// (fiber_length_residual.hpp). The trials sit side by side in one grid-point vector on a normalised
// grid τ ∈ [0, 1] with the same number of mesh intervals N (trial_function.hpp): each trial's mesh
// is its own window cut into N equal intervals, so its functions and precomputed kinematics are
// used unchanged. A sum term only couples trials through θ, so the KKT matrix stays banded in τ.
// Only the terms of θ that are estimated appear; a parameter not estimated stays nominal.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "calibrate/calibrated_tendon_equilibrium.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "ocp/ocp_problem.hpp"

namespace musco {

enum class MuscleParameter { OptimalFiberLength = 0, TendonSlackLength = 1, TendonStiffness = 2 };
constexpr int kNumMuscleParameters = 3;
/// "optimal_fiber_length", "tendon_slack_length", "tendon_stiffness".
const char* toString(MuscleParameter parameter);

struct CalibrationSpec {
  std::vector<std::string> muscles;  ///< names, each a muscle of every trial's problem
  bool estimate[kNumMuscleParameters] = {true, true, false};
  Bounds optimalFiberLengthScale{0.7, 1.3};  ///< λo
  Bounds tendonSlackLengthScale{0.8, 1.2};   ///< λs
  Bounds tendonStiffnessScale{0.5, 2.0};     ///< kT / kT₀
  double regularization = 0.01;              ///< w_θ
  double fiberLengthWeight = 1000;           ///< W_L of fiber-length targets

  /// The same estimates with every bound closed at the nominal value (phase 1 of
  /// calibration_solve.hpp).
  CalibrationSpec withParametersFixed() const {
    CalibrationSpec fixed = *this;
    fixed.optimalFiberLengthScale = fixed.tendonSlackLengthScale = fixed.tendonStiffnessScale =
        Bounds::fixed(1.0);
    return fixed;
  }
};

/// One trial: its inverse case (not owned) and, optionally, its fiber-length targets' table.
struct CalibrationTrial {
  std::string name;
  const InverseCase* inverseCase = nullptr;
  std::string fiberLengths;  ///< fiber_length_targets.hpp; empty: none
};

/// One estimated parameter: which muscle, which property, its column in Z.
struct CalibrationParameter {
  std::string muscle;
  int muscleIndex = 0;  ///< in the trials' muscle lists (the same in every trial)
  MuscleParameter kind = MuscleParameter::OptimalFiberLength;
  double nominal = 1.0;  ///< λ = 1; kT₀ for the stiffness
  int column = 0;
};

class CalibrationProblem {
 public:
  /// The trials must share the model's muscles (same names, same order) and have the same
  /// number of grid points; throws InputError naming the first trial and muscle that do not.
  CalibrationProblem(std::vector<CalibrationTrial> trials, const CalibrationSpec& spec);
  CalibrationProblem(const CalibrationProblem&) = delete;
  CalibrationProblem& operator=(const CalibrationProblem&) = delete;

  const OcpProblem& getOcp() const { return *ocp_; }
  int numTrials() const { return static_cast<int>(trials_.size()); }
  const InverseCase& getTrial(int i) const { return *trials_[i].inverseCase; }
  const std::string& getTrialName(int i) const { return trials_[i].name; }
  const std::vector<CalibrationParameter>& getParameters() const { return parameters_; }
  /// The muscles (indices) with fiber-length targets in trial i.
  const std::vector<int>& getFiberLengthMuscles(int trial) const {
    return fiberLengthMuscles_[trial];
  }
  /// Trial i's z index → Z index.
  const std::vector<int>& getColumns(int trial) const { return columns_[trial]; }

  /// Every trial's own initial guess side by side (its `initial-guess`: bounds or
  /// static-optimization), θ nominal.
  Eigen::MatrixXd calcInitialGuess() const;
  /// Trial i's trajectory (G × n_z,i) out of a calibration trajectory (G × n_Z).
  Eigen::MatrixXd extractTrial(const Eigen::MatrixXd& trajectory, int trial) const;
  /// The estimate of each parameter (getParameters() order).
  std::vector<double> extractParameters(const Eigen::MatrixXd& trajectory) const;

 private:
  std::vector<CalibrationTrial> trials_;
  std::vector<std::vector<int>> columns_;
  std::vector<std::vector<int>> fiberLengthMuscles_;
  std::vector<CalibrationParameter> parameters_;
  std::unique_ptr<OcpProblem> ocp_;
};

}  // namespace musco
