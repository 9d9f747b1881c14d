#pragma once
// PrescribedKinematics: q(t), u(t) = q̇(t), u̇(t) = q̈(t) of every model coordinate from a
// coordinates table, as OpenSim's InverseDynamicsTool prepares them
// (../shared/docs/opensim-algorithms.md §4 steps 2–8, §0.2–0.4):
//   1. match columns to coordinates (kinematics_columns.hpp);
//   2. optionally low-pass filter the WHOLE table (signal/lowpass_filter: pad floor(N/2) rows
//      by point reflection, resample at the minimum step if non-uniform, zero-phase 3rd-order
//      Butterworth); the padded rows are kept and become part of the data;
//   3. degrees → radians for rotational coordinates only (if the header says inDegrees=yes);
//   4. an interpolating natural quintic GCV spline S_k per read coordinate over all rows
//      (degree min(5, N−1)): q_k = S_k(t), u_k = S_k'(t), u̇_k = S_k''(t); locked coordinates
//      without a column hold their default value (u = u̇ = 0);
//   5. coupler dependents from their couplers (coupled_coordinates.hpp).
// Output frames (selectFrames) follow OpenSim's rule on the (padded/resampled) rows:
//   t_s = max(t_first, t0), t_e = min(t_last, t1); i_s = last row with time ≤ t_s (0 if none),
//   i_e = last row with time ≤ t_e; frames i_s … i_e at their own row times.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "io/table.hpp"
#include "model/coupled_coordinates.hpp"
#include "model/kinematics_columns.hpp"
#include "signal/spline.hpp"

namespace musco {

struct KinematicsOptions {
  double lowpassCutoffHz = -1.0;  ///< ≤ 0: no filter (OpenSim's −1)
  bool allowExtraColumns = false;
};

class PrescribedKinematics {
 public:
  /// Throws InputError (naming the table file) as matchCoordinateColumns, for fewer than 2
  /// rows, or from the filter.
  PrescribedKinematics(const Table& coordinates, const ModelSpec& spec,
                       const KinematicsOptions& options = {});

  int numCoordinates() const { return static_cast<int>(columns_.source.size()); }
  const CoordinateColumns& columns() const { return columns_; }
  const std::string& sourceFile() const { return sourceFile_; }

  /// Row times after filtering (padded, possibly resampled), s.
  const std::vector<double>& rowTimes() const { return spline_.knots(); }
  /// Time range of the file as read (before padding), s.
  double fileStartTime() const { return fileStart_; }
  double fileEndTime() const { return fileEnd_; }

  /// q, u, u̇ at time t (each resized to numCoordinates).
  void calc(double t, Eigen::VectorXd& q, Eigen::VectorXd& u, Eigen::VectorXd& udot) const;

  /// Row indices of the output frames for the window [t0, t1] (OpenSim's rule above). Throws
  /// InputError naming the file unless fileStartTime() ≤ t0 ≤ t1 ≤ fileEndTime() (1e-9 s
  /// tolerance).
  std::vector<int> selectFrames(double t0, double t1) const;

 private:
  std::string sourceFile_;
  CoordinateColumns columns_;
  CoordinateCouplers couplers_;
  Eigen::VectorXd defaults_;
  std::vector<int> readCoordinates_;  ///< spline column j → coordinate readCoordinates_[j]
  SplineSet spline_;
  double fileStart_ = 0.0, fileEnd_ = 0.0;
  mutable Eigen::VectorXd s0_, s1_, s2_;
};

}  // namespace musco
