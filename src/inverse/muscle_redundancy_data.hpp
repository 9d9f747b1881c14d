#pragma once
// What the muscle redundancy problem needs at every grid point, computed once from the
// prescribed kinematics before the NLP (problem.md §1 item 2). With G grid points, M muscles,
// A other actuators and E balanced coordinates (the unlocked, independent coordinates; a
// coupler's dependent coordinate is folded into its independent one through the coupling
// matrix C, which eliminates the constraint multiplier λ exactly):
//   Σ_m r_em(t_k)·F_T,m + Σ_a g_ea(t_k)·x_a = τ_net,e(t_k)         e = 1..E, k = 1..G
// where τ_net = Cᵀ(τ_ID − τ_passive) (N·m or N), r = the moment arms Cᵀτ of the unit tension
// (m), g the generalized force of a unit control of each actuator, its optimal force included.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace musco {

struct MuscleRedundancyData {
  std::vector<double> times;                   ///< grid times t_k (G)
  std::vector<std::string> coordinateNames;    ///< balanced coordinates (E), for messages
  std::vector<int> coordinateIndices;          ///< their ModelSpec coordinate indices (E)
  Eigen::MatrixXd netForces;                   ///< G × E: τ_net
  Eigen::MatrixXd muscleLengths;               ///< G × M: lMT (m)
  Eigen::MatrixXd muscleSpeeds;                ///< G × M: vMT (m/s)
  std::vector<Eigen::MatrixXd> momentArms;     ///< G entries of E × M (m)
  std::vector<Eigen::MatrixXd> actuatorGains;  ///< G entries of E × A (N·m or N per unit control)

  int numGridPoints() const { return static_cast<int>(times.size()); }
  int numCoordinates() const { return static_cast<int>(coordinateNames.size()); }
  int numMuscles() const { return static_cast<int>(muscleLengths.cols()); }
  /// Throws musco::Error naming the first inconsistent size.
  void validate(int numMuscles, int numActuators) const;
};

}  // namespace musco
