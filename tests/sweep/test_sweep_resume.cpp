// Resumption: complete runs are skipped, half-written ones are redone, failures are recorded
// (exit status, log) and never counted as results, claims held elsewhere are respected.
// The runs here are small shell commands (sweep.command), so these tests need no model.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "sweep/Collect.hpp"
#include "sweep/LocalRunner.hpp"
#include "sweep/RunStore.hpp"
#include "sweep_test_util.hpp"

using namespace granclock;
using namespace granclock::sweep;
using namespace granclock::sweep::test;
namespace fs = std::filesystem;

namespace {

// Writes a summary whose state depends on the point; "fail_phi" makes the runs with
// gas.phi_h = that value exit with status 3 after printing a message.
SweepPlan fake_plan(const std::string& fail_phi = "none", const std::string& extra = "") {
  const std::string script =
      "echo \"attempt for $2\"; "
      "if grep -q '^phi_h = " +
      fail_phi +
      "$' \"$2\"; then echo 'boom: refusing this point' >&2; exit 3; fi; "
      "printf '{\"state\": \"OSC\", \"switches\": 4, \"reversal_fraction\": 0.0, \"mean_dwell\": 10.5}' "
      "> \"$1/summary.json\"";
  const std::string text =
      "[sweep]\nmodel = \"fake\"\nreplicas = 2\n"
      "command = [\"sh\", \"-c\", '''" +
      script +
      "''', \"sh\", \"{out}\", \"{config}\"]\n"
      "axes.gas.phi_h = [0.1, 0.2, 0.3]\n" +
      extra;
  return parse_plan(text, "fake.toml");
}

LocalOptions quiet(int jobs = 2) {
  LocalOptions o;
  o.jobs = jobs;
  o.progress = nullptr;
  o.exe = "/bin/false";  // not used by the fake command
  o.busy_grace_s = 0.3;
  return o;
}

}  // namespace

TEST(SweepResume, CompleteRunsAreSkipped) {
  TempDir tmp;
  const auto plan = fake_plan();
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  auto r1 = run_local(plan, runs, store, quiet());
  EXPECT_EQ(r1.completed, 6);
  EXPECT_TRUE(r1.all_complete());
  for (const auto& run : runs) {
    const auto d = store.run_dir(run);
    EXPECT_EQ(store.status(run), RunStatus::Complete);
    EXPECT_EQ(slurp(d / "config.toml"), run.config_text);  // the run's input, for re-running by hand
    EXPECT_TRUE(fs::exists(d / "out" / "summary.json"));
    EXPECT_NE(slurp(d / "log.txt").find("attempt for"), std::string::npos);
    EXPECT_FALSE(fs::exists(d / "complete.json.tmp"));
    const auto c = store.completion(run);
    ASSERT_TRUE(c);
    EXPECT_EQ((*c)["id"], run.id);
    EXPECT_EQ((*c)["seed"], run.seed);
    EXPECT_EQ(history_count(d, "start"), 1);
    EXPECT_EQ(history_count(d, "complete"), 1);
  }
  const auto r2 = run_local(plan, runs, store, quiet());
  EXPECT_EQ(r2.completed, 0);
  EXPECT_EQ(r2.complete_before, 6);
  for (const auto& run : runs) EXPECT_EQ(history_count(store.run_dir(run), "start"), 1);  // nothing re-ran
}

TEST(SweepResume, HalfWrittenRunsAreRedone) {
  TempDir tmp;
  const auto plan = fake_plan();
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  ASSERT_TRUE(run_local(plan, runs, store, quiet()).all_complete());
  // Run 1: killed after its outputs, before the marker.  Run 2: a marker truncated by a crash.
  // Run 3: only a directory with a partial output (killed early).  The others stay complete.
  fs::remove(store.run_dir(runs[1]) / "complete.json");
  write_text(store.run_dir(runs[1]) / "out" / "partial.csv", "t,N\n1,");
  write_text(store.run_dir(runs[2]) / "complete.json", "");
  fs::remove_all(store.run_dir(runs[3]));
  write_text(store.run_dir(runs[3]) / "out" / "summary.json", R"({"state": "AS)");
  EXPECT_EQ(store.status(runs[1]), RunStatus::Pending);
  EXPECT_EQ(store.status(runs[2]), RunStatus::Pending);
  EXPECT_EQ(store.status(runs[3]), RunStatus::Pending);

  const auto r = run_local(plan, runs, store, quiet());
  EXPECT_EQ(r.completed, 3);
  EXPECT_EQ(r.complete_before, 3);
  EXPECT_TRUE(r.all_complete());
  EXPECT_FALSE(fs::exists(store.run_dir(runs[1]) / "out" / "partial.csv"));  // a fresh attempt
  EXPECT_EQ(nlohmann::json::parse(slurp(store.summary_file(runs[3])))["state"], "OSC");
  for (int i : {0, 4, 5}) EXPECT_EQ(history_count(store.run_dir(runs[i]), "start"), 1) << i;
  for (int i : {1, 2}) EXPECT_EQ(history_count(store.run_dir(runs[i]), "start"), 2) << i;
  EXPECT_EQ(history_count(store.run_dir(runs[3]), "start"), 1);
}

