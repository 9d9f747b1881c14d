#pragma once
// A solution table against a reference table, column by column, by Moco's criterion
// (MocoTrajectory::compareContinuousVariablesRMS, signal/trajectory_rms.hpp). For a group G of C
// columns y_c (solution) and ŷ_c (reference), each splined per column as GCVSplineSet does and
// counted as 0 outside its own time range,
//   RMS_G = sqrt( ∫_{t_a}^{t_b} Σ_{c∈G} (y_c(t) − ŷ_c(t))² dt / ((t_b − t_a)·C) ),
// t_a, t_b the earliest start and latest end of the two tables; a column alone is the same with
// C = 1 (so RMS_G² is the mean of its columns' RMS²). The largest difference of a column,
//   max_c = max_t |y_c(t) − ŷ_c(t)|,
// is taken over the rows of both tables that lie where both are defined (the overlap of the two
// time ranges), each table interpolated there by the same splines. Columns are matched by label;
// the two time grids may differ. Units: those of the columns.
#include <string>
#include <vector>

#include "compare/column_groups.hpp"
#include "io/table.hpp"

namespace musco {

struct ColumnDifference {
  std::string label;
  std::string group;
  double rms = 0.0;
  double max = 0.0;
  double maxTime = 0.0;  ///< where max is reached (s)
};

struct GroupDifference {
  ColumnGroup group;
  double rms = 0.0;   ///< Moco's criterion over the group's columns
  double max = 0.0;   ///< the largest of its columns' max
  std::string worst;  ///< the column of largest RMS
};

struct TableComparison {
  std::string solutionFile, referenceFile;
  double solutionStart = 0, solutionEnd = 0, referenceStart = 0, referenceEnd = 0;
  int solutionRows = 0, referenceRows = 0;
  std::vector<GroupDifference> groups;
  std::vector<ColumnDifference> columns;  ///< every compared column, by group, reference order
  int solutionOnlyColumns = 0;            ///< solution columns no group compared
};

/// Throws InputError naming the file and column when a reference column is missing from the
/// solution or not finite, when the two tables' time ranges do not overlap, a table has fewer
/// than 2 rows, or one table is in degrees and the other not.
TableComparison compareTables(const Table& solution, const Table& reference,
                              const std::vector<ColumnGroup>& groups);

}  // namespace musco
