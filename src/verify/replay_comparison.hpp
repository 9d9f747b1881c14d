#pragma once
// Errors of replayed muscle states against a reference (the collocation solution, or another
// integrator), at the G grid points, per muscle m and over all muscles:
//   activation_rms_m   = √( Σ_k (a_km − â_km)² / G )        activation_max_m   = max_k |a_km −
//   â_km| tendon_force_rms_m = √( Σ_k (x_km − x̂_km)² / G )        tendon_force_max_m = max_k |x_km
//   − x̂_km| overall: the RMS over all G·M entries, the max over all entries.
// x is the normalized tendon force F_T/Fmax (rigid tendons: F_T(a)/Fmax), dimensionless.
// Grid points where either value is not finite (after an integration failure) are left out of
// both; a muscle with no finite point gets NaN.
//
// Joint moments against the force balance (muscle_redundancy_data.hpp), per balanced
// coordinate e, with the muscles' tendon forces F_T,m = Fmax,m·x_km from `states` and the
// actuator controls u_ka of the solution:
//   ε_ke = Σ_m r_em(t_k) F_T,m + Σ_a g_ea(t_k) u_ka − τ_net,e(t_k)      (N·m or N)
//   joint_moment_rms_e = √( Σ_k ε_ke² / G ),   net_rms_e = √( Σ_k τ_net,e(t_k)² / G ).
#include <Eigen/Core>
#include <vector>

#include "inverse/muscle_redundancy_problem.hpp"
#include "verify/muscle_replay.hpp"
#include "verify/verify_export.hpp"

namespace musco {

struct ReplayErrors {
  double activationRms = 0, activationMax = 0, tendonForceRms = 0, tendonForceMax = 0;
};

struct ReplayComparison {
  ReplayErrors overall;
  std::vector<ReplayErrors> muscles;
};

/// Both G × M. Throws Error on a size mismatch.
MUSCO_VERIFY_API ReplayComparison compareMuscleStates(const MuscleStates& states,
                                                      const MuscleStates& reference);

/// joint_moment_rms_e of every balanced coordinate (E) for these muscle states.
MUSCO_VERIFY_API Eigen::VectorXd calcJointMomentRms(const MuscleRedundancyProblem& problem,
                                                    const Eigen::MatrixXd& trajectory,
                                                    const MuscleStates& states);
/// net_rms_e of every balanced coordinate (E).
MUSCO_VERIFY_API Eigen::VectorXd calcNetForceRms(const MuscleRedundancyData& data);
/// Per balanced coordinate e: RMS over the grid of Σ_m |r_em|·Fmax,m (N·m or N), the moment all
/// its muscles at full normalized tendon force would produce. A normalized tendon-force error δ
/// of every muscle changes the moment by at most δ times this.
MUSCO_VERIFY_API Eigen::VectorXd calcMuscleMomentScale(const MuscleRedundancyProblem& problem);

}  // namespace musco
