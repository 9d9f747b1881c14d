#include "io/table_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "io_test_util.hpp"

namespace musco {
namespace {

using test::TempDir;

// Every .sto/.mot under data/: the reader's row count, width, time range and last row agree
// with an independent line count of the file.
TEST(TableReader, ReadsEverySampleTable) {
  const std::vector<std::string> files = test::sampleTables();
  EXPECT_GE(files.size(), 15u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const Table table = readTable(path);
    const test::RawTableFacts raw = test::rawTableFacts(path);
    std::cout << path << ": " << table.numRows() << " rows x " << table.numColumns()
              << " columns, t = " << table.time.front() << " .. " << table.time.back() << " ("
              << toString(table.dialect) << ")\n";
    EXPECT_EQ(table.numRows(), raw.rows);
    EXPECT_EQ(table.numColumns() + 1, raw.labels);
    EXPECT_EQ(table.data.rows(), raw.rows);
    EXPECT_EQ(table.data.cols(), raw.labels - 1);
    EXPECT_EQ(table.time.front(), raw.firstTime);
    EXPECT_EQ(table.time.back(), raw.lastTime);
    ASSERT_EQ(static_cast<Eigen::Index>(raw.lastRow.size()), table.numColumns() + 1);
    for (Eigen::Index j = 0; j < table.numColumns(); ++j)
      EXPECT_EQ(table.data(table.numRows() - 1, j),
                std::strtod(raw.lastRow[static_cast<size_t>(j + 1)].c_str(), nullptr));
    for (const std::string& label : table.labels) {
      EXPECT_FALSE(label.empty());
      EXPECT_EQ(label.find_first_of(" \t\r"), std::string::npos) << label;
    }
  }
}

TEST(TableReader, HeaderDialects) {
  const Table ik = readTable(test::sourcePath("data/gait10dof18musc/subject01_walk_IK.mot"));
  EXPECT_EQ(ik.dialect, TableDialect::StorageV1);
  EXPECT_EQ(ik.name, "Coordinates");
  EXPECT_TRUE(ik.inDegrees);
  EXPECT_EQ(ik.metadataValue("nRows").value_or(""), "151");
  EXPECT_EQ(ik.labels.front(), "pelvis_tilt");

  const Table v3 = readTable(test::sourcePath(
      "data/rajagopal18/reference/std_testGeometryPathWrapping_subject_walk_armless_muscle_"
      "lengths.sto"));
  EXPECT_EQ(v3.dialect, TableDialect::StoV3);
  EXPECT_FALSE(v3.inDegrees);
  EXPECT_EQ(v3.metadataValue("DataType").value_or(""), "double");
  EXPECT_EQ(v3.labels.front(), "/forceset/bifemsh_r|length");

  const Table simm = readTable(test::sourcePath(
      "data/gait10dof18musc/reference/static_optimization/subject01_walk1_grf.mot"));
  EXPECT_EQ(simm.dialect, TableDialect::Legacy);
  EXPECT_EQ(simm.name, "subject01_walk1_grf.mot");
  EXPECT_TRUE(simm.inDegrees);  // OpenSim assumes degrees without a version line
  EXPECT_EQ(simm.metadataValue("range").value_or(""), "0.000000 15.013300");
  EXPECT_EQ(simm.labels.front(), "ground_force_vx");  // space-padded label line
}

TEST(TableReader, FreeTextAfterTheVersionLineIsNotAKeyword) {
  TempDir dir;
  const Table t = readTable(
      dir.write("free.sto",
                "Trial 3\nversion=1\nname of the subject: S1\nrange of motion\nendheader\n"
                "time\ta\n0\t1\n"));
  EXPECT_EQ(t.name, "Trial 3");
  EXPECT_EQ(t.dialect, TableDialect::StorageV1);
  EXPECT_FALSE(t.metadataValue("range"));
  EXPECT_FALSE(t.inDegrees);  // a versioned header without inDegrees: radians
}

TEST(TableReader, CrlfAndBlankLinesAndPaddedValues) {
  TempDir dir;
  const std::string path = dir.write(
      "crlf.sto",
      "Name\r\nversion=1\r\nnRows=99\r\ninDegrees=no\r\n\r\n  endheader  \r\ntime\ta\tb\t\r\n"
      "0\t1\t2\r\n\r\n  0.5   +3e0  -4 \r\n1\tnan\t6\r\n");
  const Table t = readTable(path);
  EXPECT_EQ(t.numRows(), 3);
  ASSERT_EQ(t.labels, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(t.time, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(t.data(1, 0), 3.0);
  EXPECT_EQ(t.data(1, 1), -4.0);
  EXPECT_TRUE(std::isnan(t.data(2, 0)));
  EXPECT_FALSE(t.inDegrees);
}

TEST(TableReader, ExactRepeatOfTheLastRowIsDropped) {
  TempDir dir;
  const Table t =
      readTable(dir.write("rep.sto", "version=1\nendheader\ntime\ta\n0.1\t1\n0.2\t2\n0.20\t2.0\n"));
  EXPECT_EQ(t.numRows(), 2);
  EXPECT_EQ(t.time.back(), 0.2);
}

TEST(TableReader, NonUniformTimeIsAccepted) {
  TempDir dir;
  const Table t = readTable(
      dir.write("nu.sto", "version=3\nendheader\ntime\tx\n0\t0\n0.1\t1\n0.3\t2\n0.35\t3\n"));
  EXPECT_FALSE(t.isUniform());
  const TimeSampling s = t.sampling();
  EXPECT_DOUBLE_EQ(s.minStep, 0.05);
  EXPECT_DOUBLE_EQ(s.maxStep, 0.2);
  const Table u =
      readTable(dir.write("u.sto", "version=3\nendheader\ntime\tx\n0\t0\n0.1\t1\n0.2\t2\n"));
  EXPECT_TRUE(u.isUniform());
}

TEST(TableReader, ColumnLookup) {
  TempDir dir;
  const Table t = readTable(dir.write("c.sto", "version=3\nendheader\ntime\ta\tb\n0\t1\t2\n"));
  EXPECT_EQ(t.findColumn("b").value_or(-1), 1);
  EXPECT_FALSE(t.findColumn("c"));
  EXPECT_EQ(t.column("b")(0), 2.0);
  EXPECT_INPUT_ERROR(t.columnIndex("c"), {"c.sto", "no column labelled 'c'"});
}

TEST(TableReader, BadInput) {
  TempDir dir;
  EXPECT_INPUT_ERROR(readTable(dir.file("absent.sto")), {"absent.sto", "table file not found"});
  EXPECT_INPUT_ERROR(readTable(dir.write("noend.sto", "version=1\ntime\ta\n0\t1\n")),
                     {"noend.sto", "no 'endheader' line"});
  EXPECT_INPUT_ERROR(readTable(dir.write("nolabels.sto", "version=1\nendheader\n")),
                     {"nolabels.sto:2:", "no column label line after endheader"});
  EXPECT_INPUT_ERROR(readTable(dir.write("numbers.sto", "version=1\nendheader\n0\t1\n")),
                     {"numbers.sto:3:", "expected the column label line", "a row of numbers"});
  EXPECT_INPUT_ERROR(
      readTable(dir.write("ragged.sto", "version=1\nendheader\ntime\ta\tb\n0\t1\t2\n1\t2\n")),
      {"ragged.sto:5:", "expected 3 values (one per column label), found 2"});
  EXPECT_INPUT_ERROR(
      readTable(dir.write("text.sto", "version=1\nendheader\ntime\ta\tb\n0\t1\tabc\n")),
      {"text.sto:4:", "column 'b': expected a number, found 'abc'"});
  EXPECT_INPUT_ERROR(
      readTable(dir.write("time.sto", "version=1\nendheader\ntime\ta\n0\t1\n0.2\t1\n0.1\t2\n")),
      {"time.sto:6:", "time 0.1 is not after the previous row's time 0.2 (line 5)"});
  EXPECT_INPUT_ERROR(
      readTable(dir.write("same.sto", "version=1\nendheader\ntime\ta\n0.2\t1\n0.2\t2\n")),
      {"same.sto:5:", "time 0.2 is not after the previous row's time 0.2"});
  EXPECT_INPUT_ERROR(
      readTable(dir.write("dup.sto", "version=1\nendheader\ntime\ta\tb\ta\n0\t1\t2\t3\n")),
      {"dup.sto:3:", "duplicate column label 'a' (columns 2 and 4)"});
  EXPECT_INPUT_ERROR(readTable(dir.write("empty.sto", "version=1\nendheader\ntime\ta\n\n")),
                     {"empty.sto:3:", "no data rows"});
  EXPECT_INPUT_ERROR(
      readTable(dir.write("deg.sto", "version=1\ninDegrees=maybe\nendheader\ntime\ta\n0\t1\n")),
      {"deg.sto:2:", "inDegrees: expected yes or no, found 'maybe'"});
  EXPECT_INPUT_ERROR(
      readTable(dir.write("emptylabel.sto", "version=1\nendheader\ntime\t\tb\n0\t1\t2\n")),
      {"emptylabel.sto:3:", "column 2 has an empty label"});
  EXPECT_INPUT_ERROR(readTable(dir.write("inf.sto", "version=1\nendheader\ntime\ta\ninf\t1\n")),
                     {"inf.sto:4:", "time: expected a finite number"});
  std::filesystem::create_directory(dir.file("folder.sto"));
  EXPECT_INPUT_ERROR(readTable(dir.file("folder.sto")), {"folder.sto", "found a folder"});
}

}  // namespace
}  // namespace musco
