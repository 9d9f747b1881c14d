#include "io/table_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "io/table_reader.hpp"
#include "io_test_util.hpp"

namespace musco {
namespace {

using test::TempDir;

Table smallTable() {
  Table t;
  t.name = "Results";
  t.inDegrees = true;
  t.metadata = {{"version", "1"}, {"nRows", "999"}, {"objective", "0.125"}, {"status", "ok"}};
  t.time = {0.0, 0.1, 0.30000000000000004, 1.0 / 3.0};
  t.labels = {"/jointset/hip_r/hip_flexion_r/value", "/forceset/soleus_r|length", "x"};
  t.data.resize(4, 3);
  t.data << 1.0 / 7.0, -2.5e-300, 1e300,  //
      M_PI, 0.0, -0.0,                    //
      123456789.123456789, 1e-17, 42.0,   //
      -1.0 / 3.0, 2.0, 5e-324;
  return t;
}

TEST(TableWriter, RoundTripIsExact) {
  TempDir dir;
  const Table t = smallTable();
  const std::string path = dir.file("out.sto");
  writeTable(path, t);
  const Table r = readTable(path);
  EXPECT_EQ(r.dialect, TableDialect::StoV3);
  EXPECT_EQ(r.name, t.name);
  EXPECT_TRUE(r.inDegrees);
  EXPECT_EQ(r.labels, t.labels);
  EXPECT_EQ(r.time, t.time);
  ASSERT_EQ(r.data.rows(), t.data.rows());
  ASSERT_EQ(r.data.cols(), t.data.cols());
  double maxDiff = 0.0;
  for (Eigen::Index i = 0; i < t.data.rows(); ++i)
    for (Eigen::Index j = 0; j < t.data.cols(); ++j) {
      EXPECT_EQ(r.data(i, j), t.data(i, j)) << i << "," << j;
      maxDiff = std::max(maxDiff, std::abs(r.data(i, j) - t.data(i, j)));
    }
  std::cout << "round trip max |diff| = " << maxDiff << "\n";
  EXPECT_EQ(r.metadataValue("objective").value_or(""), "0.125");
  EXPECT_EQ(r.metadataValue("status").value_or(""), "ok");
  EXPECT_EQ(r.metadataValue("version").value_or(""), "3");
  EXPECT_FALSE(r.metadataValue("nRows"));
}

TEST(TableWriter, HeaderIsStoVersion3) {
  const std::string text = formatTable(smallTable());
  const std::string header = text.substr(0, text.find("endheader"));
  EXPECT_EQ(
      header.rfind("Results\nDataType=double\nversion=3\nOpenSimVersion=4.5\ninDegrees=yes\n", 0),
      0u)
      << header;
  EXPECT_EQ(std::count(header.begin(), header.end(), '='), 7) << header;
  EXPECT_NE(text.find("endheader\ntime\t/jointset/hip_r/hip_flexion_r/value\t"), std::string::npos);
  EXPECT_NE(text.find("\n0.1\t3.141592653589793\t0\t-0\n"), std::string::npos) << text;
}

TEST(TableWriter, RoundTripOfASampleFile) {
  TempDir dir;
  const Table t = readTable(test::sourcePath("data/rajagopal18/subject_walk_armless_grfs.mot"));
  writeTable(dir.file("grf.sto"), t);
  const Table r = readTable(dir.file("grf.sto"));
  EXPECT_EQ(r.labels, t.labels);
  EXPECT_EQ(r.time, t.time);
  EXPECT_TRUE(r.data == t.data);
  std::cout << "rewrote " << r.numRows() << " rows x " << r.numColumns() << " columns\n";
}

TEST(TableWriter, FailuresLeaveNoPartialOutputAndNeverClobber) {
  TempDir dir;
  const std::string existing = dir.write("keep.sto", "user data\n");

  Table ragged = smallTable();
  ragged.labels.pop_back();
  EXPECT_THROW(writeTable(existing, ragged), Error);
  Table tabbed = smallTable();
  tabbed.labels[0] = "a\tb";
  EXPECT_THROW(writeTable(existing, tabbed), Error);
  Table backwards = smallTable();
  backwards.time[2] = backwards.time[1];
  EXPECT_THROW(writeTable(existing, backwards), Error);
  EXPECT_EQ(test::slurp(existing), "user data\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.sto"});

  EXPECT_INPUT_ERROR(writeTable(dir.file("missing/out.sto"), smallTable()),
                     {"missing/out.sto", "does not exist"});
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing")));
  std::filesystem::create_directory(dir.file("folder.sto"));
  EXPECT_INPUT_ERROR(writeTable(dir.file("folder.sto"), smallTable()), {"found a folder"});

  writeTable(existing, smallTable());  // a good table replaces the file
  EXPECT_EQ(readTable(existing).numRows(), 4);
  auto names = dir.entries();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"folder.sto", "keep.sto"}));
}

}  // namespace
}  // namespace musco
