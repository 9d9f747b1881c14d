#pragma once
// SimbodyModel: a ModelSpec as a Simbody multibody system, for inverse dynamics and for the body
// kinematics muscle paths are evaluated against (../shared/docs/opensim-formats.md §3.1,
// opensim-algorithms.md §4 step 9).
//
// Inverse dynamics, one value per coordinate (N·m for rotational, N for translational ones):
//   τ = M(q) u̇ + C(q, u) − f_mob − Jᵀ F_body,
// with F_body = gravity + external loads (AppliedLoads), f_mob = 0 (muscles and actuators are
// excluded) and every constraint ignored (couplers, locks: SimTK::SimbodyMatterSubsystem::
// calcResidualForceIgnoringConstraints, as OpenSim's InverseDynamicsSolver). A coupler-dependent
// coordinate gets its own value; nothing is folded into its independent coordinate.
//
// Joints follow OpenSim: CustomJoint = MobilizedBody::FunctionBased with the six TransformAxis
// functions (R_FM = Rot(f1,a1)·Rot(f2,a2)·Rot(f3,a3), p_FM = Σ f_{4..6}·a_{4..6}; fewer than three
// rotation (translation) axes driven by coordinates → the others replaced by cross products),
// Pin (about the common Z), Slider (common X), Universal (X then Y), Ball and Free (body-fixed
// X-Y-Z Euler angles, u = angular velocity), Planar (rz, tx, ty), Weld. Parent and child offset
// frames are translation + body-fixed X-Y-Z orientation. Enforced CoordinateCouplerConstraints
// become SimTK::Constraint::CoordinateCoupler (q_d = s·f(q_i)).
//
// Vectors q, u, u̇ are in ModelSpec coordinate order (rad or m). Simbody is hidden behind pimpl:
// this header is cheap to include. A SimbodyModel is immutable; each thread uses its own
// Workspace (a SimTK::State plus scratch), created by makeWorkspace(). Nothing here realizes the
// Dynamics stage: Simbody's force subsystem is not safe for concurrent realizations of different
// States (tests/static_optimization/static_optimization_threads_test.cpp). The only writes threads
// still share are Simbody's statistics counters (realizations per stage, gravity evaluations).
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "io/model_spec.hpp"
#include "model/body_kinematics.hpp"

namespace musco {

class AppliedLoads;

class SimbodyModel {
 public:
  /// Throws InputError (naming ModelSpec::file and the joint or body) for a joint whose child is
  /// ground or already attached, a body without a joint, a CustomJoint axis driven by more than
  /// one coordinate, or a joint whose coordinate count does not fit its type.
  explicit SimbodyModel(const ModelSpec& spec);
  ~SimbodyModel();
  SimbodyModel(const SimbodyModel&) = delete;
  SimbodyModel& operator=(const SimbodyModel&) = delete;

  const ModelSpec& spec() const;
  int numCoordinates() const;
  int numBodies() const;  ///< including ground (body 0)

  class Workspace {
   public:
    Workspace(Workspace&&) noexcept;
    Workspace& operator=(Workspace&&) noexcept;
    ~Workspace();
    struct Impl;

   private:
    friend class SimbodyModel;
    explicit Workspace(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
  };
  Workspace makeWorkspace() const;

  /// Sets time, q and u (coordinate order) and realizes Position and Velocity.
  void setState(Workspace& ws, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u) const;

  /// Overwrites every dependent coordinate of an enforced coupler from its independent one:
  /// q_d = s·f(q_i), u_d = s·f'(q_i)·u_i, u̇_d = s·(f''(q_i)·u_i² + f'(q_i)·u̇_i).
  /// u and udot may be null. Couplers are applied in ModelSpec order.
  void completeCoupledCoordinates(Eigen::VectorXd& q, Eigen::VectorXd* u,
                                  Eigen::VectorXd* udot) const;

  /// τ (size numCoordinates) at (t, q, u, u̇); `loads` may be null (gravity only). Calls
  /// setState, so kinematics(ws) is valid afterwards.
  Eigen::VectorXd calcInverseDynamics(Workspace& ws, double t, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& u, const Eigen::VectorXd& udot,
                                      const AppliedLoads* loads) const;

  /// Poses, station Jacobians and the coupling matrix at the state last set in `ws`. The
  /// station Jacobian is ∂v_G/∂u, which is ∂p_G/∂q for every mobilizer with q̇ = u (all but
  /// Ball and Free, whose u are angular velocities, as in OpenSim's moment-arm solver).
  const BodyKinematics& kinematics(const Workspace& ws) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace musco
