#pragma once
// Table: one OpenSim `.sto`/`.mot` file in memory (../shared/docs/opensim-formats.md §1).
//
//   time  ∈ R^N   (s), strictly increasing, possibly non-uniform;
//   data  ∈ R^{N×M}: row i is the frame at time[i], column j is labels[j];
//   labels: the M column labels, without the leading "time" label.
// Values are stored exactly as read: no unit conversion happens here (see labels.hpp for the
// degree → radian rule). `metadata` keeps every `key=value` header line in file order, the
// `version`, `nRows`, `nColumns` and `inDegrees` lines included (nRows/nColumns are never
// trusted: the data define the sizes).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace musco {

/// Which header a table file used.
enum class TableDialect {
  StorageV1,  ///< name line, version=1, nRows=, nColumns=, inDegrees=, free text
  StoV3,      ///< key=value lines only (DataType=double, version=3, OpenSimVersion=, ...)
  Legacy,     ///< no version line: SIMM .mot (name / datacolumns / datarows / range)
};

const char* toString(TableDialect dialect);

/// Step statistics of a time column: step_i = time[i+1] − time[i], i = 0 … N−2 (s).
struct TimeSampling {
  double minStep = 0.0;
  double maxStep = 0.0;
  double meanStep = 0.0;  ///< (time[N−1] − time[0]) / (N − 1)
};

struct Table {
  std::string name;        ///< the header's name line, if any
  std::string sourceFile;  ///< the file read (empty for tables built in memory)
  TableDialect dialect = TableDialect::StoV3;
  std::vector<std::pair<std::string, std::string>> metadata;  ///< header key=value, in order
  bool inDegrees = false;  ///< rotational coordinates are in degrees (header inDegrees=yes)

  std::vector<double> time;
  std::vector<std::string> labels;
  Eigen::MatrixXd data;

  Eigen::Index numRows() const { return static_cast<Eigen::Index>(time.size()); }
  Eigen::Index numColumns() const { return static_cast<Eigen::Index>(labels.size()); }

  /// Index of the column whose label equals `label` exactly, if any.
  std::optional<Eigen::Index> findColumn(const std::string& label) const;
  /// As findColumn, but throws InputError naming the file and the missing column.
  Eigen::Index columnIndex(const std::string& label) const;
  /// The column called `label` (throws as columnIndex).
  Eigen::VectorXd column(const std::string& label) const;

  /// The value of the first header line `key=value`, if present.
  std::optional<std::string> metadataValue(const std::string& key) const;

  /// Step statistics; requires at least 2 rows (all zero otherwise).
  TimeSampling sampling() const;
  /// (maxStep − minStep) ≤ relativeTolerance · meanStep. The default 1e-6 calls a 60 Hz file
  /// whose times are printed with 8 decimals uniform. A single row counts as uniform. This is
  /// a description for users; filtering applies OpenSim's own (much tighter) resampling rule.
  bool isUniform(double relativeTolerance = 1e-6) const;

  /// Throws musco::Error if the sizes of time, labels and data disagree.
  void checkConsistent() const;
};

}  // namespace musco
