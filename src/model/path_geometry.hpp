#pragma once
// One muscle's OpenSim GeometryPath, built once from its GeometryPathSpec and evaluated at a
// state given as BodyKinematics (opensim-algorithms.md §1, §3; OpenSim GeometryPath.cpp,
// MomentArmSolver.cpp).
//
//   path      active points (conditional: r0 − 1e-5 ≤ q ≤ r1 + 1e-5; moving: p = f(clamp(q)))
//             plus the tangent-point pairs inserted by applyWrapObjects (§1.3)
//   length    L = Σ |p_{i+1} − p_i| over the path, the stored arc for a same-wrap pair (§1.4)
//   p_i       OpenSim's Point::getLocationInGround: X_GB·local of the point when it is first
//             asked for during this evaluation. It is a Position-stage cache variable that
//             PathWrapPoint::setLocation does not invalidate, so a tangent point that a later
//             pass of applyWrapObjects moves keeps reporting where it was when first used (in a
//             ΔL comparison or the pass-end length). With ≥ 2 wraps that engage, L therefore
//             sums the last pass's arcs with the straight segments of the first positions, and
//             the convergence test sees that mixed L. The wrap routines themselves get the
//             current position (wrapPathSegment reads getLocation; feeding them p_i instead is
//             1e-4 m off the references). Reproduced: the references contain it (up to 5.6 mm on
//             rajagopal18 med_gas_*), and so do the moment arms, whose directions use p_i while
//             the forces act at the current stations (hence med_gas hip and pelvis moment arms).
//   speed     L̇ = Σ (v_i − v_{i+1})·n̂(p_i − p_{i+1}) with v = (∂p/∂q)·q̇ (+ R_GB f'(q) q̇ for
//             moving points) and tangent points fixed in the wrap body (§1.5); q̇ = u, which
//             holds for the CustomJoint/PinJoint coordinates of OpenSim models
//   τ         unit-tension generalized force: Σ over consecutive pairs (a, b) on different bodies
//             of J_aᵀ ê − J_bᵀ ê, ê = n̂(p_b − p_a), plus ±(R_GB dP/dq)·ê on a moving point's
//             coordinate; same-body pairs are skipped entirely (an OpenSim omission, reproduced)
//   r         moment arms r = Cᵀ τ (m, or dimensionless for translations), n = numCoordinates
//   dL/dε     the exact directional derivative of this very L (stale cache and all) along
//             q(ε) = q + ε δq: the path is evaluated once more in dual numbers (model/dual.hpp;
//             every branch, pass count and iteration count decided on the value part), with
//             X_GB(ε) = (R + ε[ω]×R, p + ε v), (ω; v) = J_B δq from frameJacobian, and moving
//             points P(clamp(q + ε δq)). It is undefined only where L jumps (a conditional point
//             or a pass-count switch). Hence the length-derivative moment arms
//             r_k = −dL/dε along δq = C_k (calcLengthDerivativeMomentArms), which differ from
//             the unit-tension ones on wrapped paths (OpenSim's tangent points are not
//             geodesics; the stale cache), and the exact L̇ = dL/dε along δq = u
//             (calcLengthRate). Directions that move every body of the path as one rigid body
//             (and no moving point) leave L unchanged and are not evaluated: dL/dε = 0 exactly.
//
// Workspace holds the evaluated path; evaluation allocates only inside BodyKinematics (and on
// first use of the dual evaluation's buffers).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "model/body_kinematics.hpp"
#include "model/dual.hpp"
#include "model/wrap_ellipsoid.hpp"
#include "model/wrap_object.hpp"
#include "signal/function_eval.hpp"