TEST(SweepResume, FailuresAreReportedAndRetriedOnlyOnRequest) {
  TempDir tmp;
  const auto failing = fake_plan("0.2");
  const auto runs = expand_plan(failing);
  const RunStore store(tmp.path());
  const auto r1 = run_local(failing, runs, store, quiet());
  EXPECT_EQ(r1.completed, 4);
  EXPECT_EQ(r1.failed, 2);  // both replicas of phi_h = 0.2
  EXPECT_FALSE(r1.all_complete());
  ASSERT_EQ(r1.failed_runs.size(), 2u);
  for (int i : r1.failed_runs) {
    const auto& run = runs[static_cast<std::size_t>(i)];
    EXPECT_EQ(run.config.gas.phi_h, 0.2);
    EXPECT_EQ(store.status(run), RunStatus::Failed);
    const auto f = store.failure(run);
    ASSERT_TRUE(f);
    EXPECT_EQ((*f)["exit_status"], 3);
    EXPECT_EQ((*f)["reason"], "exit status 3");
    EXPECT_NE((*f)["log_tail"].get<std::string>().find("boom: refusing this point"), std::string::npos);
    EXPECT_EQ((*f)["log"], (store.run_dir(run) / "log.txt").string());
    EXPECT_FALSE(fs::exists(store.run_dir(run) / "complete.json"));
  }
  // A failure is never a result.
  const auto c = collect(failing, runs, store, false);
  EXPECT_EQ(c.rows, 4);
  EXPECT_EQ(c.failed, 2);
  EXPECT_EQ(slurp(c.table).find(",0.2,"), std::string::npos);

  // Without --retry-failed a failed run stays failed, even with a command that would work now.
  const auto fixed = fake_plan("none");
  ASSERT_EQ(expand_plan(fixed)[2].id, runs[2].id);  // the command is not part of a run's identity
  const auto r2 = run_local(fixed, runs, store, quiet());
  EXPECT_EQ(r2.completed, 0);
  EXPECT_EQ(r2.failed_before, 2);
  auto opt = quiet();
  opt.retry_failed = true;
  const auto r3 = run_local(fixed, runs, store, opt);
  EXPECT_EQ(r3.completed, 2);
  EXPECT_TRUE(r3.all_complete());
  for (int i : r1.failed_runs) {
    EXPECT_FALSE(fs::exists(store.run_dir(runs[static_cast<std::size_t>(i)]) / "failed.json"));
    EXPECT_EQ(history_count(store.run_dir(runs[static_cast<std::size_t>(i)]), "failed"), 1);
  }
}

TEST(SweepResume, ExitZeroWithoutSummaryIsAFailure) {
  TempDir tmp;
  auto plan = parse_plan("[sweep]\nmodel = \"fake\"\ncommand = [\"true\"]\n", "p");
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  const auto r = run_local(plan, runs, store, quiet());
  EXPECT_EQ(r.failed, 1);
  EXPECT_NE(store.failure(runs[0])->at("reason").get<std::string>().find("summary.json"), std::string::npos);
}

TEST(SweepResume, CommandThatCannotStartFailsWithStatus127) {
  TempDir tmp;
  auto plan = parse_plan("[sweep]\nmodel = \"fake\"\ncommand = [\"/nonexistent/granclock-model\"]\n", "p");
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  EXPECT_EQ(run_local(plan, runs, store, quiet()).failed, 1);
  EXPECT_EQ(store.failure(runs[0])->at("exit_status"), 127);
  EXPECT_NE(slurp(store.run_dir(runs[0]) / "log.txt").find("cannot execute"), std::string::npos);
}

TEST(SweepResume, ChildKilledBySignalIsAFailureWithTheSignal) {
  TempDir tmp;
  auto plan = parse_plan("[sweep]\nmodel = \"fake\"\ncommand = [\"sh\", \"-c\", \"kill -9 $$\"]\n", "p");
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  EXPECT_EQ(run_local(plan, runs, store, quiet()).failed, 1);
  EXPECT_EQ(store.failure(runs[0])->at("signal"), 9);
  EXPECT_NE(store.failure(runs[0])->at("reason").get<std::string>().find("signal 9"), std::string::npos);
}

