#pragma once
// AppliedLoads: OpenSim ExternalForces (ground reaction forces) as body loads at time t
// (../shared/docs/opensim-algorithms.md §4 "ExternalForce (GRF) evaluation").
//
// Each data column c gets an interpolant S_c(t) over all rows of the GRF table, never filtered:
// N ≥ 4 rows: interpolating natural cubic GCV spline (error variance 0); N = 2, 3: linear;
// N = 1: constant. For each force that applies:
//   F_G = R_{G,Fexp} · F(t)                         (N)
//   p_B = X_{GB}⁻¹ · X_{G,Pexp} · p(t)              (m; body origin if no point identifier)
//   T_G = R_{G,Fexp} · T(t)                         (N·m, a free body torque)
// with Fexp = force_expressed_in_body, Pexp = point_expressed_in_body, B = applied_to_body, all
// poses taken at the current model state (BodyKinematics). F_G is applied at station p_B of B.
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "io/external_loads.hpp"
#include "io/model_spec.hpp"
#include "model/body_kinematics.hpp"
#include "signal/spline.hpp"

namespace musco {

/// A force F and torque T (both in ground) applied to `body` at station `stationInBody`.
struct BodyLoad {
  int body = 0;
  Eigen::Vector3d stationInBody = Eigen::Vector3d::Zero();
  Eigen::Vector3d forceInGround = Eigen::Vector3d::Zero();
  Eigen::Vector3d torqueInGround = Eigen::Vector3d::Zero();
};

class AppliedLoads {
 public:
  /// Resolves body names against `model` (io validateBodies: an unknown applied_to_body throws
  /// InputError naming the XML file and the body; an unknown expressed-in frame becomes ground
  /// with a warning) and fits the interpolants. Disabled forces are dropped.
  AppliedLoads(const ExternalLoads& loads, const ModelSpec& model);

  int numForces() const { return static_cast<int>(forces_.size()); }
  /// First and last time of the GRF data (s).
  double startTime() const { return time_.front(); }
  double endTime() const { return time_.back(); }

  /// One BodyLoad per applying force, into `out` (resized; no allocation once sized).
  void calcBodyLoads(double t, const BodyKinematics& kinematics, std::vector<BodyLoad>& out) const;

  /// S_c(t) of data column c (value, order 0; or a derivative).
  double calcColumn(int column, double t, int order = 0) const;

 private:
  struct Force {
    int appliedBody = 0, forceFrame = 0, pointFrame = 0;
    std::array<int, 3> force{-1, -1, -1}, point{-1, -1, -1}, torque{-1, -1, -1};
  };
  Eigen::Vector3d calcVector(const std::array<int, 3>& columns, double t) const;

  std::vector<Force> forces_;
  std::vector<double> time_;
  Eigen::MatrixXd constant_;  ///< N = 1: the single row
  SplineSet splines_;         ///< N ≥ 2
};

}  // namespace musco