namespace musco {

/// Frame Jacobians (BodyKinematics::frameJacobian) of a model's bodies at one state, each
/// computed on first use: one per body per frame however many paths use it.
class FrameJacobianCache {
 public:
  using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;
  /// Forget every Jacobian (a new state); `numBodies` bodies.
  void reset(int numBodies) {
    jacobians_.resize(numBodies);
    has_.assign(numBodies, 0);
  }
  const Jacobian& get(const BodyKinematics& kin, int body) {
    if (!has_[body]) {
      jacobians_[body] = kin.frameJacobian(body);
      has_[body] = 1;
    }
    return jacobians_[body];
  }

 private:
  std::vector<Jacobian> jacobians_;
  std::vector<char> has_;
};

class PathGeometry {
 public:
  /// One entry of the evaluated path, in T = double (the evaluation) or DualL (derivatives).
  template <class T>
  struct EntryT {
    int point = -1;     ///< index into the path's points; −1 for a tangent point
    int pathWrap = -1;  ///< tangent point: the PathWrap that inserted it
    int body = 0;
    Vector3T<T> local = Vector3T<T>::Zero();   ///< in the body frame
    Vector3T<T> ground = Vector3T<T>::Zero();  ///< X_GB·local, in G
    T arc = 0.0;                               ///< second tangent point: the arc from the first
    int slot = -1;  ///< tangent point: 2·pathWrap (+1 for the second), see reportedGround
  };
  using Entry = EntryT<double>;
  /// The evaluated path of one calcLength in T.
  template <class T>
  struct PathStateT {
    std::vector<EntryT<T>> path;
    std::vector<int> order;
    std::vector<WrapCode> codes;
    /// Per tangent-point slot: the position OpenSim's getLocationInGround reports (p_i above).
    std::vector<Vector3T<T>> reportedGround;
    std::vector<char> reported;
  };
  /// A body pose with its derivatives along the dual lanes.
  struct DualPose {
    Matrix3T<DualL> R;
    Vector3T<DualL> p;
  };
  struct Workspace : PathStateT<double> {
    Eigen::Matrix3Xd jacobianA, jacobianB;
    /// Per entry of `path`: its station Jacobian, once computed since calcLength (the same
    /// BodyKinematics::stationJacobian call serves L̇ and τ).
    std::vector<Eigen::Matrix3Xd> jacobians;
    std::vector<char> hasJacobian;
    Eigen::VectorXd qdot, tau;
    // The dual evaluation (calcLengthDerivatives).
    PathStateT<DualL> dual;
    FrameJacobianCache frameJacobians;  ///< used when the caller shares none
    std::vector<const FrameJacobianCache::Jacobian*> bodyJacobians;  ///< per bodies_
    std::vector<DualPose> dualPoses;                                 ///< per model body
    std::vector<DualL> dualCoordinates;
    /// Rows 6(i−1)…: (ω, v0) of body bodies_[i] minus that of bodies_[0], per unit q̇_k.
    Eigen::MatrixXd relativeFields;
    Eigen::VectorXd relativeField;
    std::vector<int> lanes;  ///< columns of the directions evaluated together
    Eigen::MatrixXd directions;
    Eigen::VectorXd derivatives;
  };

  /// `model` supplies wrap objects and coordinate ranges; `name` names the muscle in messages.
  PathGeometry(const ModelSpec& model, const GeometryPathSpec& path, const std::string& name);

  const std::string& name() const { return name_; }
  int numCoordinates() const { return numCoordinates_; }
  Workspace makeWorkspace() const;