TEST(SweepResume, RunsClaimedByAnotherProcessAreLeftToIt) {
  TempDir tmp;
  const auto plan = fake_plan();
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  // Another sweep (a Slurm task, a second terminal) works on run 4: it holds the claim.
  auto other = RunClaim::try_claim(store.run_dir(runs[4]));
  ASSERT_TRUE(other.held());
  EXPECT_FALSE(RunClaim::try_claim(store.run_dir(runs[4])).held());
  const auto r = run_local(plan, runs, store, quiet());
  EXPECT_EQ(r.completed, 5);
  EXPECT_EQ(r.busy, 1);
  EXPECT_EQ(store.status(runs[4]), RunStatus::Pending);
  EXPECT_FALSE(fs::exists(store.run_dir(runs[4]) / "history.log"));
  other = RunClaim();  // released: the next sweep does it
  EXPECT_EQ(run_local(plan, runs, store, quiet()).completed, 1);
}

TEST(SweepResume, ARunAnotherWorkerCompletesCountsAsCompleteWhileItStillHoldsTheClaim) {
  TempDir tmp;
  const auto plan = fake_plan();
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  auto other = RunClaim::try_claim(store.run_dir(runs[4]));
  ASSERT_TRUE(other.held());
  // The other worker marks run 4 complete after a second and keeps its claim (it is still tidying
  // up): this sweep counts the run as complete and ends, instead of waiting for the claim.
  std::thread worker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    const auto d = store.run_dir(runs[4]);
    prepare_attempt(d, runs[4]);
    write_text(d / "out" / "summary.json", R"({"state": "OSC"})");
    mark_complete(d, runs[4], {{"wall_seconds", 1.0}});
  });
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  auto o = quiet();
  o.progress = log;
  o.redraw = true;      // a progress line every 250 ms
  o.busy_grace_s = 60;  // longer than the test may take
  const auto r = run_local(plan, runs, store, o);
  worker.join();
  EXPECT_TRUE(r.all_complete());
  EXPECT_EQ(r.completed, 5);
  EXPECT_EQ(r.complete_before, 1);
  EXPECT_EQ(r.busy, 0);
  std::rewind(log);
  std::string text;
  for (int c = 0; (c = std::fgetc(log)) != EOF;) text += static_cast<char>(c);
  std::fclose(log);
  // While it waited, the progress line said where the last run was.
  EXPECT_NE(text.find("5/6 complete, 0 running (and 1 with another worker), 0 failed, 0 to do"), std::string::npos)
      << text;
  EXPECT_NE(text.find("6/6 complete, 0 running, 0 failed, 0 to do"), std::string::npos) << text;
}

TEST(SweepResume, TheClaimLivesAsLongAsTheRunsProcesses) {
  TempDir tmp;
  // The command leaves a process behind (as a shell script that forgot to wait might): until it
  // ends, no other sweep may redo the run, since it could still be writing into it.
  auto plan = parse_plan(
      "[sweep]\nmodel = \"fake\"\n"
      "command = [\"sh\", \"-c\", \"sleep 1 & printf '{}' > {out}/summary.json\"]\n",
      "p");
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  ASSERT_EQ(run_local(plan, runs, store, quiet()).completed, 1);
  EXPECT_FALSE(RunClaim::try_claim(store.run_dir(runs[0])).held());
  bool released = false;
  for (int i = 0; i < 100 && !released; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    released = RunClaim::try_claim(store.run_dir(runs[0])).held();
  }
  EXPECT_TRUE(released);
}

TEST(SweepResume, ARunDirectoryWithAnotherConfigurationIsNotOverwritten) {
  TempDir tmp;
  const auto plan = fake_plan();
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  write_text(store.run_dir(runs[0]) / "config.toml", "# edited by hand\n");
  const auto r = run_local(plan, runs, store, quiet());
  EXPECT_EQ(r.completed, 5);
  EXPECT_EQ(r.failed, 1);
  EXPECT_NE(store.failure(runs[0])->at("reason").get<std::string>().find("different configuration"), std::string::npos);
  EXPECT_EQ(slurp(store.run_dir(runs[0]) / "config.toml"), "# edited by hand\n");
}

TEST(SweepResume, ManifestListsEveryRun) {
  TempDir tmp;
  const auto plan = fake_plan();
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  store.write_manifest(plan, runs);
  EXPECT_EQ(slurp(tmp / "plan.toml"), plan.text);
  const auto csv = slurp(tmp / "runs.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "index,point,replica,id,gas.phi_h,seed");
  EXPECT_NE(csv.find(fmt::format("5,2,1,{},0.3,{}\n", runs[5].id, runs[5].seed)), std::string::npos);
}
