// End-to-end: the granclock executable's `sweep` command. A flux-model sweep killed with SIGKILL
// part way and restarted collects the same table as an uninterrupted one, and no run completes
// twice; SIGTERM stops cleanly; bad plans exit with status 2; Slurm scripts and --task chunks.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "CommandRun.hpp"
#include "sweep/Plan.hpp"
#include "sweep/RunStore.hpp"
#include "sweep_test_util.hpp"

using namespace granclock;
using namespace granclock::sweep;
using namespace granclock::sweep::test;
namespace fs = std::filesystem;

namespace {

using granclock::test::wait_status;

pid_t start(const std::vector<std::string>& args, const fs::path& log, const std::string& path_env = "") {
  return granclock::test::start_granclock(args, log, path_env);
}

struct Result {
  int exit_status;  // -1 when killed by a signal
  std::string output;
};

Result run(const std::vector<std::string>& args, const TempDir& tmp, const std::string& path_env = "") {
  const auto log = tmp / fmt::format("cli-{}.log", ::getpid());
  return {granclock::test::exit_status(wait_status(start(args, log, path_env))), slurp(log)};
}

int count_files(const fs::path& runs_dir, const std::string& name) {
  int n = 0;
  std::error_code ec;
  for (const auto& d : fs::directory_iterator(runs_dir, ec))
    if (fs::exists(d.path() / name)) ++n;
  return n;
}

// The table without its last column (runtime_s: wall-clock time differs between sweeps).
std::string without_runtime(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// PIDs of attempts that started but whose exit history.log does not record.
std::vector<pid_t> unfinished_attempts(const fs::path& run_dir) {
  std::ifstream in(run_dir / "history.log");
  std::set<pid_t> open;
  for (std::string line; std::getline(in, line);) {
    const auto p = line.find(" pid=");
    if (p == std::string::npos) continue;
    const pid_t pid = std::stoi(line.substr(p + 5));
    if (line.find(" start ") != std::string::npos) open.insert(pid);
    if (line.find(" exit ") != std::string::npos) open.erase(pid);
  }
  return {open.begin(), open.end()};
}

// How often the model exited with status 0 in this run directory.
int successful_exits(const fs::path& run_dir) {
  std::ifstream in(run_dir / "history.log");
  int n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.find(" exit ") != std::string::npos && line.find(" code=0 ") != std::string::npos) ++n;
  return n;
}

bool process_alive(pid_t pid) {
  std::ifstream stat(fmt::format("/proc/{}/stat", pid));
  std::string s;
  if (!std::getline(stat, s)) return false;
  const auto close = s.rfind(')');
  return close != std::string::npos && close + 2 < s.size() && s[close + 2] != 'Z';  // a zombie is dead
}

// 21 flux-model runs of about 0.2 s each. Every key the runs depend on is set here, so the test
// does not move when a default changes.
const char* kFluxPlan = R"([sweep]
model = "flux"
axes.drive.v_prime = { linspace = [0.6, 1.2, 7] }
axes.gas.phi_h = [0.1, 0.2, 0.3]

[run]
t_end = 40000.0
t_skip = 10000.0
dt_sample = 50.0

[flux]
integrator = "rk4"
dt = 0.5
noise_K = 0.0
)";

// 12 runs of a shell command (fast; no model).
const char* kFakePlan = R"([sweep]
model = "fake"
replicas = 2
command = ["sh", "-c", "printf '{\"state\": \"HOM\"}' > {out}/summary.json"]
axes.gas.phi_h = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
)";

}  // namespace

