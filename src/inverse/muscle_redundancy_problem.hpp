#pragma once
// The muscle redundancy problem with prescribed kinematics as an optimal control problem
// (problem.md §1, theory guide "Prescribed kinematics"; the MocoInverse formulation):
//   minimise  ∫ [ w_e Σ_m e_m² + Σ_a w_a x_a² + w_ζ Σ_m ζ_m² + w_act Σ_m a_m² ] dt
//   subject to
//     ȧ_m = f_act,m(e_m, a_m)                     activation dynamics (state a_m)
//     dF̃T_m/dt = ζ_m                              implicit tendon dynamics (state F̃T_m)
//     Fmax·R_m(a_m, F̃T_m, ζ_m) = 0                tendon equilibrium (compliant tendons)
//     Σ_m r_em F_T,m + Σ_a g_ea x_a = τ_net,e      force balance, every grid point
//     a_m(t0) − e_m(t0) = 0                        initial activation = initial excitation
//   bounds: a, e ∈ [min_control, max_control]; F̃T ∈ [0, 5]; ζ ∈ [−1000, 1000];
//           x_a ∈ the actuator's control limits.
// Defaults follow MocoInverse: w_e = 1, w_a = 1 (reserves_weight for reserves), w_ζ = 0.01,
// w_act = 0 (--minimize-activations). Both the force balance and the tendon equilibrium are
// enforced at every grid point, Hermite–Simpson midpoints included: the guide enforces implicit
// multibody dynamics at midpoints, and the midpoint tendon forces enter the midpoint force
// balance, so they must be physical there too (with the equilibrium at mesh points only, the
// midpoint tendon forces drifted by up to 200 N from the fiber forces on rajagopal18).
//
// With EMG (docs/emg.md; Moco's exampleEMGTracking), each channel c has a scale factor s_c, an
// NLP parameter in [s_L, s_U], and each muscle m it drives the residual
//   r_m(t) = e_m(t) − s_c EMG_c(t)            (ocp/goals/scaled_tracking_residual.hpp)
// which enters as the cost W ∫ Σ_m r_m² dt ("emg_tracking", track mode) or as the path
// constraint −b ≤ r_m ≤ b at every grid point, midpoints included ("emg band", bound mode; the
// cost too when W > 0).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/muscle_layout.hpp"
#include "inverse/emg_reference.hpp"
#include "inverse/muscle_redundancy_data.hpp"
#include "muscle/degroote_fregly_muscle.hpp"
#include "ocp/ocp_problem.hpp"

namespace musco {

/// A non-muscle actuator's control (coordinate actuators, reserves, residuals, point and torque
/// actuators); its generalized forces per unit control are in MuscleRedundancyData.
struct ActuatorControl {
  std::string name;
  double minControl = -std::numeric_limits<double>::infinity();
  double maxControl = std::numeric_limits<double>::infinity();
  double weight = 1.0;  ///< effort weight w_a
};

/// EMG on the problem's grid and how it enters (see the header comment).
struct EmgTracking {
  EmgReference reference;
  EmgMode mode = EmgMode::Track;
  double weight = 50.0;  ///< W (0: no tracking cost; only valid in bound mode)
  double band = 0.1;     ///< b
  Bounds scaleBounds{0.01, 1.0};
};

struct MuscleRedundancyOptions {
  double excitationWeight = 1.0;
  double implicitDerivativeWeight = 0.01;
  double activationWeight = 0.0;
  Bounds normTendonForceBounds{0.0, 5.0};
  Bounds implicitDerivativeBounds{-1000.0, 1000.0};
  std::optional<EmgTracking> emg;
};

class MuscleRedundancyProblem {
 public:
  /// `data` must be computed on the grid the transcription will use. Throws musco::Error on
  /// inconsistent sizes.
  MuscleRedundancyProblem(std::vector<DeGrooteFregly2016Muscle> muscles,
                          std::vector<ActuatorControl> actuators, MuscleRedundancyData data,
                          const MuscleRedundancyOptions& options = {});
  MuscleRedundancyProblem(const MuscleRedundancyProblem&) = delete;
  MuscleRedundancyProblem& operator=(const MuscleRedundancyProblem&) = delete;

  const OcpProblem& getOcp() const { return *ocp_; }
  const MuscleLayout& getLayout() const { return layout_; }
  const MuscleRedundancyData& getData() const { return data_; }
  const std::vector<DeGrooteFregly2016Muscle>& getMuscles() const { return muscles_; }
  const std::vector<ActuatorControl>& getActuators() const { return actuators_; }
  const OcpFunction& getForceBalance() const { return *forceBalance_; }
  /// The EMG the problem tracks or bounds (null without).
  const EmgTracking* getEmg() const { return emg_ ? &*emg_ : nullptr; }
  /// Channel c's scale factor in a trajectory (G × n_z; parameters are equal in every row).
  double getEmgScale(const Eigen::MatrixXd& trajectory, int channel) const {
    return trajectory(0, layout_.parameterColumn(channel));
  }

  /// The initial guess trajectory (G × n_z): controls and activations at `activationGuess`
  /// (clamped to bounds), actuators at 0, F̃T at the tendon equilibrium of that activation and
  /// the point's kinematics (ζ = 0), ζ = 0, EMG scale factors at their VariableInfo guess.
  Eigen::MatrixXd calcInitialGuess(double activationGuess = 0.5) const;

 private:
  void addEmg();

  std::vector<DeGrooteFregly2016Muscle> muscles_;
  std::vector<ActuatorControl> actuators_;
  MuscleRedundancyData data_;
  MuscleLayout layout_;
  std::optional<EmgTracking> emg_;
  std::unique_ptr<OcpProblem> ocp_;
  std::shared_ptr<const OcpFunction> forceBalance_;
};

}  // namespace musco
