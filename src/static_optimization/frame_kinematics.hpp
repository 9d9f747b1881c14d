#pragma once
// The kinematics of OpenSim's Static Optimization (AnalyzeTool with a coordinates file;
// ../shared/docs/opensim-algorithms.md §5.1), which differ from inverse dynamics':
//   1. match columns to coordinates (kinematics_columns.hpp: musco's rules; a locked coordinate
//      without a column holds its default value, which is where OpenSim's assembly puts it);
//   2. optionally low-pass filter the WHOLE table (signal/lowpass_filter; padded rows kept);
//   3. degrees → radians for rotational coordinates;
//   4. at every row i: q_i = the sample (coupler dependents from their couplers, as assembly
//      does), u_i = S_q′(t_i) with S_q the quintic interpolating GCV spline through the q
//      samples (dependents u_d = s f′(q_i) u_i);
//   5. the acceleration targets q̈_i = S_u′(t_i), with S_u the quintic GCV spline through the
//      u samples (NOT S_q″).
// Both splines are fitted by OpenSim's own variance-0 search (GcvFit::OpenSimSearch, bit for
// bit), not the 100× faster fixed-parameter fit that agrees to rounding: OpenSim's optimizer
// stops at 1e-4, where the answer is a discontinuous function of A and b, and rounding-level
// changes of the targets flip frames (measured on the reference when this was introduced, with
// the reference BLAS and the station Jacobians of the time: 8 frames over 3 N with the
// fast fit, 5 with the search). The search costs ~0.2 s on 2.5k rows × 10 columns.
// Frames (selectFrames): i0 = last row with t ≤ t0, i1 = last row with t ≤ t1 (0 if none), and
// of the rows in between those whose absolute index is a multiple of step_interval; i0 and i1
// always.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "io/table.hpp"
#include "model/kinematics_columns.hpp"

namespace musco {

struct SoKinematicsOptions {
  double lowpassCutoffHz = -1.0;  ///< ≤ 0: no filter
  bool allowExtraColumns = false;
};

class StaticOptimizationKinematics {
 public:
  /// InputError naming the table file for unmatched columns (matchCoordinateColumns), fewer than
  /// 6 rows (a quintic spline needs them) or a bad filter.
  StaticOptimizationKinematics(const Table& coordinates, const ModelSpec& spec,
                               const SoKinematicsOptions& options = {});

  const std::string& sourceFile() const { return sourceFile_; }
  const CoordinateColumns& columns() const { return columns_; }
  int numRows() const { return static_cast<int>(time_.size()); }
  const std::vector<double>& rowTimes() const { return time_; }
  /// Rows × coordinates (ModelSpec order), SI.
  const Eigen::MatrixXd& q() const { return q_; }
  const Eigen::MatrixXd& u() const { return u_; }
  const Eigen::MatrixXd& udot() const { return udot_; }

  /// Row indices (see the header). InputError naming the file unless t0 ≤ t1 and the window
  /// overlaps the rows, or stepInterval < 1.
  std::vector<int> selectFrames(double t0, double t1, int stepInterval = 1) const;

 private:
  std::string sourceFile_;
  CoordinateColumns columns_;
  std::vector<double> time_;
  Eigen::MatrixXd q_, u_, udot_;
};

}  // namespace musco
