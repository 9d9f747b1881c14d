#pragma once
// internal (exported for its tests): one muscle's replay equations under prescribed kinematics,
// with inputs e(t), lMT(t), vMT(t) from GridInterpolation (controls: the transcription's
// interpolant; lMT: the Hermite interpolant of lMT with vMT as its derivative; vMT: the Hermite
// interpolant of vMT with slopes from the three-point derivative of the vMT samples). vMT is
// interpolated on its own, not as p'(t), because the collocation sees lMT and vMT as separate
// inputs at the grid points and they need not be exactly consistent: OpenSim's lengths of paths
// with two wraps use stale tangent points (model/path_geometry.hpp), and their speeds differ
// from the time derivative of those lengths by up to ~1e-2 m/s. States y: [a]
// if the muscle has activation dynamics, then [x = F̃T] if its tendon is compliant (1 or 2 states; a
// = e(t) without activation dynamics).
//
// Explicit (CVODES):
//   ȧ = f_act(e(t), a)                       ∂ȧ/∂a from ActivationDynamics
//   ẋ = g(lMT(t), vMT(t), a, x)             explicit tendon dynamics; ∂ẋ/∂a, ∂ẋ/∂x
//   J = [ ∂f_act/∂a  0 ; ∂g/∂a  ∂g/∂x ]
// Implicit (IDAS):
//   F_a = ȧ − f_act(e(t), a)
//   F_x = R(lMT(t), vMT(t), a, x, ẋ)        the equilibrium residual with ζ = ẋ
//   J = [ c_j − ∂f_act/∂a  0 ; ∂R/∂a  ∂R/∂x + c_j ∂R/∂ζ ]
// F_x determines ẋ wherever ∂R/∂ζ ≠ 0 (a·f_L·f_V' + β > 0), so the system is an implicit ODE;
// at a = 0 without damping it degenerates. Consistent initial derivatives: ȧ0 = f_act, ẋ0 from
// the explicit tendon dynamics, polished by Newton on R(ζ) (calcConsistentDerivative).
#include <Eigen/Core>

#include "muscle/degroote_fregly_muscle.hpp"
#include "verify/grid_interpolation.hpp"
#include "verify/ode_system.hpp"
#include "verify/verify_export.hpp"

namespace musco::internal {

struct MuscleReplayInputs {
  const DeGrooteFregly2016Muscle* muscle;
  const GridInterpolation* grid;
  Eigen::VectorXd excitation, lengths, speeds;  // at the grid points
  bool hasActivationState = false, hasTendonState = false;
  Eigen::VectorXd speedSlopes;  // dvMT/dt estimates at the grid points (calcThreePointSlopes)

  int numStates() const { return int(hasActivationState) + int(hasTendonState); }
  int activationIndex() const { return hasActivationState ? 0 : -1; }
  int tendonIndex() const { return hasTendonState ? int(hasActivationState) : -1; }
  double calcExcitation(double t) const { return grid->interpolateControl(excitation, t); }
  /// (lMT, vMT) at t.
  Eigen::Vector2d calcKinematics(double t) const {
    return {grid->interpolateHermite(lengths, speeds, t)[0],
            grid->interpolateHermite(speeds, speedSlopes, t)[0]};
  }
  double activationOf(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const {
    return hasActivationState ? y[0] : calcExcitation(t);
  }
};

class MUSCO_VERIFY_API MuscleReplayOde final : public ExplicitOdeSystem {
 public:
  explicit MuscleReplayOde(const MuscleReplayInputs& inputs) : in_(inputs) {}
  int numStates() const override { return in_.numStates(); }
  bool calcDerivative(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                      Eigen::Ref<Eigen::VectorXd> ydot) const override;
  bool calcJacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                    Eigen::Ref<Eigen::MatrixXd> jacobian) const override;

 private:
  const MuscleReplayInputs& in_;
};

class MUSCO_VERIFY_API MuscleReplayDae final : public ImplicitDaeSystem {
 public:
  explicit MuscleReplayDae(const MuscleReplayInputs& inputs) : in_(inputs) {}
  int numStates() const override { return in_.numStates(); }
  bool calcResidual(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                    const Eigen::Ref<const Eigen::VectorXd>& ydot,
                    Eigen::Ref<Eigen::VectorXd> residual) const override;
  bool calcJacobian(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                    const Eigen::Ref<const Eigen::VectorXd>& ydot,
                    Eigen::Ref<Eigen::MatrixXd> jacobian) const override;
  /// ẏ with F(t, y, ẏ) = 0: ȧ = f_act; ẋ starting from the explicit dynamics (or `guess` when
  /// its fiber velocity hit the bound), Newton on R until |R| < 1e-14 (at most 50 steps).
  Eigen::VectorXd calcConsistentDerivative(double t, const Eigen::VectorXd& y,
                                           double tendonDerivativeGuess) const;

 private:
  const MuscleReplayInputs& in_;
};

}  // namespace musco::internal
