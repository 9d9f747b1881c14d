// Which columns `musco compare` takes from the reference (compare/column_groups.hpp): the
// header's num_states/num_controls split of a solution file, whole-label patterns, `none`, and
// plain tables as one group.
#include "compare/column_groups.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "io/table_reader.hpp"

namespace musco {
namespace {

Table solutionTable(const std::string& states, const std::string& controls) {
  return parseTable("num_states=" + states + "\nnum_controls=" + controls +
                        "\nversion=3\nendheader\n"
                        "time\t/forceset/a/activation\t/jointset/j/q/value\t/forceset/a\t"
                        "/forceset/reserve_q\tlambda\n"
                        "0\t1\t2\t3\t4\t5\n1\t1\t2\t3\t4\t5\n",
                    "sol.sto");
}

std::string messageOf(const Table& t, const ColumnPatterns& p) {
  try {
    selectColumnGroups(t, p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ColumnGroups, SolutionHeaderSplitsStatesAndControlsInOrder) {
  const Table t = solutionTable("2", "2");
  const std::vector<ColumnGroup> g = selectColumnGroups(t, {});
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].name, "states");
  EXPECT_EQ(g[0].labels,
            (std::vector<std::string>{"/forceset/a/activation", "/jointset/j/q/value"}));
  EXPECT_EQ(g[1].name, "controls");
  EXPECT_EQ(g[1].labels, (std::vector<std::string>{"/forceset/a", "/forceset/reserve_q"}));
}

TEST(ColumnGroups, PatternsMatchWholeLabelsAndNoneSkipsAGroup) {
  const Table t = solutionTable("2", "2");
  ColumnPatterns p;
  p.states = ".*/activation";
  p.controls = "none";
  const std::vector<ColumnGroup> g = selectColumnGroups(t, p);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].labels, std::vector<std::string>{"/forceset/a/activation"});
  p.states = "activation";  // a part of the label is no match
  EXPECT_NE(messageOf(t, p).find("--states 'activation': matches none of the reference's 2 states"),
            std::string::npos)
      << messageOf(t, p);
  ColumnPatterns columns;
  columns.columns = "lambda|/forceset/a";
  const std::vector<ColumnGroup> c = selectColumnGroups(t, columns);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].labels, (std::vector<std::string>{"/forceset/a", "lambda"}));
}

TEST(ColumnGroups, PlainTableIsOneGroupAndMalformedCountsAreNamed) {
  const Table plain = parseTable("version=3\nendheader\ntime\tx\ty\n0\t1\t2\n1\t1\t2\n", "id.sto");
  const std::vector<ColumnGroup> g = selectColumnGroups(plain, {});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].name, "columns");
  EXPECT_EQ(g[0].labels, (std::vector<std::string>{"x", "y"}));
  ColumnPatterns states;
  states.states = ".*";
  EXPECT_NE(messageOf(plain, states).find("id.sto: the reference has no num_states"),
            std::string::npos);
  EXPECT_NE(
      messageOf(solutionTable("x", "2"), {}).find("sol.sto: header num_states: expected a count"),
      std::string::npos);
  EXPECT_NE(
      messageOf(solutionTable("4", "2"), {}).find("num_states + num_controls: 6 exceeds the 5"),
      std::string::npos)
      << messageOf(solutionTable("4", "2"), {});
}

}  // namespace
}  // namespace musco
