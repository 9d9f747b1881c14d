#pragma once
// An optimal control problem in the form the transcriptions discretise (theory guide,
// "Optimal control problem", with prescribed kinematics and a fixed time window):
//   minimise    Σ_j w_j ∫_{t0}^{tf} L_j(z(t); t) dt + Σ_e w_e E_e(z(t0), z(tf))   cost terms
//   over z(t) and the parameters p (in z, constant), t_f free when setFreeFinalTime
//   subject to  ẋ = f(z; t)                                                  dynamics (n_x rows)
//               g_L ≤ g_c(z; t) ≤ g_U     at every mesh point (and at midpoints when asked)
//               V_L ≤ V_e(z(t0), z(tf)) ≤ V_U                                endpoint constraints
//               z ∈ [z_L, z_U]; z(t0) ∈ [z_0L, z_0U]; z(tf) ∈ [z_fL, z_fU]   (VariableInfo)
// with z = [x (states) | u (controls) | v (algebraic)]. An implicit-derivative state x_j with
// derivative variable ζ_j (algebraic) has f_j = ζ_j, and its residual is a path constraint
// (guide: 0 = f_im(t_i, y_i, ζ_i, …) at i = 0..n).
//
// Built once, then immutable: the transcription reads it, the functions are shared and const.
// Functions that precompute per grid index (kinematics) must have been built on the grid the
// transcription will use; setGridTimes() records it so the transcription can check.
#include <memory>
#include <string>
#include <vector>

#include "ocp/ocp_function.hpp"
#include "ocp/variable.hpp"

namespace musco {

struct PathConstraint {
  std::shared_ptr<const OcpFunction> function;
  std::vector<double> lower, upper;  // numOutputs() each
  bool atMidpoints = false;          // Hermite–Simpson: also enforce at interval midpoints
};

struct CostTerm {
  std::shared_ptr<const OcpFunction> integrand;  // scalar L(z; t), or E(z_0, z_N) when endpoint
  double weight = 1.0;
  /// An endpoint cost (Moco's goals that read the initial and final values): inputs
  /// [z_0 | z_N], evaluated once, not integrated, never time-scaled.
  bool endpoint = false;
};

/// The Hermite–Simpson velocity correction of kinematically constrained problems (theory guide:
/// q̄_i = hermite_i(q, u) + G(q̄_i)ᵀ γ̄_i): at every interval midpoint, output j of `function`
/// (evaluated at z̄_i) is added to the Hermite interpolation of state `states[j]`, i.e.
/// subtracted from that state's Hermite defect row. Unused by trapezoidal transcriptions.
struct MidpointCorrection {
  std::shared_ptr<const OcpFunction> function;
  std::vector<int> states;
};

struct EndpointConstraint {
  std::shared_ptr<const OcpFunction> function;  // V(z_0, z_N), inputs [z_0 | z_N]
  std::vector<double> lower, upper;
};

class OcpProblem {
 public:
  OcpProblem(double initialTime, double finalTime);

  /// Each returns the component's index within its kind.
  int addState(VariableInfo info);
  int addControl(VariableInfo info);
  int addAlgebraic(VariableInfo info);
  /// A time-invariant variable (no initial/final bounds).
  int addParameter(VariableInfo info);
  /// Makes t_f a variable in `finalTime` (the parameter "final_time", guess: the constructor's
  /// t_f, which also sets the mesh). The transcription then scales the dynamics and the cost
  /// integrands by (t_f − t_0)/(t_f,guess − t_0) (ocp/time_scaled_function.hpp), so no function
  /// may depend on time itself (OcpFunction::dependsOnTime). Returns the parameter's index.
  int setFreeFinalTime(Bounds finalTime);
  bool hasFreeFinalTime() const { return finalTimeParameter_ >= 0; }
  /// Index of "final_time" among the parameters, −1 when t_f is fixed.
  int getFinalTimeParameter() const { return finalTimeParameter_; }

  /// f: n_z inputs, n_x outputs (row j = ẋ_j). Required when n_x > 0.
  void setDynamics(std::shared_ptr<const OcpFunction> dynamics);
  void addPathConstraint(std::shared_ptr<const OcpFunction> g, std::vector<double> lower,
                         std::vector<double> upper, bool atMidpoints = false);
  /// Equality g = 0.
  void addPathConstraint(std::shared_ptr<const OcpFunction> g, bool atMidpoints = false);
  void addCost(std::shared_ptr<const OcpFunction> integrand, double weight = 1.0);
  /// A scalar E(z_0, z_N) (inputs [z_0 | z_N]) added as w·E to the objective; it is one of
  /// getCosts() (CostTerm::endpoint), in the order the costs were added.
  void addEndpointCost(std::shared_ptr<const OcpFunction> cost, double weight = 1.0);
  void addEndpointConstraint(std::shared_ptr<const OcpFunction> v, std::vector<double> lower,
                             std::vector<double> upper);
  void addEndpointConstraint(std::shared_ptr<const OcpFunction> v);
  void setGridTimes(std::vector<double> times) { gridTimes_ = std::move(times); }
  /// See MidpointCorrection; `states.size()` must equal the function's outputs.
  void setMidpointCorrection(std::shared_ptr<const OcpFunction> function, std::vector<int> states);
  const MidpointCorrection* getMidpointCorrection() const {
    return correction_.function ? &correction_ : nullptr;
  }

  double getInitialTime() const { return t0_; }
  double getFinalTime() const { return tf_; }
  int numStates() const { return numOf(VariableKind::State); }
  int numControls() const { return numOf(VariableKind::Control); }
  int numAlgebraic() const { return numOf(VariableKind::Algebraic); }
  int numParameters() const { return numOf(VariableKind::Parameter); }
  int numPointVariables() const {
    return numStates() + numControls() + numAlgebraic() + numParameters();
  }
  int numOf(VariableKind kind) const {
    return static_cast<int>(variables_[static_cast<int>(kind)].size());
  }
  const std::vector<VariableInfo>& getVariables(VariableKind kind) const {
    return variables_[static_cast<int>(kind)];
  }
  /// Offset of a kind within z: states 0, controls n_x, algebraic n_x + n_u, parameters
  /// n_x + n_u + n_v.
  int offsetOf(VariableKind kind) const;

  const OcpFunction* getDynamics() const { return dynamics_.get(); }
  const std::vector<PathConstraint>& getPathConstraints() const { return path_; }
  const std::vector<CostTerm>& getCosts() const { return costs_; }
  const std::vector<EndpointConstraint>& getEndpointConstraints() const { return endpoint_; }
  const std::vector<double>& getGridTimes() const { return gridTimes_; }

  /// Every function of the problem (dynamics, path, cost, endpoint), for generic tests.
  std::vector<const OcpFunction*> functions() const;

  /// Throws musco::Error naming the first inconsistency (sizes, bounds, missing dynamics).
  void validate() const;

 private:
  int add(VariableKind kind, VariableInfo info);

  double t0_, tf_;
  std::vector<VariableInfo> variables_[kNumVariableKinds];
  std::shared_ptr<const OcpFunction> dynamics_;
  std::vector<PathConstraint> path_;
  std::vector<CostTerm> costs_;
  std::vector<EndpointConstraint> endpoint_;
  std::vector<double> gridTimes_;
  int finalTimeParameter_ = -1;
  MidpointCorrection correction_;
};

}  // namespace musco