TEST(SweepCli, KilledSweepResumesToTheSameTableAndNoRunCompletesTwice) {
  TempDir tmp;
  const auto plan = write_text(tmp / "plan.toml", kFluxPlan).string();
  const auto ref = (tmp / "reference").string();
  const auto cut = (tmp / "interrupted").string();

  const auto r0 = run({"sweep", plan, "--out", ref, "-j", "2"}, tmp);
  ASSERT_EQ(r0.exit_status, 0) << r0.output;
  EXPECT_NE(r0.output.find("21/21 complete"), std::string::npos) << r0.output;

  // Kill the second sweep, with SIGKILL, once a few runs are complete and one is half-way.
  const pid_t pid = start({"sweep", plan, "--out", cut, "-j", "2"}, tmp / "cut.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto in_progress = [&] {
    int n = 0;
    std::error_code ec;
    for (const auto& d : fs::directory_iterator(fs::path(cut) / "runs", ec))
      if (!fs::exists(d.path() / "complete.json") && !unfinished_attempts(d.path()).empty()) ++n;
    return n;
  };
  while ((count_files(fs::path(cut) / "runs", "complete.json") < 5 || in_progress() == 0) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  const int st = wait_status(pid);
  ASSERT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL) << "the sweep ended before it was killed";
  const int complete_at_kill = count_files(fs::path(cut) / "runs", "complete.json");
  ASSERT_GE(complete_at_kill, 5);
  ASSERT_LT(complete_at_kill, 21) << "the sweep finished before the kill; make the runs longer";

  // The workers die with the sweep: none may keep writing into a run directory.
  std::vector<pid_t> orphans;
  std::set<std::string> interrupted_ids;
  for (const auto& d : fs::directory_iterator(fs::path(cut) / "runs")) {
    for (pid_t child : unfinished_attempts(d.path())) {
      orphans.push_back(child);
      interrupted_ids.insert(d.path().filename().string());
    }
  }
  EXPECT_FALSE(orphans.empty()) << "no run was in progress at the kill";
  // They get SIGKILL as the sweep dies; 50 ms is far less than the rest of a run (~0.2 s), so an
  // orphan would still be seen here.
  for (int ms = 0; ms < 50; ++ms) {
    if (std::none_of(orphans.begin(), orphans.end(), process_alive)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  for (pid_t child : orphans) EXPECT_FALSE(process_alive(child)) << "worker " << child << " outlived the sweep";

  const auto r1 = run({"sweep", plan, "--out", cut, "-j", "2"}, tmp);
  ASSERT_EQ(r1.exit_status, 0) << r1.output;
  EXPECT_NE(r1.output.find(fmt::format("({} now, {} before)", 21 - complete_at_kill, complete_at_kill)),
            std::string::npos)
      << r1.output;

  for (const auto& dir : {ref, cut}) {
    const auto c = run({"sweep", plan, "--out", dir, "--collect"}, tmp);
    ASSERT_EQ(c.exit_status, 0) << c.output;
  }
  const auto table_ref = slurp(fs::path(ref) / "phase_diagram.csv");
  const auto table_cut = slurp(fs::path(cut) / "phase_diagram.csv");
  EXPECT_EQ(std::count(table_ref.begin(), table_ref.end(), '\n'), 22);
  EXPECT_EQ(without_runtime(table_cut), without_runtime(table_ref));
  EXPECT_NE(table_ref.find(",OSC,"), std::string::npos);  // the plan crosses states (a meaningful table)
  EXPECT_NE(table_ref.find(",ASY,"), std::string::npos);

  // The model ran to completion exactly once per run; the runs cut short were started again, the
  // others were not.
  int restarted = 0;
  for (const auto& d : fs::directory_iterator(fs::path(cut) / "runs")) {
    EXPECT_EQ(successful_exits(d.path()), 1) << d.path();
    EXPECT_TRUE(fs::exists(d.path() / "complete.json")) << d.path();
    // (0 when the kill fell between the marker and its history line)
    EXPECT_LE(history_count(d.path(), "complete"), 1) << d.path();
    const int starts = history_count(d.path(), "start");
    const bool cut_short = interrupted_ids.count(d.path().filename().string()) > 0;
    EXPECT_EQ(starts, cut_short ? 2 : 1) << d.path();
    restarted += starts - 1;
  }
  EXPECT_EQ(restarted, static_cast<int>(interrupted_ids.size()));
  for (const char* f : {"phase_diagram.png", "phase_diagram.svg", "phase_diagram.gp"})
    EXPECT_TRUE(fs::exists(fs::path(ref) / f)) << f;
}

TEST(SweepCli, SigtermStopsWithoutMarkingRunsFailed) {
  TempDir tmp;
  const auto plan = write_text(tmp / "plan.toml", kFluxPlan).string();
  const auto out = tmp / "out";
  const pid_t pid = start({"sweep", plan, "--out", out.string(), "-j", "2"}, tmp / "term.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_files(out / "runs", "complete.json") < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGTERM);
  const int st = wait_status(pid);
  ASSERT_TRUE(WIFEXITED(st)) << slurp(tmp / "term.log");
  EXPECT_EQ(WEXITSTATUS(st), 128 + SIGTERM) << slurp(tmp / "term.log");
  EXPECT_NE(slurp(tmp / "term.log").find("run the same command again to resume"), std::string::npos);
  EXPECT_EQ(count_files(out / "runs", "failed.json"), 0);
  EXPECT_LT(count_files(out / "runs", "complete.json"), 21);
  const auto r = run({"sweep", plan, "--out", out.string(), "-j", "2"}, tmp);
  EXPECT_EQ(r.exit_status, 0) << r.output;
  EXPECT_EQ(count_files(out / "runs", "complete.json"), 21);
}

struct BadPlanCase {
  const char* name;
  const char* plan;
  const char* must_mention;
};

TEST(SweepCli, BadPlansExitWithStatus2AndNameTheKey) {
  TempDir tmp;
  const BadPlanCase cases[] = {
      {"unknown_axis", "[sweep]\nmodel = \"flux\"\naxes.drive.v_primee = [0.5]\n", "drive.v_primee"},
      {"empty_axis", "[sweep]\nmodel = \"flux\"\naxes.gas.phi_h = []\n", "sweep.axes.gas.phi_h"},
      {"bad_linspace", "[sweep]\nmodel = \"flux\"\naxes.drive.v_prime = { linspace = [0.3, 1.5, 0] }\n",
       "sweep.axes.drive.v_prime"},
      {"replicas_zero", "[sweep]\nmodel = \"flux\"\nreplicas = 0\n", "sweep.replicas"},
      {"unknown_model", "[sweep]\nmodel = \"fluxx\"\n", "sweep.model"},
      {"syntax", "[sweep\nmodel = \"flux\"\n", "TOML syntax error"},
  };
  for (const auto& c : cases) {
    const auto plan = write_text(tmp / (std::string(c.name) + ".toml"), c.plan).string();
    const auto r = run({"sweep", plan, "--out", (tmp / "out").string()}, tmp);
    EXPECT_EQ(r.exit_status, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.must_mention), std::string::npos) << c.name << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(tmp / "out" / "runs.csv"));  // nothing was started
  const auto plan = write_text(tmp / "ok.toml", kFakePlan).string();
  EXPECT_EQ(run({"sweep", plan}, tmp).exit_status, 2);  // --out is required
  EXPECT_EQ(run({"sweep", plan, "--out", (tmp / "o").string(), "--collect", "--slurm"}, tmp).exit_status, 2);
}

TEST(SweepCli, RefineBisectsTheStateBoundaryAndResumesWithoutRedoingRuns) {
  TempDir tmp;
  // The deterministic flux model at phi_h = 0.2: ASY at v' = 0.5, not ASY at 0.9 (docs/FLUX_MODEL.md).
  const auto plan = write_text(tmp / "p.toml", R"([sweep]
model = "flux"
axes.drive.v_prime = [0.5, 0.9]
[gas]
phi_h = 0.2
[run]
t_end = 40000.0
t_skip = 10000.0
)")
                        .string();
  const auto out = tmp / "out";
  const auto r = run({"sweep", plan, "--out", out.string(), "--refine", "drive.v_prime:0.1", "-j", "2"}, tmp);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  // 0.5 | 0.9 -> 0.7 -> one of 0.6 / 0.8: three rounds of points, each boundary 0.1 wide at the end.
  const auto refined = slurp(out / "refined_points.csv");
  EXPECT_EQ(refined.rfind("drive.v_prime\n0.7\n", 0), 0u) << refined;
  const int runs = count_files(out / "runs", "complete.json");
  EXPECT_EQ(runs, 4);
  const auto table = slurp(out / "phase_diagram.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 1 + runs);  // refined points are collected
  // Run again: nothing new runs (every history has one start), and --collect alone sees them too.
  const auto again = run({"sweep", plan, "--out", out.string(), "--refine", "drive.v_prime:0.1"}, tmp);
  ASSERT_EQ(again.exit_status, 0) << again.output;
  for (const auto& d : fs::directory_iterator(out / "runs")) EXPECT_EQ(history_count(d.path(), "start"), 1) << d.path();
  ASSERT_EQ(run({"sweep", plan, "--out", out.string(), "--collect", "--no-plot"}, tmp).exit_status, 0);
  EXPECT_EQ(slurp(out / "phase_diagram.csv"), table);
  // --status counts the refined points with the plan's.
  const auto status = run({"sweep", plan, "--out", out.string(), "--status"}, tmp);
  EXPECT_NE(status.output.find("4 runs (4 points, 2 of them refined, x 1 replica): 4 complete, 0 failed, 0 pending"),
            std::string::npos)
      << status.output;
  // Bad refinements name the option: exit status 2.
  const auto bad = run({"sweep", plan, "--out", out.string(), "--refine", "gas.phi_h:0.1"}, tmp);
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.output.find("not a numeric axis of the plan (numeric axes: drive.v_prime)"), std::string::npos)
      << bad.output;
}

TEST(SweepCli, ExportedResultsResumeASweepOnAnotherMachineAndCollectAlike) {
  TempDir tmp;
  const auto plan = write_text(tmp / "p.toml", kFakePlan).string();
  const auto out = tmp / "out", results = tmp / "results", fresh = tmp / "fresh";
  ASSERT_EQ(run({"sweep", plan, "--out", out.string(), "-j", "2"}, tmp).exit_status, 0);
  const auto e = run({"sweep", plan, "--out", out.string(), "--export", results.string()}, tmp);
  ASSERT_EQ(e.exit_status, 0) << e.output;
  EXPECT_NE(e.output.find("copied 12 complete runs"), std::string::npos) << e.output;
  EXPECT_EQ(count_files(results / "runs", "complete.json"), 12);
  EXPECT_EQ(count_files(results / "runs", "log.txt"), 0);  // results only
  // The export collects to the same table as the sweep it came from.
  ASSERT_EQ(run({"sweep", plan, "--out", results.string(), "--collect", "--no-plot"}, tmp).exit_status, 0);
  EXPECT_EQ(without_runtime(slurp(results / "phase_diagram.csv")), without_runtime(slurp(out / "phase_diagram.csv")));
  // Imported elsewhere, the sweep has nothing left to run: no run directory records a start.
  const auto i = run({"sweep", plan, "--out", fresh.string(), "--import", results.string()}, tmp);
  ASSERT_EQ(i.exit_status, 0) << i.output;
  EXPECT_NE(i.output.find("12 complete, 0 failed, 0 pending"), std::string::npos) << i.output;
  const auto resumed = run({"sweep", plan, "--out", fresh.string()}, tmp);
  ASSERT_EQ(resumed.exit_status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("0 now, 12 before"), std::string::npos) << resumed.output;
  for (const auto& d : fs::directory_iterator(fresh / "runs")) {
    EXPECT_EQ(history_count(d.path(), "start"), 1) << d.path();  // the original attempt's line only
    EXPECT_EQ(history_count(d.path(), "imported"), 1) << d.path();
  }
  // Bad uses exit with status 2 and say what is wrong.
  const auto bad =
      run({"sweep", plan, "--out", out.string(), "--export", results.string(), "--export-files", "../x"}, tmp);
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.output.find("--export-files: '../x' is not a file name inside a run's out/ directory"),
            std::string::npos)
      << bad.output;
  const auto bad_first =
      run({"sweep", plan, "--out", out.string(), "--export", results.string(), "--export-first-files", "/x"}, tmp);
  EXPECT_EQ(bad_first.exit_status, 2);
  EXPECT_NE(bad_first.output.find("--export-first-files: '/x' is not a file name"), std::string::npos)
      << bad_first.output;
  EXPECT_EQ(run({"sweep", plan, "--out", out.string(), "--import", (tmp / "none").string()}, tmp).exit_status, 2);
  EXPECT_EQ(run({"sweep", plan, "--out", out.string(), "--import", results.string(), "--collect"}, tmp).exit_status, 2);
}

TEST(SweepCli, FailedRunsAreReportedWithLogAndExitStatus) {
  TempDir tmp;
  const auto plan = write_text(tmp / "plan.toml", R"([sweep]
model = "fake"
command = ["sh", "-c", "grep -q '^phi_h = 0.2$' {config} && { echo 'model says no' >&2; exit 4; }; printf '{\"state\": \"ASY\"}' > {out}/summary.json"]
axes.gas.phi_h = [0.1, 0.2, 0.3]
)")
                        .string();
  const auto out = (tmp / "out").string();
  const auto r = run({"sweep", plan, "--out", out, "-j", "2"}, tmp);
  EXPECT_EQ(r.exit_status, 1) << r.output;
  EXPECT_NE(r.output.find("FAILED run 1 [gas.phi_h=0.2]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("exit status 4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("model says no"), std::string::npos) << r.output;  // the log's tail
  EXPECT_NE(r.output.find("--retry-failed"), std::string::npos) << r.output;
  const auto s = run({"sweep", plan, "--out", out, "--status"}, tmp);
  EXPECT_NE(s.output.find("2 complete, 1 failed, 0 pending"), std::string::npos) << s.output;
  const auto c = run({"sweep", plan, "--out", out, "--collect", "--no-plot"}, tmp);
  EXPECT_EQ(c.exit_status, 0) << c.output;
  EXPECT_NE(c.output.find("collected 2 of 3 runs"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("1 failed"), std::string::npos) << c.output;
}

TEST(SweepCli, SlurmScriptTasksAndResubmission) {
  TempDir tmp;
  const auto plan = write_text(tmp / "plan.toml", kFakePlan).string();
  const auto out = tmp / "out";
  const std::vector<std::string> slurm{"sweep",       plan,      "--out",  out.string(),    "--slurm",
                                       "--dry-run",   "--chunk", "3",      "--array-limit", "2",
                                       "--partition", "debug",   "--time", "00:10:00"};
  const auto r = run(slurm, tmp);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const auto script = slurp(out / "sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-3%2\n"), std::string::npos) << script;  // 12 runs / 3 per task
  EXPECT_NE(script.find("#SBATCH --partition=debug\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --time=00:10:00\n"), std::string::npos);
  EXPECT_NE(script.find("--task \"$SLURM_ARRAY_TASK_ID\" --chunk 3"), std::string::npos) << script;
  EXPECT_NE(r.output.find("sbatch "), std::string::npos);
  // The tasks read a frozen copy of the plan.
  const auto frozen_at = script.find((out / "slurm" / "plan-").string());
  ASSERT_NE(frozen_at, std::string::npos) << script;
  const auto frozen = script.substr(frozen_at, script.find('\'', frozen_at) - frozen_at);
  EXPECT_EQ(slurp(frozen), kFakePlan);

  // Task 1 runs exactly runs 3, 4, 5.
  const auto t = run({"sweep", frozen, "--out", out.string(), "--task", "1", "--chunk", "3"}, tmp);
  ASSERT_EQ(t.exit_status, 0) << t.output;
  const auto runs = expand_plan(load_plan(plan));
  const RunStore store(out);
  for (const auto& run : runs)
    EXPECT_EQ(store.status(run) == RunStatus::Complete, run.index >= 3 && run.index <= 5) << run.index;
  // Running a task again redoes nothing.
  ASSERT_EQ(run({"sweep", frozen, "--out", out.string(), "--task", "1", "--chunk", "3"}, tmp).exit_status, 0);
  EXPECT_EQ(history_count(store.run_dir(runs[4]), "start"), 1);
  // A re-submission lists only the tasks with work left.
  ASSERT_EQ(run(slurm, tmp).exit_status, 0);
  EXPECT_NE(slurp(out / "sweep.sbatch").find("#SBATCH --array=0,2-3%2\n"), std::string::npos);

  const auto beyond = run({"sweep", plan, "--out", out.string(), "--task", "4", "--chunk", "3"}, tmp);
  EXPECT_EQ(beyond.exit_status, 2) << beyond.output;
  EXPECT_NE(beyond.output.find("--task 4"), std::string::npos) << beyond.output;
  const auto bad_time = run({"sweep", plan, "--out", out.string(), "--slurm", "--dry-run", "--time", "soon"}, tmp);
  EXPECT_EQ(bad_time.exit_status, 2) << bad_time.output;
  EXPECT_NE(bad_time.output.find("--time"), std::string::npos);
}

TEST(SweepCli, SlurmSubmitsWithSbatchOrSaysWhyNot) {
  TempDir tmp;
  const auto plan = write_text(tmp / "plan.toml", kFakePlan).string();
  const auto out = (tmp / "out").string();
  // No sbatch in PATH: a clear error, the script is still written.
  const auto none = run({"sweep", plan, "--out", out, "--slurm"}, tmp, (tmp / "empty-bin").string());
  EXPECT_EQ(none.exit_status, 1) << none.output;
  EXPECT_NE(none.output.find("sbatch not found"), std::string::npos) << none.output;
  EXPECT_TRUE(fs::exists(fs::path(out) / "sweep.sbatch"));
  // A stand-in sbatch records how it was called.
  const auto bin = tmp / "bin";
  write_text(bin / "sbatch", "#!/bin/sh\necho \"$@\" > \"$(dirname \"$0\")/args\"\necho 4242\n");
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  const auto sub = run({"sweep", plan, "--out", out, "--slurm"}, tmp, bin.string() + ":/bin:/usr/bin");
  EXPECT_EQ(sub.exit_status, 0) << sub.output;
  EXPECT_NE(sub.output.find("submitted job array 4242"), std::string::npos) << sub.output;
  EXPECT_EQ(slurp(bin / "args"), "--parsable " + (fs::path(out) / "sweep.sbatch").string() + "\n");
}

TEST(SweepCli, TheMdModelRunsThroughTheSameMachinery) {
  // Model-agnostic: `granclock md` writes the same files as `granclock flux`.
  TempDir tmp;
  const auto plan = write_text(tmp / "md.toml", R"([sweep]
model = "md"
replicas = 2
axes.drive.v_prime = [0.8, 1.2]
[run]
t_end = 5.0
t_skip = 0.0
dt_sample = 1.0
)")
                        .string();
  const auto out = tmp / "out";
  const auto r = run({"sweep", plan, "--out", out.string(), "-j", "2", "--no-plot"}, tmp);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const auto table = slurp(out / "phase_diagram.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 5) << table;
  const auto runs = expand_plan(load_plan(plan));
  const RunStore store(out);
  for (const auto& run : runs) {
    EXPECT_EQ(store.status(run), RunStatus::Complete);
    EXPECT_TRUE(fs::exists(store.run_dir(run) / "out" / "counts.csv"));
  }
  EXPECT_NE(runs[0].seed, runs[1].seed);
}

// An MD run cut short by the death of its sweep continues from its checkpoint when the sweep is
// started again (not from t = 0), and ends with the counts of the run that was never cut.
TEST(SweepCli, KilledMdSweepResumesItsRunsFromTheirCheckpoints) {
  TempDir tmp;
  const auto plan = write_text(tmp / "md.toml", R"([sweep]
model = "md"
axes.drive.v_prime = [0.85, 0.9]
[gas]
N0 = 1600
[run]
t_end = 1500.0
t_skip = 0.0
dt_sample = 10.0
[md]
rebase_interval = 10.0
checkpoint_every = 1
progress_interval = 0.0
)")
                        .string();
  const auto ref = tmp / "reference", cut = tmp / "interrupted";
  const auto r0 = run({"sweep", plan, "--out", ref.string(), "-j", "2", "--no-plot"}, tmp);
  ASSERT_EQ(r0.exit_status, 0) << r0.output;

  const pid_t pid = start({"sweep", plan, "--out", cut.string(), "-j", "2", "--no-plot"}, tmp / "cut.log");
  const auto runs = expand_plan(load_plan(plan));
  const RunStore ref_store(ref), cut_store(cut);
  auto checkpoints = [&] {
    int n = 0;
    for (const auto& r : runs) n += fs::exists(cut_store.run_dir(r) / "out" / "checkpoint.bin") ? 1 : 0;
    return n;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (checkpoints() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  const int st = wait_status(pid);
  ASSERT_TRUE(WIFSIGNALED(st)) << "the sweep ended before it was killed";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // its children die with it

  const auto r1 = run({"sweep", plan, "--out", cut.string(), "-j", "2", "--no-plot"}, tmp);
  ASSERT_EQ(r1.exit_status, 0) << r1.output;
  for (const auto& r : runs) {
    const auto dir = cut_store.run_dir(r);
    EXPECT_EQ(cut_store.status(r), RunStatus::Complete);
    EXPECT_EQ(history_count(dir, "resume"), 1) << dir;  // continued, not started over
    EXPECT_EQ(slurp(dir / "out" / "counts.csv"), slurp(ref_store.run_dir(r) / "out" / "counts.csv")) << dir;
    EXPECT_FALSE(fs::exists(dir / "out" / "checkpoint.bin"));
  }
}
