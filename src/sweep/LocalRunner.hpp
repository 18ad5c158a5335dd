#pragma once
// Runs a sweep's runs on N local worker processes: each run is the plan's command (by default
// `granclock MODEL config.toml --out out --no-plot`) as a child process, its stdout and stderr in
// log.txt; the sweep marks the run complete (atomically) after the child exited with status 0
// and left a valid out/summary.json. Complete runs are skipped, so re-running resumes.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/Plan.hpp"
#include "sweep/RunStore.hpp"

namespace granclock::sweep {

struct LocalOptions {
  int jobs = 1;                  // concurrent runs
  bool retry_failed = false;     // also redo runs that failed before
  std::filesystem::path exe;     // substituted for {exe}
  std::FILE* progress = stderr;  // progress and per-run events; nullptr: silent
  bool redraw = false;           // progress as one redrawn line (a terminal) instead of log lines
  std::string label = "sweep";   // first word of the progress lines
  double busy_grace_s = 10.0;    // how long to wait for runs claimed by another process
};

struct LocalResult {
  int total = 0;                 // runs handed in
  int complete_before = 0;       // already complete: skipped
  int completed = 0;             // completed by this call
  int failed = 0;                // failed in this call
  int failed_before = 0;         // failed earlier and not retried
  int busy = 0;                  // held by another process until the end
  int interrupted = 0;           // stopped by SIGINT / SIGTERM (neither complete nor failed)
  int signal = 0;                // the signal that stopped the sweep, 0 if none
  std::vector<int> failed_runs;  // positions in the runs vector: failed now or before
  [[nodiscard]] bool all_complete() const { return complete_before + completed == total; }
};

// Replaces the placeholders of plan.command for one run (see kDefaultCommand).
[[nodiscard]] std::vector<std::string> run_command(const SweepPlan& plan, const SweepRun& run, const RunStore& store,
                                                   const std::filesystem::path& exe);
// Whether an attempt at this run continues an interrupted MD run from its checkpoint instead of
// starting over: model md with the default command, and out/checkpoint.bin left by the last
// attempt. The command is then `granclock md --resume --out OUT --no-plot`, whose outputs are those
// of an uninterrupted run (docs/MD_ENGINE.md).
[[nodiscard]] bool resumes_from_checkpoint(const SweepPlan& plan, const SweepRun& run, const RunStore& store);

// SIGINT and SIGTERM stop the launching of runs, are passed on to running children, and make the
// call return (result.signal set) once every child has exited.
LocalResult run_local(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store,
                      const LocalOptions& options);

// "1:02:03" (hours:minutes:seconds, rounded) for progress lines and ETAs; "--" when not finite.
[[nodiscard]] std::string duration_text(double seconds);

// "exit status 3" / "killed by signal 9 (Killed)" from a waitpid status.
[[nodiscard]] std::string describe_wait_status(int status);
// The usable CPUs of this process (its affinity mask), at least 1.
[[nodiscard]] int available_cpus();
// The path of the running executable (/proc/self/exe).
[[nodiscard]] std::filesystem::path self_executable();

}  // namespace granclock::sweep
