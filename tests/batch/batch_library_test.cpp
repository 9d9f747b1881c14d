// The batch library's pieces that the command tests see only through files: the summary's CSV
// round trip (quoting), the input hash (FNV-1a's published vectors; an ExternalLoads file's data
// file counts) and the shards of dependency groups.
#include <gtest/gtest.h>

#include <fstream>

#include "../io/io_test_util.hpp"
#include "batch/job_hash.hpp"
#include "batch/job_record.hpp"
#include "batch/shards.hpp"

namespace musco::test {
namespace {

using namespace musco::batch;

TEST(BatchLibrary, SummaryCsvRoundTripsQuotedFieldsAndEmptyFigures) {
  JobRecord a;
  a.name = "s01-walk1-inverse";
  a.command = "inverse";
  a.status = "failed";
  a.exitCode = 1;
  a.objective = 3.672517385804367;
  a.iterations = 15;
  a.wallSeconds = 1.25;
  a.worstResidual = 1.687538997430238e-14;
  a.largestReserve = 55.42928684399476;
  a.verify = "fail";
  a.peakRssKb = 32256;  // 31.5 MB: a round trip of the one-decimal MB column
  a.outputs = {"/r/a/solution.sto", "/r/a/outputs,v2.sto"};
  a.message = "error: file \"x, y.mot\" not found\nsecond line";
  JobRecord b;
  b.name = "s01-walk1-report";
  b.command = "report";
  b.status = "blocked";
  b.message = "job 's01-walk1-inverse' failed";
  TempDir dir;
  const std::string path = dir.write("summary.csv", formatSummaryCsv({a, b}));
  const std::vector<JobRecord> back = readSummaryCsv(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].name, a.name);
  EXPECT_EQ(back[0].status, "failed");
  EXPECT_EQ(back[0].exitCode, 1);
  EXPECT_EQ(*back[0].objective, *a.objective);  // shortest round-trip text
  EXPECT_EQ(*back[0].iterations, 15);
  EXPECT_EQ(*back[0].worstResidual, *a.worstResidual);
  EXPECT_EQ(*back[0].largestReserve, *a.largestReserve);
  EXPECT_EQ(back[0].verify, "fail");
  EXPECT_EQ(back[0].peakRssKb, a.peakRssKb);
  EXPECT_EQ(back[0].outputs, a.outputs);
  EXPECT_EQ(back[0].message, a.message);
  EXPECT_EQ(back[1].exitCode, -1);
  EXPECT_FALSE(back[1].objective || back[1].iterations || back[1].worstResidual);
  EXPECT_EQ(back[1].message, b.message);
  EXPECT_EQ(formatSummaryCsv(back), formatSummaryCsv({a, b}));  // --collect rewrites it as is
}

TEST(BatchLibrary, MalformedSummaryNamesItsLine) {
  TempDir dir;
  const std::string path = dir.write("s.csv", formatSummaryCsv({}) + "a,b,c\n");
  try {
    readSummaryCsv(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2: 3 fields, expected 13"), std::string::npos)
        << e.what();
  }
}

TEST(BatchLibrary, Fnv1aMatchesThePublishedVectors) {
  // Fowler–Noll–Vo test vectors (FNV-1a, 64 bits).
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a("foobar"), 0x85944171f73967e8ull);
}

TEST(BatchLibrary, JobHashFollowsAnExternalLoadsDataFile) {
  TempDir dir;
  dir.write("grf.mot", "forces\nendheader\ntime\tfx\n0\t1\n");
  const std::string xml =
      dir.write("loads.xml", "<ExternalLoads><datafile> grf.mot </datafile></ExternalLoads>\n");
  Job job;
  job.name = "a";
  job.command = "id";
  job.arguments = {{"external-loads", xml, ArgumentKind::InputPath},
                   {"output", "id.sto", ArgumentKind::Output}};
  const std::string before = hashJob(job, "0.1.0");
  EXPECT_EQ(hashJob(job, "0.1.0"), before);
  EXPECT_NE(hashJob(job, "0.1.1"), before);  // a new musco reruns everything
  dir.write("grf.mot", "forces\nendheader\ntime\tfx\n0\t2\n");
  const std::string changed = hashJob(job, "0.1.0");
  EXPECT_NE(changed, before);
  job.arguments[1].value = "other.sto";
  EXPECT_NE(hashJob(job, "0.1.0"), changed);
  job.arguments[1].value = "id.sto";
  job.arguments[0].kind = ArgumentKind::Value;  // a value, not a file: its content is not read
  const std::string asValue = hashJob(job, "0.1.0");
  dir.write("grf.mot", "forces\nendheader\ntime\tfx\n0\t3\n");
  EXPECT_EQ(hashJob(job, "0.1.0"), asValue);
}

TEST(BatchLibrary, ShardsDealDependencyGroupsInTurn) {
  // 0 ← 3, 1, 2 ← 4 ← 5, 6: groups {0,3}, {1}, {2,4,5}, {6}.
  std::vector<Job> jobs(7);
  jobs[3].dependencies = {0};
  jobs[4].dependencies = {2};
  jobs[5].dependencies = {4};
  const auto groups = dependencyGroups(jobs);
  ASSERT_EQ(groups.size(), 4u);
  EXPECT_EQ(groups[0], (std::vector<int>{0, 3}));
  EXPECT_EQ(groups[2], (std::vector<int>{2, 4, 5}));
  EXPECT_EQ(shardJobs(jobs, 1, 2), (std::vector<int>{0, 2, 3, 4, 5}));
  EXPECT_EQ(shardJobs(jobs, 2, 2), (std::vector<int>{1, 6}));
  EXPECT_EQ(shardJobs(jobs, 4, 5), (std::vector<int>{6}));
  EXPECT_TRUE(shardJobs(jobs, 5, 5).empty());
}

}  // namespace
}  // namespace musco::test
