#pragma once
// The generalized forces of DeGrooteFregly2016 muscles in the full-dynamics path (issue 12
// item 1; problem.md §2): lMT, vMT and the moment arms are functions of the state (q, u), not
// precomputed constants. At the state of a BodyKinematics and one grid point's variables z:
//   lMT_m, vMT_m, r_m = Cᵀ τ_unit,m        MuscleGeometry::calcFrame (unit-tension moment arms:
//                                           the force OpenSim's multibody system applies)
//   F_T,m = Fmax,m x_m                      compliant tendon, x_m = F̃T_m a state of z
//   F_T,m = s_m(lMT, vMT) a_m + o_m(lMT, vMT) rigid tendon (DeGrooteFregly2016Muscle::
//                                           calcRigidTendonForceCoefficients), a_m = the
//                                           activation state, or the excitation without
//                                           activation dynamics
//   Q_I += Σ_m r_{I,m} F_T,m                (N·m or N, per independent coordinate)
// Q_I is affine in the "linear variable" of each muscle (x_m compliant, a_m rigid) with
//   ∂Q_I/∂(x_m) = Fmax,m r_{I,m},   ∂Q_I/∂(a_m) = s_m r_{I,m}
// exact at the state (calcDirection); the q and u dependence (paths, curves) is differenced by
// the owning multibody function together with Simbody's terms, as issue 12 item 4 asks.
// Not thread safe: the owner serialises its calls.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "model/geometry_batch.hpp"
#include "muscle/degroote_fregly_muscle.hpp"

namespace musco {

/// One muscle of the full-dynamics problem and where its variables sit in z.
struct MuscleActuation {
  DeGrooteFregly2016Muscle muscle;
  int geometry = -1;         ///< the muscle's index in the MuscleGeometry
  int activation = -1;       ///< column of a (state), or of e when a = e
  int normTendonForce = -1;  ///< column of F̃T (state); −1: rigid tendon
};

class MuscleForces {
 public:
  /// Throws Error when a muscle's geometry index or a column is out of range. The geometry
  /// must outlive this.
  MuscleForces(const MuscleGeometry& geometry, std::vector<MuscleActuation> muscles, int numInputs);

  int numMuscles() const { return static_cast<int>(muscles_.size()); }
  const std::vector<MuscleActuation>& muscles() const { return muscles_; }
  /// The column muscle m's force is affine in (F̃T compliant, a rigid).
  int linearColumn(int m) const;

  /// Evaluates the paths at the state of `kin` with full coordinates `q` (call once per state,
  /// before the others). The moment arms depend on q only: they are recomputed only when q
  /// differs from the last evaluation's, and not at all without `withMomentArms` (a caller that
  /// needs lengths and speeds only; addGeneralizedForces and calcDirection then must not be
  /// called until a state with moment arms is set).
  void setState(const BodyKinematics& kin, const Eigen::VectorXd& q, bool withMomentArms = true);
  double length(int m) const { return lengths_[muscles_[m].geometry]; }
  double speed(int m) const { return speeds_[muscles_[m].geometry]; }
  /// F_T,m at z (N), at the state last set.
  double calcTendonForce(int m, const double* z) const;
  /// Adds Σ_m r_{I,m} F_T,m to Q (size |independent|; ModelSpec indices of I).
  void addGeneralizedForces(const std::vector<int>& independent, const double* z,
                            Eigen::VectorXd& Q) const;
  /// ∂Q_I/∂z[linearColumn(m)] at the state last set, into `out` (size |independent|).
  void calcDirection(int m, const std::vector<int>& independent, Eigen::VectorXd& out) const;

 private:
  const MuscleGeometry& geometry_;
  std::vector<MuscleActuation> muscles_;
  MuscleGeometry::Workspace workspace_;
  Eigen::VectorXd lengths_, speeds_;
  Eigen::MatrixXd arms_;   ///< numCoordinates × geometry muscles
  Eigen::VectorXd armsQ_;  ///< the q of arms_ (empty: none)
};

}  // namespace musco
