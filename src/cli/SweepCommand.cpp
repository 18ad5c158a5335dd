// `granclock sweep PLAN --out DIR`: parameter sweeps on local cores or as Slurm job arrays, with
// resumption, collection into phase_diagram.csv and the phase diagram figure (docs/SWEEP.md).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

#include "cli/Commands.hpp"
#include "sweep/Collect.hpp"
#include "sweep/LocalRunner.hpp"
#include "sweep/Plan.hpp"
#include "sweep/Refine.hpp"
#include "sweep/RunCopy.hpp"
#include "sweep/RunStore.hpp"
#include "sweep/Slurm.hpp"

namespace granclock::cli {

namespace {

namespace fs = std::filesystem;
using namespace granclock::sweep;

struct SweepOptions {
  std::string plan_file;
  std::string out_dir;
  int jobs = 0;  // 0: every usable core
  bool retry_failed = false;
  bool collect = false;
  bool no_plot = false;
  bool status = false;
  bool slurm = false;
  bool dry_run = false;
  bool wait = false;
  int task = -1;
  int chunk = 0;                          // 0: sweep.chunk of the plan
  std::string refine;                     // AXIS:STEP: bisect where neighbouring majorities differ
  std::string import_from;                // another sweep directory of the plan: its complete runs
  std::string export_to;                  // a results-only copy of the complete runs
  std::vector<std::string> export_files;  // out/ files the export keeps (default: summary.json)
  std::vector<std::string> export_first;  // ... and for the first replica of each point only
  SlurmOptions slurm_opt;
};

// A typo in sweep.model should fail once, before hundreds of runs fail one by one.
void check_model(const SweepPlan& plan, const CLI::App& app) {
  if (plan.command.size() < 2 || plan.command[0] != "{exe}" || plan.command[1] != "{model}") return;  // custom
  bool known = plan.model != "sweep";
  try {
    (void)app.get_subcommand(plan.model);
  } catch (const CLI::OptionNotFound&) {
    known = false;
  }
  if (!known) {
    throw ConfigError(
        fmt::format("sweep.model = \"{}\": not a granclock sub-command that runs a model (e.g. flux, md)", plan.model));
  }
}

// The default command asks for --no-plot (a figure per run is wasted time in a sweep); a model
// sub-command without that flag gets the command without it.
SweepPlan adapt_command(SweepPlan plan, const CLI::App& app) {
  if (plan.command != kDefaultCommand) return plan;
  try {
    if (app.get_subcommand(plan.model)->get_option_no_throw("--no-plot") == nullptr) plan.command.pop_back();
  } catch (const CLI::OptionNotFound&) {  // an unknown model: check_model says so
  }
  return plan;
}

void report_failures(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store,
                     const std::vector<int>& failed) {
  for (int i : failed) {
    const auto& run = runs[static_cast<std::size_t>(i)];
    const auto f = store.failure(run).value_or(nlohmann::json::object());
    fmt::print(stderr, "  FAILED run {} [{}] {}: {}\n    log: {}\n", run.index, axes_text(plan, run), run.id,
               f.value("reason", std::string("?")), (store.run_dir(run) / files::kLog).string());
    std::string tail = tail_lines(store.run_dir(run) / files::kLog, 5);
    for (std::size_t pos = 0; pos < tail.size();) {
      const auto end = tail.find('\n', pos);
      fmt::print(stderr, "      | {}\n", tail.substr(pos, end - pos));
      pos = end == std::string::npos ? tail.size() : end + 1;
    }
  }
}

[[noreturn]] void exit_on_signal(int sig) {
  fmt::print(stderr, "sweep: stopped by signal {}; run the same command again to resume\n", sig);
  std::fflush(nullptr);
  std::exit(128 + sig);
}

int finish_local(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store,
                 const LocalResult& r) {
  if (r.signal) exit_on_signal(r.signal);
  report_failures(plan, runs, store, r.failed_runs);
  const int failed = r.failed + r.failed_before;
  if (r.all_complete()) return 0;
  std::string msg = fmt::format("{} of {} runs not complete", r.total - r.complete_before - r.completed, r.total);
  if (failed) msg += fmt::format(" ({} failed; redo them with --retry-failed)", failed);
  if (r.busy) msg += fmt::format(" ({} held by another process)", r.busy);
  throw std::runtime_error(msg);
}

void run_collect(const SweepOptions& o, const SweepPlan& plan, const std::vector<SweepRun>& runs,
                 const RunStore& store) {
  const auto res = collect(plan, runs, store, !o.no_plot);
  fmt::print("collected {} of {} runs into {}\n", res.rows, runs.size(), res.table.string());
  fmt::print("per point (shares of states with 95 % intervals, majority, cluster lifetime): {}\n", res.states.string());
  if (res.plotted) {
    fmt::print("phase diagram: {} (.png, .svg)\n", (store.dir() / kPlotScript).string());
    fmt::print("cluster lifetimes: {} (.png, .svg)\n", (store.dir() / kLifetimeScript).string());
  }
  if (!res.plot_note.empty()) fmt::print("{}\n", res.plot_note);
  if (res.failed || res.pending) {
    fmt::print(stderr, "sweep: not collected: {} failed, {} not complete (see granclock sweep ... --status)\n",
               res.failed, res.pending);
  }
  if (res.rows == 0) throw std::runtime_error("nothing to collect: no run of the plan is complete in " + o.out_dir);
}

// "216 runs (72 points, 18 of them refined, x 3 replicas)": the runs a refinement added included.
std::string runs_shape(const SweepPlan& plan, const std::vector<SweepRun>& runs) {
  const std::size_t points = runs.size() / static_cast<std::size_t>(plan.replicas);
  const std::size_t refined = points - std::min(points, point_count(plan));
  return fmt::format("{} runs ({} points{} x {} replica{})", runs.size(), points,
                     refined > 0 ? fmt::format(", {} of them refined,", refined) : std::string(), plan.replicas,
                     plan.replicas == 1 ? "" : "s");
}

void run_status(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store) {
  int counts[3] = {0, 0, 0};
  std::vector<int> failed;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto st = store.status(runs[i]);
    ++counts[static_cast<int>(st)];
    if (st == RunStatus::Failed) failed.push_back(static_cast<int>(i));
  }
  fmt::print("{}: {}: {} complete, {} failed, {} pending\n", store.dir().string(), runs_shape(plan, runs), counts[1],
             counts[2], counts[0]);
  report_failures(plan, runs, store, failed);
}

int jobs_for_task(int requested) {
  if (requested > 0) return requested;
  if (const char* c = std::getenv("SLURM_CPUS_PER_TASK")) {
    const int n = std::atoi(c);
    if (n > 0) return n;
  }
  return 1;
}

void run_slurm(const SweepOptions& o, const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store,
               const fs::path& exe, const CLI::App& app) {
  SlurmOptions so = o.slurm_opt;
  so.chunk = o.chunk > 0 ? o.chunk : plan.chunk;
  so.retry_failed = o.retry_failed;
  check_slurm_options(so);
  check_model(plan, app);
  store.write_manifest(plan, runs);
  const auto tasks = tasks_with_work(runs, store, so.chunk, so.retry_failed);
  const int n_tasks = task_count(runs.size(), so.chunk);
  if (tasks.empty()) {
    fmt::print("all {} runs are complete or failed (failed ones are redone with --retry-failed); nothing to submit\n",
               runs.size());
    return;
  }
  const auto script = write_sbatch_script(plan, store, so, tasks, exe);
  fmt::print("wrote {}: {} of {} array tasks ({} run{} each), --array={}\n", script.string(), tasks.size(), n_tasks,
             so.chunk, so.chunk > 1 ? "s" : "", array_spec(tasks, so.array_limit));
  if (o.dry_run) {
    fmt::print(
        "dry run: submit with\n  sbatch {}\nthen, when it has finished,\n  granclock sweep {} --out {} --collect\n",
        shell_quote(script.string()), shell_quote(o.plan_file), shell_quote(o.out_dir));
    return;
  }
  const auto sbatch = find_in_path("sbatch");
  if (!sbatch) {
    throw std::runtime_error(
        fmt::format("sbatch not found in PATH: submit {} on a machine with Slurm (sbatch {}), or "
                    "use --dry-run to only write the script",
                    script.string(), shell_quote(script.string())));
  }
  std::vector<std::string> argv{sbatch->string(), "--parsable"};
  if (o.wait) argv.emplace_back("--wait");
  argv.push_back(script.string());
  if (o.wait) fmt::print("submitting and waiting for the array to finish...\n");
  std::fflush(stdout);
  const auto out = run_capture(argv);
  const bool ok = WIFEXITED(out.status) && WEXITSTATUS(out.status) == 0;
  std::string job = out.output.substr(0, out.output.find_first_of(";\n"));
  if (!ok && !o.wait)
    throw std::runtime_error(fmt::format("sbatch failed ({}): {}", describe_wait_status(out.status), out.output));
  if (!o.wait) {
    fmt::print("submitted job array {}; follow it with `squeue -j {}`; task logs in {}\n", job, job,
               (store.dir() / kSlurmDir).string());
    return;
  }
  // sbatch --wait returns when every task has ended; its status is the array's worst.
  fmt::print("job array {} finished ({})\n", job, describe_wait_status(out.status));
  if (!ok) fmt::print(stderr, "{}", out.output);
  run_status(plan, runs, store);
  for (const auto& r : runs)
    if (store.status(r) != RunStatus::Complete) throw std::runtime_error("the job array left runs not complete");
}

// Rounds of local runs and refinement until no neighbours with different majorities are more than
// STEP apart; each round's points are recorded before they run, so a stopped refinement resumes.
void run_refine(const SweepOptions& o, const SweepPlan& plan, const RunStore& store, const LocalOptions& lo) {
  const RefineSpec spec = parse_refine(o.refine, plan);
  const auto last = refine_locally(plan, store, spec, lo, [&](const RefineRound& r) {
    finish_local(plan, r.runs, store, r.result);  // stops (throws) on failures and signals
    fmt::print(stderr, "sweep: refine round {}: {} complete\n", r.round, runs_shape(plan, r.runs));
    if (!r.fresh.empty()) fmt::print(stderr, "sweep: refine round {}: {} new point(s)\n", r.round + 1, r.fresh.size());
    return true;
  });
  fmt::print("refined along {} down to {:g}: {}\n", plan.axes[static_cast<std::size_t>(spec.axis)].key, spec.step,
             runs_shape(plan, last.runs));
  run_collect(o, plan, last.runs, store);
}

// --import SRC / --export DST: complete runs copied between two directories of the same plan.
void run_copy(const SweepOptions& o, const SweepPlan& plan, const RunStore& store) {
  if (!o.import_from.empty()) {
    const auto r = copy_complete_runs(plan, RunStore(o.import_from), store, {});
    fmt::print("{}\n", copy_summary(r, o.import_from));
    return run_status(plan, all_runs(plan, store), store);
  }
  RunCopyOptions co = export_options(o.export_files);
  co.first_replica_out_files = o.export_first;
  for (const auto& [option, names] :
       {std::pair{"--export-files", &co.out_files}, std::pair{"--export-first-files", &co.first_replica_out_files}}) {
    for (const auto& f : *names) {
      if (f.empty() || fs::path(f).is_absolute() || f.find("..") != std::string::npos)
        throw ConfigError(fmt::format("{}: '{}' is not a file name inside a run's out/ directory", option, f));
    }
  }
  const auto r = copy_complete_runs(plan, store, RunStore(o.export_to), co);
  fmt::print(
      "{} into {} (out/ files kept: {}{})\n", copy_summary(r, o.out_dir), o.export_to, fmt::join(co.out_files, ", "),
      co.first_replica_out_files.empty()
          ? std::string()
          : fmt::format("; for each point's first replica also {}", fmt::join(co.first_replica_out_files, ", ")));
}

void run_sweep(const SweepOptions& o, const CLI::App& app) {
  const SweepPlan plan = adapt_command(load_plan(o.plan_file), app);
  const RunStore store(o.out_dir);
  if (!o.import_from.empty() || !o.export_to.empty()) return run_copy(o, plan, store);
  const auto runs = all_runs(plan, store);  // the plan's points and those a refinement added
  const fs::path exe = self_executable();
  if (o.collect) return run_collect(o, plan, runs, store);
  if (o.status) return run_status(plan, runs, store);
  if (o.slurm) return run_slurm(o, plan, runs, store, exe, app);

  LocalOptions lo;
  lo.exe = exe;
  lo.retry_failed = o.retry_failed;
  if (o.task >= 0) {
    const int chunk = o.chunk > 0 ? o.chunk : plan.chunk;
    const int n = task_count(runs.size(), chunk);
    if (o.task >= n) {
      throw ConfigError(fmt::format("--task {}: the plan has {} runs, i.e. tasks 0..{} with --chunk {}", o.task,
                                    runs.size(), n - 1, chunk));
    }
    const auto [first, last] = task_range(runs.size(), chunk, o.task);
    const std::vector<SweepRun> mine(runs.begin() + static_cast<std::ptrdiff_t>(first),
                                     runs.begin() + static_cast<std::ptrdiff_t>(last));
    lo.jobs = jobs_for_task(o.jobs);
    fmt::print(stderr, "sweep: task {} of {}: runs {}..{} on {} worker(s)\n", o.task, n, first, last - 1, lo.jobs);
    const auto r = run_local(plan, mine, store, lo);
    if (finish_local(plan, mine, store, r) != 0) throw std::runtime_error("task incomplete");
    return;
  }
  lo.jobs = o.jobs > 0 ? o.jobs : available_cpus();
  lo.redraw = ::isatty(STDERR_FILENO) != 0;
  if (!o.refine.empty()) {
    check_model(plan, app);
    return run_refine(o, plan, store, lo);
  }
  check_model(plan, app);
  store.write_manifest(plan, runs);
  fmt::print(stderr, "sweep: {} of '{}' in {} on {} worker(s)\n", runs_shape(plan, runs), plan.model,
             store.dir().string(), lo.jobs);
  const auto r = run_local(plan, runs, store, lo);
  finish_local(plan, runs, store, r);
  fmt::print("all {} runs complete ({} now, {} before)\n", r.total, r.completed, r.complete_before);
  // A finished local sweep is collected at once, so one command gives the table and the figure.
  run_collect(o, plan, runs, store);
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("sweep", "parameter sweep: local workers or a Slurm job array, resumable (docs/SWEEP.md)");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("plan", o->plan_file, "sweep plan (TOML: base configuration + [sweep] table)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out_dir, "sweep directory (created; holds one directory per run)")->required();
  cmd->add_option("-j,--jobs", o->jobs,
                  "concurrent runs (default: every usable core; --task: $SLURM_CPUS_PER_TASK or 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--retry-failed", o->retry_failed, "also redo runs whose last attempt failed");
  auto* collect = cmd->add_flag("--collect", o->collect, "gather complete runs into phase_diagram.csv and draw it");
  auto* refine = cmd->add_option("--refine", o->refine,
                                 "AXIS:STEP: run locally, then bisect along the numeric AXIS between neighbouring "
                                 "points whose majority states differ, round after round, down to STEP (resumable)");
  cmd->add_flag("--no-plot", o->no_plot, "collect the tables only, no figure");
  auto* status = cmd->add_flag("--status", o->status, "count complete / failed / pending runs and show failures");
  auto* slurm = cmd->add_flag("--slurm", o->slurm, "write DIR/sweep.sbatch (a job array) and submit it with sbatch");
  auto* task = cmd->add_option("--task", o->task, "run array task ID's chunk of runs (what the job array calls)")
                   ->check(CLI::NonNegativeNumber);
  cmd->add_option("--chunk", o->chunk, "runs per array task (default: sweep.chunk, 1)")->check(CLI::PositiveNumber);
  cmd->add_option("--array-limit", o->slurm_opt.array_limit, "--slurm: at most M array tasks at once")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--partition", o->slurm_opt.partition, "--slurm: partition");
  cmd->add_option("--time", o->slurm_opt.time_limit, "--slurm: time limit per task, e.g. 01:00:00");
  cmd->add_option("--cpus-per-task", o->slurm_opt.cpus_per_task, "--slurm: CPUs (and workers) per task")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--job-name", o->slurm_opt.job_name, "--slurm: job name (default granclock-sweep)");
  cmd->add_flag("--dry-run", o->dry_run, "--slurm: write the script and print how to submit it");
  cmd->add_flag("--wait", o->wait, "--slurm: wait until the array has finished (sbatch --wait)");
  auto* import_opt = cmd->add_option("--import", o->import_from,
                                     "copy the complete runs of this plan from another sweep directory (or an "
                                     "--export of one) into DIR, which then resumes with the rest")
                         ->check(CLI::ExistingDirectory);
  auto* export_opt = cmd->add_option("--export", o->export_to,
                                     "copy DIR's complete runs, results only, into a new sweep directory small "
                                     "enough to commit; --collect and --import read it");
  cmd->add_option("--export-files", o->export_files,
                  "--export: the out/ files to keep per run (default: summary.json, what --collect reads)")
      ->delimiter(',')
      ->needs(export_opt);
  cmd->add_option("--export-first-files", o->export_first,
                  "--export: more out/ files to keep for the first replica of each point only (e.g. counts.csv, "
                  "the run a report draws)")
      ->delimiter(',')
      ->needs(export_opt);
  for (auto* opt : {import_opt, export_opt})
    opt->excludes(collect)->excludes(status)->excludes(slurm)->excludes(task)->excludes(refine);
  import_opt->excludes(export_opt);
  collect->excludes(status)->excludes(slurm)->excludes(task);
  status->excludes(slurm)->excludes(task);
  slurm->excludes(task);
  refine->excludes(collect)->excludes(status)->excludes(slurm)->excludes(task);
  cmd->callback([o, &app] { run_sweep(*o, app); });
}

}  // namespace granclock::cli
