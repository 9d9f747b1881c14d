// Hostile kinematics tables given to `musco id` with the tiny model (hostile_case.hpp): empty,
// binary, truncated at each structural point, a 10^6-column header, a 10^8-row claim, NaN and
// infinite cells, times out of order, numbers out of range, missing and extra columns.
#include <string>

#include "hostile_case.hpp"
#include "hostile_inputs.hpp"
#include "run_musco.hpp"

namespace musco::test {
namespace {

const char* const kId =
    "id --model {dir}/model.osim --kinematics {dir}/q.sto --output {dir}/out.sto";

std::string binaryGarbage(size_t size) {
  std::string bytes(size, '\0');
  unsigned state = 12345u;
  for (char& c : bytes) {
    state = state * 1103515245u + 12345u;
    c = static_cast<char>(state >> 16);
  }
  return bytes;
}

/// The kinematics with the data cell of `time` in `column` (1 = q1, 2 = q2) set to `value`.
std::string withCell(const std::string& time, int column, const std::string& value) {
  std::string text = hostileKinematics();
  const size_t row = text.find("\n" + time + "\t") + 1;
  size_t begin = row;
  for (int k = 0; k < column; ++k) begin = text.find('\t', begin) + 1;
  const size_t end = text.find_first_of("\t\n", begin);
  return text.replace(begin, end - begin, value);
}

std::string manyLabels(size_t count, const std::string& first = "time") {
  std::string labels = first;
  labels.reserve(count * 9);
  for (size_t k = 0; k < count; ++k) labels += "\tc" + std::to_string(k);
  return labels + "\n";
}

HostileCase tableCase(std::string name, std::string table, bool line,
                      std::vector<std::string> mentions) {
  return {std::move(name),
          {{"model.osim", kHostileModel}, {"q.sto", std::move(table)}},
          kId,
          "{dir}/q.sto",
          line,
          std::move(mentions)};
}

std::vector<HostileCase> tableCases() {
  const std::string good = hostileKinematics();
  const std::string header = kinematicsHeader(21);
  std::string lastRowCut = good.substr(0, good.rfind('\t') + 3);  // "0.20\t<q1>\t-0"
  lastRowCut.pop_back();
  std::string millionAllRows = "wide\nendheader\n" + manyLabels(1000000, "time\tq1\tq2");
  for (size_t k = 0; k <= 1000002; ++k) millionAllRows += k ? "\t0" : "0";
  millionAllRows += "\n";
  return {
      tableCase("Empty", "", false, {"endheader"}),
      tableCase("BinaryGarbage", binaryGarbage(4096), false, {"endheader"}),
      tableCase("Utf16", std::string("\xFF\xFE", 2) + binaryGarbage(64), false, {"endheader"}),
      tableCase("CutInHeader", header.substr(0, header.find("endheader") + 3), false,
                {"endheader"}),
      tableCase("CutAfterEndheader", header.substr(0, header.find("time")), true,
                {"no column label line"}),
      tableCase("CutAfterLabels", header, true, {"no data rows"}),
      tableCase("CutMidRow", good.substr(0, good.rfind('\t')), true, {"expected 3 values"}),
      tableCase("CutMidNumber", lastRowCut.substr(0, lastRowCut.size() - 1) + "e\n", true,
                {"column 'q2'", "expected a number"}),
      tableCase("MillionColumnHeader", "wide\nendheader\n" + manyLabels(1000000) + "0 1 2\n", true,
                {"expected 1000001 values"}),
      tableCase("MillionColumns", millionAllRows, false, {"match no coordinate", "999980 more"}),
      tableCase("HundredMillionRowsClaimed",
                "big\nversion=1\nnRows=100000000\nnColumns=3\nendheader\ntime\tq1\tq2\n", true,
                {"no data rows"}),
      tableCase("NaNCell", withCell("0.05", 1, "nan"), false,
                {"column 'q1'", "time 0.05", "finite"}),
      tableCase("NaNCellUppercase", withCell("0.07", 2, "NaN"), false,
                {"column 'q2'", "time 0.07", "finite"}),
      tableCase("InfCell", withCell("0.10", 2, "inf"), false, {"column 'q2'", "time 0.1"}),
      tableCase("NegativeInfCell", withCell("0.12", 1, "-Infinity"), false,
                {"column 'q1'", "time 0.12"}),
      tableCase("NaNTime", withCell("0.03", 0, "nan"), true, {"time", "finite"}),
      tableCase("OutOfRangeNumber", withCell("0.04", 1, "1e400"), true,
                {"column 'q1'", "expected a number", "1e400"}),
      tableCase("HugeCoordinate", withCell("0.04", 1, "1e290"), false,
                {"column 'q1'", "time 0.04", "1e+290"}),
      tableCase("NonMonotonicTime", withCell("0.06", 0, "0.045"), true,
                {"time 0.045 is not after"}),
      tableCase("DuplicateTime", withCell("0.06", 0, "0.05"), true, {"time 0.05 is not after"}),
      tableCase("NoTimeLabel", replaced(good, "time\tq1", "t\tq1"), true, {"'time'"}),
      tableCase("DuplicateLabel", replaced(good, "\tq2\n", "\tq1\n"), true,
                {"duplicate column label 'q1'"}),
      tableCase("BadInDegrees", replaced(good, "inDegrees=no", "inDegrees=maybe"), true,
                {"inDegrees"}),
      tableCase("MissingCoordinateColumn", replaced(good, "\tq2\n", "\tq7\n"), false,
                {"no column for coordinate 'q2'"}),
  };
}

INSTANTIATE_TEST_SUITE_P(Tables, Hostile, testing::ValuesIn(tableCases()), hostileName);

// The row count a Storage header claims is never trusted: 10^8 claimed, 21 read, nothing
// allocated for the claim.
TEST(HostileTables, RowCountClaimIsIgnored) {
  TempDir dir;
  const std::string path =
      dir.write("q.sto", replaced(hostileKinematics(), "nRows=21", "nRows=100000000"));
  const MuscoRun run = runMusco("info " + path);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("rows:      21"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace musco::test
