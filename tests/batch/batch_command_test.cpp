// `musco batch`: a broken job does not stop the others, reruns retry only what failed or
// changed, a killed batch leaves no half result, shards partition the jobs and --collect merges
// them, and bad manifests are refused (exit 2) naming the file, the line and the key.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "batch_test_util.hpp"
#include "io/table.hpp"
#include "io/table_reader.hpp"

namespace musco::test {
namespace {

namespace fs = std::filesystem;

std::string batchArgs(const std::string& manifest, const std::string& extra = "") {
  return "batch " + manifest + " --quiet " + extra;
}

TEST(BatchCommand, BrokenJobFinishesTheOthersAndTheRerunRetriesOnlyIt) {
  TempDir dir;
  const std::string kinematics = dir.file("late_trial_ik.mot");  // created after the first run
  const std::string manifest =
      dir.write("batch.toml", "jobs = 2\n" + idJob("id-a", 0.6, 0.7) + idJob("id-b", 0.7, 0.8) +
                                  "[[job]]\nname = \"late\"\ncommand = \"id\"\nmodel = \"" +
                                  gaitModel() + "\"\nkinematics = \"late_trial_ik.mot\"\n\n" +
                                  idJob("after-late", 0.8, 0.9, "after = \"late\""));
  const MuscoRun first = runMusco(batchArgs(manifest));
  EXPECT_EQ(first.exitCode, 1) << first.out << first.err;
  const std::string summary = dir.file("results/summary.csv");
  auto rows = summaryByJob(summary);
  ASSERT_EQ(rows.size(), 4u) << first.out;
  EXPECT_EQ(rows["id-a"].status, "done");
  EXPECT_EQ(rows["id-b"].status, "done");
  EXPECT_EQ(rows["late"].status, "failed");
  EXPECT_EQ(rows["late"].exitCode, 2);
  EXPECT_NE(rows["late"].message.find("late_trial_ik.mot"), std::string::npos)
      << rows["late"].message;
  EXPECT_EQ(rows["after-late"].status, "blocked");
  EXPECT_EQ(rows["after-late"].message, "job 'late' failed");
  EXPECT_TRUE(fs::exists(dir.file("results/late.failed/stderr.txt")));
  EXPECT_FALSE(fs::exists(dir.file("results/late")));
  EXPECT_FALSE(fs::exists(dir.file("results/after-late")));
  ASSERT_EQ(rows["id-a"].outputs.size(), 1u);
  EXPECT_EQ(rows["id-a"].outputs[0], dir.file("results/id-a/id.sto"));
  const auto stampTime = fs::last_write_time(dir.file("results/id-a/batch-job.json"));
  const std::string idA = slurp(dir.file("results/id-a/id.sto"));

  fs::copy_file(gaitKinematics(), kinematics);
  const MuscoRun second = runMusco(batchArgs(manifest));
  EXPECT_EQ(second.exitCode, 0) << second.out << second.err;
  rows = summaryByJob(summary);
  EXPECT_EQ(rows["id-a"].status, "up-to-date");
  EXPECT_EQ(rows["id-b"].status, "up-to-date");
  EXPECT_EQ(rows["late"].status, "done");
  EXPECT_EQ(rows["after-late"].status, "done");
  EXPECT_EQ(fs::last_write_time(dir.file("results/id-a/batch-job.json")), stampTime);
  EXPECT_EQ(slurp(dir.file("results/id-a/id.sto")), idA);
  EXPECT_FALSE(fs::exists(dir.file("results/late.failed")));  // superseded by the success
  EXPECT_EQ(summaryOrder(summary),
            (std::vector<std::string>{"id-a", "id-b", "late", "after-late"}));
}

TEST(BatchCommand, ChangedOptionOrInputFileRerunsOnlyThoseJobs) {
  TempDir dir;
  const std::string kinematics = dir.file("trial.mot");
  fs::copy_file(gaitKinematics(), kinematics);
  const auto write = [&](double t1) {
    return dir.write("batch.toml", idJob("fixed", 0.6, 0.7) +
                                       "[[job]]\nname = \"own-file\"\ncommand = \"id\"\n"
                                       "model = \"" +
                                       gaitModel() +
                                       "\"\nkinematics = \"trial.mot\"\nt0 = 0.6\nt1 = 0.7\n\n" +
                                       idJob("window", 0.6, t1));
  };
  std::string manifest = write(0.7);
  ASSERT_EQ(runMusco(batchArgs(manifest)).exitCode, 0);
  const std::string summary = dir.file("results/summary.csv");

  manifest = write(0.75);  // the option changed: that job only
  ASSERT_EQ(runMusco(batchArgs(manifest)).exitCode, 0);
  auto rows = summaryByJob(summary);
  EXPECT_EQ(rows["fixed"].status, "up-to-date");
  EXPECT_EQ(rows["own-file"].status, "up-to-date");
  EXPECT_EQ(rows["window"].status, "done");
  EXPECT_NEAR(readTable(dir.file("results/window/id.sto")).time.back(), 0.75, 1e-9);

  // The input file's content changed (one more blank line, same name): the job reading it reruns.
  std::ofstream(kinematics, std::ios::binary) << slurp(gaitKinematics()) << "\n";
  ASSERT_EQ(runMusco(batchArgs(manifest)).exitCode, 0);
  rows = summaryByJob(summary);
  EXPECT_EQ(rows["fixed"].status, "up-to-date");
  EXPECT_EQ(rows["own-file"].status, "done");
  EXPECT_EQ(rows["window"].status, "up-to-date");

  // An output deleted by hand: its job runs again.
  fs::remove(dir.file("results/fixed/id.sto"));
  ASSERT_EQ(runMusco(batchArgs(manifest)).exitCode, 0);
  EXPECT_EQ(summaryByJob(summary)["fixed"].status, "done");
}

/// The gait10dof18musc inverse example on 0.62–t1 s: a fraction of a second for the default
/// 0.82, above a second for the example's whole cycle (t1 = 1.85).
std::string inverseJob(const std::string& name, double t1 = 0.82) {
  return "[[job]]\nname = \"" + name + "\"\ncommand = \"inverse\"\nsetup = \"" +
         sourcePath("examples/gait10dof18musc_inverse.toml") +
         "\"\nt0 = 0.62\nt1 = " + std::to_string(t1) + "\n\n";
}

TEST(BatchCommand, InverseVerifyReportChainFillsTheSummaryFromTheFilesTheCommandsWrite) {
  TempDir dir;
  const std::string setup = sourcePath("examples/gait10dof18musc_inverse.toml");
  const std::string manifest = dir.write(
      "batch.toml", inverseJob("inv") +
                        "[[job]]\nname = \"check\"\ncommand = \"verify\"\nsetup = \"" + setup +
                        "\"\nt0 = 0.62\nt1 = 0.82\nsolution = \"@inv/solution.sto\"\n\n"
                        "[[job]]\nname = \"page\"\ncommand = \"report\"\n"
                        "solution = \"@inv/solution.sto\"\noutputs = \"@inv/outputs.sto\"\n"
                        "verify = \"@check/verify.json\"\n");
  const MuscoRun run = runMusco(batchArgs(manifest, "--jobs 2"));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  auto rows = summaryByJob(dir.file("results/summary.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const batch::JobRecord& inv = rows["inv"];
  EXPECT_EQ(inv.status, "done");
  EXPECT_EQ(inv.exitCode, 0);
  const Table solution = readTable(dir.file("results/inv/solution.sto"));
  ASSERT_TRUE(inv.objective && inv.iterations);
  EXPECT_EQ(*inv.objective, std::stod(*solution.metadataValue("objective")));
  EXPECT_EQ(*inv.iterations, std::stol(*solution.metadataValue("num_iterations")));
  // The worst residual and the largest reserve, recomputed from the outputs table.
  const Table outputs = readTable(dir.file("results/inv/outputs.sto"));
  double residual = 0, reserve = 0;
  int residualColumns = 0, reserveColumns = 0;
  for (Eigen::Index c = 0; c < outputs.numColumns(); ++c) {
    const std::string& label = outputs.labels[c];
    const double largest = outputs.data.col(c).cwiseAbs().maxCoeff();
    if (label.find("|force_balance_residual") != std::string::npos) {
      residual = std::max(residual, largest);
      ++residualColumns;
    } else if (label.find("|actuation") != std::string::npos) {
      reserve = std::max(reserve, largest);
      ++reserveColumns;
    }
  }
  EXPECT_GT(residualColumns, 0);
  EXPECT_GT(reserveColumns, 0);
  ASSERT_TRUE(inv.worstResidual && inv.largestReserve);
  EXPECT_NEAR(*inv.worstResidual, residual, 1e-12 * (1 + residual));
  EXPECT_NEAR(*inv.largestReserve, reserve, 1e-12 * (1 + reserve));
  EXPECT_GT(reserve, 0.0);
  // The figures the inverse command printed agree (stdout.txt is its log).
  const std::string log = slurp(dir.file("results/inv/stdout.txt"));
  EXPECT_NE(log.find(fmt::format("{} iterations", *inv.iterations)), std::string::npos) << log;
  EXPECT_EQ(rows["check"].verify, "pass");
  EXPECT_EQ(rows["check"].status, "done");
  EXPECT_EQ(rows["page"].status, "done");
  EXPECT_TRUE(fs::is_regular_file(dir.file("results/page/report.html")));
  EXPECT_GT(rows["inv"].peakRssKb, 1000);
  EXPECT_GT(rows["inv"].wallSeconds, 0.0);

  // A rerun runs nothing.
  const MuscoRun again = runMusco(batchArgs(manifest));
  ASSERT_EQ(again.exitCode, 0) << again.out << again.err;
  rows = summaryByJob(dir.file("results/summary.csv"));
  for (const char* job : {"inv", "check", "page"}) EXPECT_EQ(rows[job].status, "up-to-date") << job;
  EXPECT_EQ(*rows["inv"].objective, std::stod(*solution.metadataValue("objective")));
}

TEST(BatchCommand, RunAfterFailureReportsAFailedSolveWhileOtherDependentsAreBlocked) {
  TempDir dir;
  const std::string setup = sourcePath("examples/gait10dof18musc_inverse.toml");
  const std::string manifest =
      dir.write("batch.toml",
                inverseJob("stopped") + "max-iterations = 2\n\n" +
                    "[[job]]\nname = \"check\"\ncommand = \"verify\"\nsetup = \"" + setup +
                    "\"\nt0 = 0.62\nt1 = 0.82\nsolution = \"@stopped/solution.sto\"\n\n"
                    "[[job]]\nname = \"page\"\ncommand = \"report\"\nrun-after-failure = true\n"
                    "solution = \"@stopped/solution.sto\"\noutputs = \"@stopped/outputs.sto\"\n");
  const MuscoRun run = runMusco(batchArgs(manifest));
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  auto rows = summaryByJob(dir.file("results/summary.csv"));
  EXPECT_EQ(rows["stopped"].status, "failed");
  EXPECT_EQ(rows["stopped"].exitCode, 1);  // ran, stopped by the iteration limit
  ASSERT_TRUE(rows["stopped"].iterations);
  EXPECT_EQ(*rows["stopped"].iterations, 2);  // read from the failed attempt's solution
  EXPECT_EQ(rows["check"].status, "blocked");
  EXPECT_EQ(rows["page"].status, "done");  // the report of the failed attempt
  EXPECT_TRUE(fs::is_regular_file(dir.file("results/page/report.html")));
  EXPECT_NE(slurp(dir.file("results/page/stdout.txt")).find("stopped.failed/solution.sto"),
            std::string::npos);
}

/// Runs a batch of three jobs, one at a time, the second an inverse of above a second, and
/// sends `signal` to the batch 0.1 s after that job has started; returns the batch's wait
/// status (-1 if the inverse never started).
int interruptBatchDuringItsInverse(const TempDir& dir, const std::string& manifest, int signal) {
  const pid_t pid = spawnMusco({"batch", manifest, "--jobs", "1"});
  if (pid <= 0) return -1;
  const bool running = waitFor(
      [&] {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(dir.file("results/.tmp"), ec))
          if (e.path().filename().string().rfind("slow.", 0) == 0) return true;
        return false;
      },
      60);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the job has begun
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return running ? status : -1;
}

std::string threeJobManifest(const TempDir& dir) {
  return dir.write("batch.toml",
                   idJob("first", 0.6, 0.7) + inverseJob("slow", 1.85) + idJob("last", 0.7, 0.8));
}

TEST(BatchCommand, KilledBatchLeavesNoHalfResultAndTheRerunFinishesIt) {
  TempDir dir;
  const std::string manifest = threeJobManifest(dir);
  // Killed (SIGKILL: no clean-up of its own) while the inverse job runs.
  ASSERT_NE(interruptBatchDuringItsInverse(dir, manifest, SIGKILL), -1)
      << "the inverse job never started";
  EXPECT_TRUE(fs::exists(dir.file("results/first/batch-job.json")));
  EXPECT_FALSE(fs::exists(dir.file("results/slow")));  // no half result
  EXPECT_FALSE(fs::exists(dir.file("results/last")));
  EXPECT_FALSE(fs::exists(dir.file("results/summary.csv")));

  const MuscoRun rerun = runMusco(batchArgs(manifest));
  ASSERT_EQ(rerun.exitCode, 0) << rerun.out << rerun.err;
  auto rows = summaryByJob(dir.file("results/summary.csv"));
  EXPECT_EQ(rows["first"].status, "up-to-date");
  EXPECT_EQ(rows["slow"].status, "done");
  EXPECT_EQ(rows["last"].status, "done");
  EXPECT_TRUE(fs::is_empty(dir.file("results/.tmp")));  // the killed job's folder is gone

  // The resumed batch gives what an uninterrupted one gives.
  TempDir clean;
  const std::string cleanManifest = clean.write("batch.toml", slurp(manifest));
  ASSERT_EQ(runMusco(batchArgs(cleanManifest)).exitCode, 0);
  EXPECT_EQ(withoutSolverDuration(slurp(dir.file("results/slow/solution.sto"))),
            withoutSolverDuration(slurp(clean.file("results/slow/solution.sto"))));
  EXPECT_EQ(slurp(dir.file("results/last/id.sto")), slurp(clean.file("results/last/id.sto")));
}

TEST(BatchCommand, TerminatedBatchStopsItsJobsAndStillWritesTheSummary) {
  TempDir dir;
  // SIGTERM: what scancel and a Slurm time limit send.
  const int status = interruptBatchDuringItsInverse(dir, threeJobManifest(dir), SIGTERM);
  ASSERT_NE(status, -1) << "the inverse job never started";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  auto rows = summaryByJob(dir.file("results/summary.csv"));
  EXPECT_EQ(rows["first"].status, "done");
  EXPECT_EQ(rows["slow"].status, "interrupted");
  EXPECT_EQ(rows["last"].status, "interrupted");
  EXPECT_FALSE(fs::exists(dir.file("results/slow")));
  EXPECT_TRUE(fs::is_empty(dir.file("results/.tmp")));  // the stopped job's half result removed
}

TEST(BatchCommand, BundledTrialsManifestChecksOutInADryRun) {
  TempDir dir;
  const std::string results = dir.file("results");
  const MuscoRun run = runMusco("batch " + sourcePath("examples/bundled_trials_batch.toml") +
                                " --dry-run --results " + results);
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  for (const char* trial : {"gait10dof18musc", "rajagopal18", "rajagopal80", "rajagopal80_fbp"}) {
    const std::string t = trial;
    EXPECT_NE(run.out.find(t + "-inverse:\n  musco inverse "), std::string::npos) << t;
    EXPECT_NE(run.out.find(t + "-verify (after " + t + "-inverse):\n  musco verify "),
              std::string::npos)
        << t;
    EXPECT_NE(run.out.find("--solution=" + results + "/" + t + "-inverse/solution.sto"),
              std::string::npos)
        << t;
    EXPECT_NE(run.out.find("--verify=" + results + "/" + t + "-verify/verify.json --output=" +
                           results + "/" + t + "-report/report.html"),
              std::string::npos)
        << t;
  }
  EXPECT_FALSE(fs::exists(results));  // a dry run writes nothing
}

TEST(BatchCommand, TheDocsManifestChecksOutInADryRun) {
  // docs/batch.md's example manifest, with the setup file it names (its data files are only
  // named: a dry run does not read them).
  const std::string doc = slurp(sourcePath("docs/batch.md"));
  const size_t start = doc.find("```toml\n") + 8;
  ASSERT_NE(start, std::string::npos + 8);
  TempDir dir;
  const std::string manifest =
      dir.write("batch.toml", doc.substr(start, doc.find("```", start) - start));
  fs::create_directories(dir.file("setup"));
  dir.write("setup/inverse.toml", "reserves = 10\nfilter = 6\n");
  const MuscoRun run = runMusco("batch " + manifest + " --dry-run");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  for (const char* s : {"s01", "s02"})
    for (const char* t : {"walk1", "walk2"}) {
      const std::string job = std::string(s) + "-" + t;
      EXPECT_NE(run.out.find(job +
                             "-inverse:\n  musco inverse --filter=6 --reserves=10 "
                             "--mesh-interval=0.02 --model=" +
                             dir.file(std::string("models/") + s + ".osim")),
                std::string::npos)
          << job << "\n"
          << run.out;
      EXPECT_NE(run.out.find(job + "-report (after " + job + "-inverse, " + job + "-verify):"),
                std::string::npos)
          << job;
    }
}

TEST(BatchCommand, ShardsPartitionTheJobsAndCollectMergesThem) {
  TempDir dir;
  // Five windows by `each`, plus a pair joined by a dependency (one group: one shard).
  const std::string manifest = dir.write(
      "batch.toml",
      "[[job]]\nname = \"id-{t0}\"\ncommand = \"id\"\nmodel = \"" + gaitModel() +
          "\"\nkinematics = \"" + gaitKinematics() + "\"\nexternal-loads = \"" + gaitLoads() +
          "\"\neach = { t0 = [\"0.6\", \"0.7\", \"0.8\", \"0.9\", \"1.0\"] }\nt0 = \"{t0}\"\nt1 = "
          "1.1\n\n" +
          idJob("pair-1", 0.6, 0.65) + idJob("pair-2", 0.6, 0.66, "after = \"pair-1\""));
  const std::vector<std::string> all = {"id-0.6", "id-0.7", "id-0.8", "id-0.9",
                                        "id-1.0", "pair-1", "pair-2"};
  std::vector<std::string> seen;
  for (int i = 1; i <= 3; ++i) {
    const MuscoRun shard = runMusco(batchArgs(manifest, "--shard " + std::to_string(i) + "/3"));
    ASSERT_EQ(shard.exitCode, 0) << shard.out << shard.err;
    const std::vector<std::string> names =
        summaryOrder(dir.file("results/summary-shard-" + std::to_string(i) + "-of-3.csv"));
    for (const std::string& n : names) seen.push_back(n);
    const bool hasFirst = std::count(names.begin(), names.end(), "pair-1");
    const bool hasSecond = std::count(names.begin(), names.end(), "pair-2");
    EXPECT_EQ(hasFirst, hasSecond) << "shard " << i << " split a dependent pair";
  }
  // Interleaved groups: 1, 4 → shard 1; 2, 5 → shard 2; 3, 6 (the pair) → shard 3.
  EXPECT_EQ(summaryOrder(dir.file("results/summary-shard-1-of-3.csv")),
            (std::vector<std::string>{"id-0.6", "id-0.9"}));
  EXPECT_EQ(summaryOrder(dir.file("results/summary-shard-3-of-3.csv")),
            (std::vector<std::string>{"id-0.8", "pair-1", "pair-2"}));
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, all);  // each job in exactly one shard
  EXPECT_FALSE(fs::exists(dir.file("results/summary.csv")));

  const MuscoRun collect = runMusco(batchArgs(manifest, "--collect"));
  ASSERT_EQ(collect.exitCode, 0) << collect.out << collect.err;
  EXPECT_EQ(summaryOrder(dir.file("results/summary.csv")), all);  // manifest order
  for (const auto& [name, row] : summaryByJob(dir.file("results/summary.csv")))
    EXPECT_EQ(row.status, "done") << name;

  // The same outputs as one local batch, bit for bit.
  TempDir local;
  const std::string localManifest = local.write("batch.toml", slurp(manifest));
  ASSERT_EQ(runMusco(batchArgs(localManifest, "--jobs 2")).exitCode, 0);
  for (const std::string& name : all)
    EXPECT_EQ(slurp(dir.file("results/" + name + "/id.sto")),
              slurp(local.file("results/" + name + "/id.sto")))
        << name;

  // A shard without its summary: collected as missing, exit 1.
  fs::remove(dir.file("results/summary-shard-2-of-3.csv"));
  const MuscoRun partial = runMusco(batchArgs(manifest, "--collect"));
  EXPECT_EQ(partial.exitCode, 1);
  EXPECT_NE(partial.err.find("no summary from shard(s) 2"), std::string::npos) << partial.err;
  EXPECT_EQ(summaryByJob(dir.file("results/summary.csv"))["id-0.7"].status, "missing");
}

TEST(BatchCommand, SlurmSubmissionWithoutAClusterFailsClearlyAndKeepsTheScript) {
  TempDir dir;
  const std::string manifest = dir.write("batch.toml", idJob("a", 0.6, 0.7) + idJob("b", 0.7, 0.8));
  // sbatch missing (PATH without it) or without a cluster to talk to: exit 1 naming sbatch,
  // and the job script is there for a look. (A real submission: slurm_array_test.py.)
  const MuscoRun run = runMusco("batch " + manifest + " --slurm -- --time=5");
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("sbatch"), std::string::npos) << run.err;
  const std::string script = slurp(dir.file("results/slurm/musco-batch.sbatch"));
  EXPECT_NE(script.find("--shard \"$SLURM_ARRAY_TASK_ID/2\""), std::string::npos) << script;
}

struct BadManifest {
  const char* what;
  std::string text;
  std::string expected;  ///< the message, after "error: <file>"
};

TEST(BatchCommand, BadManifestsAreRefusedNamingFileLineAndKey) {
  TempDir dir;
  const std::string job = idJob("a", 0.6, 0.7);  // lines 1–8
  const std::vector<BadManifest> cases = {
      {"typo key", job + "kinematic = \"x.mot\"\n",
       ":10: job 'a': unknown key 'kinematic' for musco id (did you mean 'kinematics'?)"},
      {"unknown command", "[[job]]\nname = \"a\"\ncommand = \"invers\"\n",
       ":1: job 'a': unknown command 'invers' (did you mean 'inverse'?)"},
      {"reference to no job",
       job + "[[job]]\nname = \"r\"\ncommand = \"report\"\nsolution = \"@nope/solution.sto\"\n",
       ":13: job 'r' refers to job 'nope', which the manifest does not define"},
      {"cycle",
       "[[job]]\nname = \"a\"\ncommand = \"id\"\nafter = \"b\"\n[[job]]\nname = \"b\"\ncommand = "
       "\"id\"\nafter = \"a\"\n",
       ":1: dependency cycle: a → b → a"},
      {"duplicate name", "[[job]]\nname = \"a\"\ncommand = \"id\"\neach = { t = [1, 2] }\n",
       ":2: key 'name': a second job named 'a' (the first is on line 1): put every variable of "
       "`each` in the name"},
      {"undefined variable", "[[job]]\nname = \"a-{trial}\"\ncommand = \"id\"\n",
       ":2: key 'name': '{trial}' is not a variable of this job's `each` (it has none)"},
      {"missing setup", "[[job]]\nname = \"a\"\ncommand = \"inverse\"\nsetup = \"nowhere.toml\"\n",
       ":4: job 'a': setup file '" + dir.file("nowhere.toml") + "' not found"},
      {"invalid TOML", "[[job]]\nname = \"a\ncommand = \"id\"\n", ":2: invalid TOML"},
      {"unknown top-level key", "result = \"out\"\n" + job,
       ":1: unknown key 'result' (expected results, jobs, [defaults.<command>] or [[job]] tables)"},
      {"no jobs", "jobs = 2\n", ": no [[job]] tables: nothing to run"},
      {"missing command", "[[job]]\nname = \"a\"\n", ":1: [[job]]: key 'command' is required"},
  };
  for (const BadManifest& c : cases) {
    const std::string manifest = dir.write("bad.toml", c.text);
    const MuscoRun run = runMusco("batch " + manifest);
    EXPECT_EQ(run.exitCode, 2) << c.what << "\n" << run.err;
    EXPECT_NE(run.err.find("error: " + manifest + c.expected), std::string::npos) << c.what << "\n"
                                                                                  << run.err;
    EXPECT_FALSE(fs::exists(dir.file("results"))) << c.what << ": nothing is written";
  }
  // A typo in a job's setup file names that file and its line.
  const std::string setup = dir.write("setup.toml", "model = \"m.osim\"\nmesh-intervl = 0.02\n");
  const MuscoRun run =
      runMusco("batch " +
               dir.write("bad.toml",
                         "[[job]]\nname = \"a\"\ncommand = \"inverse\"\nsetup = \"setup.toml\"\n"));
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find(
                setup +
                ":2: unknown key 'mesh-intervl' for musco inverse (did you mean 'mesh-interval'?)"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace musco::test

#include <nlohmann/json.hpp>

namespace musco::test {
namespace {

// A track job's solution replayed by a second job (docs/track.md: `output = ""`,
// `verify-solution = "@job/solution.sto"`): the replay waits for the solve, writes only its
// report, and the report is the solve's own --verify report but for the wall clock and the
// path of the solution it names.
TEST(BatchCommand, ATrackJobsSolutionIsReplayedByAnother) {
  TempDir dir;
  const std::string setup = sourcePath("examples/gait10dof_torque_track.toml");
  const std::string job = "command = \"track\"\nsetup = \"" + setup +
                          "\"\nverify = \"verify.json\"\ntrack-gains = \"1000,100\"\n";
  const std::string manifest = dir.write(
      "batch.toml", "[[job]]\nname = \"tracked\"\n" + job + "\n[[job]]\nname = \"replay\"\n" + job +
                        "output = \"\"\nverify-solution = \"@tracked/solution.sto\"\n");
  const MuscoRun run = runMusco(batchArgs(manifest));
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  auto rows = summaryByJob(dir.file("results/summary.csv"));
  EXPECT_EQ(rows["tracked"].status, "done");
  EXPECT_EQ(rows["replay"].status, "done");
  EXPECT_FALSE(fs::exists(dir.file("results/replay/solution.sto")));
  auto report = [&](const std::string& job) {
    nlohmann::json j = nlohmann::json::parse(slurp(dir.file("results/" + job + "/verify.json")));
    EXPECT_TRUE(j["pass"].get<bool>()) << job;
    j["forward"].erase("seconds");
    j.erase("solution");
    return j;
  };
  EXPECT_EQ(report("tracked"), report("replay"));
}

}  // namespace
}  // namespace musco::test