  /// Computes the path at the kinematics' state into ws; returns L (m).
  double calcLength(const BodyKinematics& kin, Workspace& ws) const;
  /// After calcLength at the same state: L̇ (m/s).
  double calcLengtheningSpeed(const BodyKinematics& kin, Workspace& ws) const;
  /// After calcLength at the same state: τ of a unit tension (size numCoordinates).
  void calcUnitTensionForce(const BodyKinematics& kin, Workspace& ws,
                            Eigen::Ref<Eigen::VectorXd> tau) const;
  /// After calcLength: r = Cᵀ τ with C = kin.coordinateCoupling() (or `coupling` if given).
  void calcMomentArms(const BodyKinematics& kin, Workspace& ws, Eigen::Ref<Eigen::VectorXd> r,
                      const Eigen::MatrixXd* coupling = nullptr) const;
  /// At the state of `kin` (calcLength need not precede): dL/dε along each column δq of
  /// `directions` (numCoordinates × k, coordinate space), into dL (size k). `shared`: frame
  /// Jacobians at this state shared with other paths (else computed here).
  void calcLengthDerivatives(const BodyKinematics& kin, Workspace& ws,
                             const Eigen::MatrixXd& directions, Eigen::Ref<Eigen::VectorXd> dL,
                             FrameJacobianCache* shared = nullptr) const;
  /// r_k = −dL/dε along C_k, C = kin.coordinateCoupling() (or `coupling` if given).
  void calcLengthDerivativeMomentArms(const BodyKinematics& kin, Workspace& ws,
                                      Eigen::Ref<Eigen::VectorXd> r,
                                      const Eigen::MatrixXd* coupling = nullptr,
                                      FrameJacobianCache* shared = nullptr) const;
  /// The exact L̇ = dL/dε along δq = u (m/s); calcLengtheningSpeed is OpenSim's vMT.
  double calcLengthRate(const BodyKinematics& kin, Workspace& ws) const;

 private:
  struct Point {
    PathPointSpec::Type type;
    int body = 0;
    Eigen::Vector3d location = Eigen::Vector3d::Zero();
    int coordinate = -1;    ///< conditional: the switch; moving: the coordinate of the functions
    double lo = 0, hi = 0;  ///< conditional range, or the moving coordinate's own range
    std::array<CompiledFunction, 3> functions;
    std::array<bool, 3> componentHasCoordinate{false, false, false};
  };
  struct Wrap {
    int object = -1;                         ///< index into objects_
    int rangeStart = 0, rangeEnd = 0;        ///< 0-based inclusive indices into points_
    WrapMethod method = WrapMethod::hybrid;  ///< the PathWrap's method (ellipsoids only)
  };

  bool isActive(const Point& p, const BodyKinematics& kin) const;
  /// P(clamp(q)) of a moving point, the location otherwise; `src` gives q in its scalar.
  template <class Source>
  Vector3T<typename Source::Scalar> localPosition(const Point& p, const Source& src) const;
  /// dP/dq of a moving point in its body frame (unclamped q), zero otherwise.
  Eigen::Vector3d localDerivative(const Point& p, const BodyKinematics& kin) const;
  /// L of the path at the poses and coordinates of `src` (double or dual), into st.
  template <class Source>
  typename Source::Scalar evaluateLength(const Source& src,
                                         PathStateT<typename Source::Scalar>& st) const;
  template <class Source>
  void applyWrapObjects(const Source& src, PathStateT<typename Source::Scalar>& st) const;
  /// p_i of an entry: its current position for a path point; for a tangent point the position
  /// it had when first asked for since calcLength began (recorded now if not yet).
  template <class T>
  const Vector3T<T>& reportedGround(PathStateT<T>& st, const EntryT<T>& e) const;
  template <class T>
  T pathLength(PathStateT<T>& st) const;
  template <class T>
  bool sameWrapObject(const EntryT<T>& a, const EntryT<T>& b) const;
  /// Whether direction δq moves the path's bodies as one rigid body and no moving point.
  /// (ws.relativeFields of calcLengthDerivatives.)
  bool isRigidMotion(Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& dq) const;
  /// The station Jacobian of ws.path[i], computed on first use after calcLength.
  const Eigen::Matrix3Xd& entryJacobian(const BodyKinematics& kin, Workspace& ws, size_t i) const;

  std::string name_;
  std::string file_;
  int numCoordinates_ = 0;
  std::vector<Point> points_;
  std::vector<Wrap> wraps_;
  std::vector<WrapObject> objects_;
  int numBodies_ = 0;
  std::vector<int> bodies_;  ///< every body of a point or wrap object of the path
};

}  // namespace musco
