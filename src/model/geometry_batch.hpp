#pragma once
// Muscle-tendon geometry of every muscle of a model over a set of frames
// (opensim-algorithms.md §1, §3): for frame i with coordinates q_i and speeds u_i (ModelSpec
// coordinate order, rad or m; coupler dependents already completed),
//   length(i, m)      = L_m(q_i)                       (m)
//   speed(i, m)       = L̇_m(q_i, u_i)                  (m/s)
//   momentArms[m](i, k) = r_mk(q_i)                   (m, or 1 for translations)
// with r by one of two definitions (MomentArmDefinition):
//   UnitTension       r = Cᵀ τ, τ the generalized force of a unit tension: OpenSim's
//                     computeMomentArm and the force its multibody system applies (the default,
//                     used by the inverse problem, static optimization and forward simulation)
//   LengthDerivative  r_k = −dL/dε along the coupling vector C_k, exact (dual numbers,
//                     path_geometry.hpp)
// They agree on unwrapped paths; on wrapped ones OpenSim's tangent points are not geodesics
// and two-wrap paths mix stale tangent-point positions into L, so they differ there.
// A muscle with a FunctionBasedPath (MuscleSpec::functionBasedPath) is evaluated by its
// polynomials instead (model/function_based_path.hpp): l = P(q), l̇ = ∇l·u, r = −Cᵀ∇l (the same
// under both definitions), or the file's own moment-arm and speed functions. One path per muscle is built once (MuscleGeometry) and reused for
// every frame, so the solver's precompute can call calcFrame directly with its own
// BodyKinematics.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "model/body_kinematics.hpp"
#include "model/function_based_path.hpp"
#include "model/path_geometry.hpp"

namespace musco {

class SimbodyModel;

enum class MomentArmDefinition { UnitTension, LengthDerivative };

class MuscleGeometry {
 public:
  explicit MuscleGeometry(const ModelSpec& spec,
                          MomentArmDefinition definition = MomentArmDefinition::UnitTension);

  MomentArmDefinition momentArmDefinition() const { return definition_; }
  int numMuscles() const { return static_cast<int>(slots_.size()); }
  int numCoordinates() const { return numCoordinates_; }
  /// Whether muscle m has a FunctionBasedPath (else a GeometryPath).
  bool isFunctionBased(int muscle) const { return slots_[muscle].functionBased; }
  /// A GeometryPath muscle's path (isFunctionBased(muscle) false).
  const PathGeometry& path(int muscle) const;
  /// A FunctionBasedPath muscle's path (isFunctionBased(muscle) true).
  const FunctionBasedPath& functionPath(int muscle) const;

  struct Workspace {
    std::vector<PathGeometry::Workspace> paths;  ///< per GeometryPath muscle, in slot order
    std::vector<FunctionBasedPath::Workspace> functionPaths;
    Eigen::VectorXd tau;
    FrameJacobianCache frameJacobians;  ///< of the current frame, shared by the paths
  };
  Workspace makeWorkspace() const;

  /// At the state of `kin`: lengths and speeds (size numMuscles) and, if momentArms is not
  /// null, moment arms (numCoordinates × numMuscles, column m = muscle m).
  void calcFrame(const BodyKinematics& kin, Workspace& ws, Eigen::Ref<Eigen::VectorXd> lengths,
                 Eigen::Ref<Eigen::VectorXd> speeds, Eigen::MatrixXd* momentArms) const;

 private:
  int numCoordinates_ = 0;
  int numBodies_ = 0;
  MomentArmDefinition definition_ = MomentArmDefinition::UnitTension;
  /// Per muscle: which vector holds its path and where.
  struct Slot {
    bool functionBased = false;
    int index = 0;
  };
  std::vector<Slot> slots_;
  std::vector<PathGeometry> paths_;
  std::vector<FunctionBasedPath> functionPaths_;
};

struct MuscleGeometryFrames {
  std::vector<double> time;
  Eigen::MatrixXd length;                   ///< frames × muscles
  Eigen::MatrixXd speed;                    ///< frames × muscles
  std::vector<Eigen::MatrixXd> momentArms;  ///< per muscle: frames × coordinates (if asked)
};

/// Evaluates every frame (rows of q and u: frames × numCoordinates; u may be empty = 0).
MuscleGeometryFrames calcMuscleGeometry(const SimbodyModel& model, const MuscleGeometry& geometry,
                                        const std::vector<double>& time, const Eigen::MatrixXd& q,
                                        const Eigen::MatrixXd& u, bool withMomentArms);

}  // namespace musco
