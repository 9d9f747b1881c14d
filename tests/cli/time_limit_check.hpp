#pragma once
// The outcome every command owes a solve stopped by a wall-clock limit already passed at
// Ipopt's first iteration (`--max-time 1e-9`, `[solver] max-time = 1e-9`): exit 1, the status
// in the summary and the message (naming `option`), and the iterate written with success=false.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/table_reader.hpp"
#include "run_musco.hpp"

namespace musco::test {

inline void expectStoppedAtTheTimeLimit(const MuscoRun& run, const std::string& solution,
                                        const std::string& option) {
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("ipopt: Maximum_WallTime_Exceeded (FAILED), 0 iterations"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.err.find("error: the solve did not succeed (Maximum_WallTime_Exceeded); the last "
                         "iterate was written with success=false\nthe wall-clock time limit of "
                         "1e-09 s (" +
                         option + ") was reached after 0 iterations"),
            std::string::npos)
      << run.err;
  ASSERT_TRUE(std::filesystem::exists(solution));
  const Table t = readTable(solution);
  EXPECT_EQ(t.metadataValue("success").value_or(""), "false");
  EXPECT_EQ(t.metadataValue("status").value_or(""), "Maximum_WallTime_Exceeded");
}

}  // namespace musco::test
