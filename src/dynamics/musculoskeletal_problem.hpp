#pragma once
// The variables and dynamics of a musculoskeletal model in the full-dynamics path, shared by
// `musco solve` and tracking problems (problem.md §2; Moco's MocoProblem on a model):
//   z = [ states:    q_0, u_0, q_1, u_1, …  (independent coordinates, interleaved as Moco)
//                    a_m (muscles with activation dynamics), F̃T_m (compliant tendons)
//       | controls:  x_a (CoordinateActuators), e_m (every muscle's excitation)
//       | algebraic: υ_i (implicit mode's accelerations), ζ_m = dF̃T_m/dt (compliant tendons)
//       | parameters the problem adds later ]
// Explicit mode: q̇ = u, u̇ = M_r⁻¹(Q − C_Iᵀτ_ID) (dynamics/multibody_explicit_dynamics.hpp);
// implicit: q̇ = u, u̇ = υ with the residual M_r υ + C_Iᵀτ_ID − Q = 0 at every grid point
// (dynamics/multibody_implicit_residual.hpp). Q holds the actuators' and muscles' forces
// (dynamics/muscle_forces.hpp); the muscles add ȧ = f_act(e, a), dF̃T/dt = ζ
// (dynamics/muscle_dynamics_function.hpp) and the tendon equilibrium at (q, u) as a path
// constraint at every grid point (dynamics/muscle_equilibrium_function.hpp).
// Default bounds are Moco's: values within the coordinate's range, speeds ±50, actuator controls
// [min_control, max_control], activations and excitations within the muscle's control bounds,
// F̃T ∈ [0, 5], ζ and υ ∈ ±1000. Names are Moco's (/jointset/<joint>/<coord>/value, …).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "dynamics/body_mass_parameters.hpp"
#include "dynamics/multibody_evaluator.hpp"
#include "dynamics/muscle_layout.hpp"
#include "io/model_spec.hpp"
#include "muscle/degroote_fregly_muscle.hpp"
#include "ocp/ocp_problem.hpp"

namespace musco {

class SimbodyModel;
class MuscleGeometry;
class AppliedLoads;

struct MusculoskeletalModel {
  const ModelSpec* spec = nullptr;
  const SimbodyModel* model = nullptr;
  std::vector<int> coordinates;  ///< ModelSpec indices of the independent coordinates
  std::vector<int> actuators;    ///< ModelSpec indices of the CoordinateActuators (controls)
  std::vector<DeGrooteFregly2016Muscle> muscles;
  std::vector<int> muscleIndices;            ///< per muscle: its ModelSpec (= geometry) index
  const MuscleGeometry* geometry = nullptr;  ///< needed with muscles
  const AppliedLoads* loads = nullptr;       ///< external loads; null: none
};

/// The problem's variables in z order, with their default bounds (edit them before addTo).
struct MusculoskeletalVariables {
  std::vector<VariableInfo> states, controls, algebraic;
  VariableInfo* find(const std::string& name);
};

class MusculoskeletalProblem {
 public:
  /// The model (and everything it points to) must outlive this and the OcpProblem.
  MusculoskeletalProblem(MusculoskeletalModel model, bool implicit);

  const MusculoskeletalModel& model() const { return model_; }
  bool isImplicit() const { return implicit_; }
  int numCoordinates() const { return static_cast<int>(model_.coordinates.size()); }
  MusculoskeletalVariables defaultVariables() const;
  /// Adds `variables` (as from defaultVariables, bounds edited) to an `ocp` without states,
  /// controls or algebraic variables. Throws Error when the sizes do not match.
  void addVariables(OcpProblem& ocp, const MusculoskeletalVariables& variables) const;

  /// What a problem adds to the multibody functions beyond the model's forces.
  struct Extras {
    std::vector<BodyMassParameter> masses;  ///< body masses that are parameters
    std::vector<PointOnLine> constraints;   ///< holonomic constraints (implicit mode only)
    std::vector<int> multipliers;           ///< their λ columns, one per constraint row
    /// The multibody functions' Hessian terms (hessian = "exact" or "exact-analytic").
    DifferencedCurvature curvature = DifferencedCurvature::Differenced;
  };
  /// After addVariables and every other variable of the problem (multipliers, parameters, a
  /// free final time: the functions are built for the final size of z): the dynamics and the
  /// path constraints (implicit residual, tendon equilibrium). Throws Error for constraints in
  /// explicit mode.
  void addDynamics(OcpProblem& ocp, const Extras& extras) const;
  void addDynamics(OcpProblem& ocp) const;
  /// An evaluator of the model at `ocp`'s point variables (muscles, masses and, if
  /// `withConstraints`, the constraints of `extras` set), e.g. for constraint functions.
  MultibodyEvaluator makeEvaluator(const OcpProblem& ocp, const Extras& extras,
                                   bool withConstraints) const;

  // Columns in z (valid for a problem built by addTo).
  int qColumn(int i) const { return 2 * i; }
  int uColumn(int i) const { return 2 * i + 1; }
  /// Implicit mode: υ_i's column (the first algebraic variables).
  int accelerationColumn(const OcpProblem& ocp, int i) const {
    return ocp.offsetOf(VariableKind::Algebraic) + i;
  }
  /// Muscle m's activation (state; its excitation when a = e), F̃T, excitation and ζ columns.
  const MuscleColumns& muscleColumns(int m) const { return layout_.muscles[m]; }
  int actuatorColumn(int a) const { return layout_.actuatorColumns[a]; }

 private:
  MusculoskeletalModel model_;
  bool implicit_;
  MuscleLayout layout_;
  Eigen::VectorXd locked_;
};

}  // namespace musco
