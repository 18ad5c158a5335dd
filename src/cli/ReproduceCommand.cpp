// `granclock reproduce`: re-runs the paper (flux model in this process; the MD as resumable sweeps,
// locally or as Slurm job arrays) and writes DIR/index.html + DIR/report.md (report/ReproduceReport).
//   [1/5] flux model phase diagram   [2/5] flux model runs (Fig. 3)   [3/5] MD states (Fig. 1a-c)
//   [4/5] MD phase diagram (Fig. 1d) [5/5] figures and report
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <mutex>
#include <thread>

#include "cli/Commands.hpp"
#include "cli/Version.hpp"
#include "flux/Attractors.hpp"
#include "flux/FluxLaws.hpp"
#include "flux/FluxRun.hpp"
#include "flux/Hopping.hpp"
#include "flux/Stability.hpp"
#include "io/ConfigFile.hpp"
#include "io/OutputLayout.hpp"
#include "io/Summary.hpp"
#include "io/SummaryKeys.hpp"
#include "report/FluxModelTest.hpp"
#include "report/ReproduceReport.hpp"
#include "sweep/LocalRunner.hpp"
#include "sweep/Plan.hpp"
#include "sweep/Refine.hpp"
#include "sweep/RunCopy.hpp"
#include "sweep/RunStore.hpp"
#include "sweep/Slurm.hpp"

namespace granclock::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct ReproduceOptions {
  std::string out = "out/reproduce";
  std::string scale = "quick";
  unsigned jobs = 0;  // 0: every usable core
  bool no_run = false;
  bool slurm = false;
  std::string partition, time_limit;
  std::uint64_t seed = 0;  // master seed: the MD plans' run.seed (replica seeds derive from it), the noisy seeds
  std::string import_dir;  // results of the MD sweeps (DIR/<sweep>/) copied in before they run
  std::string export_dir;  // the MD sweeps' complete runs, results only, copied out after they ran
};

constexpr int kStages = 5;

void stage(int k, const std::string& what) {
  fmt::print(stderr, "reproduce [{}/{}] {}\n", k, kStages, what);
  std::fflush(stderr);
}

// "reproduce: WHAT d/n points | elapsed, ETA" on stderr while worker threads compute independent
// points (tick() is called from them): one updating line on a terminal, every 250 ms, else a line
// every 15 s; finish() prints "reproduce: WHAT n points in T".
class PointProgress {
 public:
  explicit PointProgress(std::string what) : what_(std::move(what)) {}
  void tick(std::size_t done, std::size_t total) {
    const std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    if (now - last_ < (tty_ ? std::chrono::milliseconds(250) : std::chrono::milliseconds(15000))) return;
    last_ = now;
    const double el = std::chrono::duration<double>(now - t0_).count();
    const std::string eta = done ? sweep::duration_text(el / double(done) * double(total - done)) : "--";
    fmt::print(stderr, "{}reproduce: {} {}/{} points | {} elapsed, ETA {}{}", tty_ ? "\r\033[K" : "", what_, done,
               total, sweep::duration_text(el), eta, tty_ ? "" : "\n");
    std::fflush(stderr);
  }
  void finish(std::size_t total) {
    const std::lock_guard lock(mutex_);
    if (tty_) fmt::print(stderr, "\r\033[K");
    fmt::print(stderr, "reproduce: {} {} points in {}\n", what_, total,
               sweep::duration_text(std::chrono::duration<double>(Clock::now() - t0_).count()));
    std::fflush(stderr);
  }

 private:
  std::string what_;
  Clock::time_point t0_ = Clock::now(), last_ = t0_;
  bool tty_ = ::isatty(STDERR_FILENO) != 0;
  std::mutex mutex_;
};

// Deterministic flux model over a (phi_h, v') grid on all cores (no files), with the
// homogeneous state's linear-stability prediction at each point; progress on stderr.
// temperature_scale != 1: the paper's law with its temperature scaled (no stability then).
void flux_scan(const Config& base, const std::vector<double>& phis, const std::vector<double>& vs, unsigned workers,
               std::vector<report::StatePoint>& states, std::vector<report::StatePoint>& stability,
               double temperature_scale = 1.0) {
  for (double p : phis) {
    for (double v : vs) {
      report::StatePoint point;
      point.v_prime = v;
      point.phi_h = p;
      states.push_back(point);
    }
  }
  stability = states;
  std::atomic<std::size_t> next{0}, done{0};
  PointProgress progress("flux scan");
  auto work = [&] {
    for (std::size_t i; (i = next++) < states.size();) {
      Config c = base;
      c.gas.phi_h = states[i].phi_h;
      c.drive.v_prime = states[i].v_prime;
      const auto run = temperature_scale == 1.0 ? flux::run_flux_model(c)
                                                : flux::run_flux_model(c, flux::PaperFluxLaw(c, temperature_scale));
      states[i].state = analysis::to_string(analysis::analyse_clustering(run.counts, clustering_params(c)).state);
      if (temperature_scale == 1.0) stability[i].state = flux::homogeneous_stability(c).prediction;
      progress.tick(++done, states.size());
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  progress.finish(states.size());
}

report::RunResult flux_run(const Config& c, const fs::path& dir, const std::string& label) {
  report::RunResult r;
  r.label = label;
  r.out = dir;
  r.config = c;
  r.summary = run_flux_to_dir(c, dir, false);
  r.complete = true;
  return r;
}

[[noreturn]] void stopped(int sig) {
  fmt::print(stderr, "reproduce: stopped by signal {}; run the same command again to resume\n", sig);
  std::fflush(nullptr);
  std::exit(128 + sig);
}

// The deterministic model's cycles at `at` (Fig. 3's point), their continuation in v' (and in
// phi_h where the scale asks for it), the
// Lyapunov exponent, and the noisy model's hopping against K (docs/MODEL.md §5.9-5.10).
report::AttractorData gather_attractors(const Config& at, const report::ReproduceScale& scale, std::uint64_t seed,
                                        int jobs) {
  report::AttractorData a;
  Config c = at;
  c.flux.noise_K = 0;
  a.computed = true;
  a.v_prime = c.drive.v_prime;
  a.phi_h = c.gas.phi_h;
  a.continue_from = scale.cycle_v_from;
  a.continue_to = scale.cycle_v_to;
  a.cycles = flux::find_flux_cycles(c);
  if (!a.cycles.cycles.empty()) {
    const auto& first = a.cycles.cycles.front();
    const double T = first.orbit.T;
    const auto ly = flux::flux_lyapunov_over_periods(c, T);
    a.lyapunov = ly.largest();
    a.lyapunov_error = ly.error();
    a.lyapunov_second = ly.spectrum.exponents.at(1);
    a.lyapunov_time = ly.spectrum.time;
    // One direction: the other is its mirror image (the same multipliers; tests/flux/test_periodic_orbit).
    if (a.continue_from < a.v_prime && a.v_prime < a.continue_to) {
      a.branches.push_back(flux::continue_flux_cycle(c, "drive.v_prime", a.continue_from, a.continue_to, first, {},
                                                     scale.cycle_period_factor * T));
    }
  }
  a.homogeneous = flux::homogeneous_bifurcations(c, "drive.v_prime", a.continue_from, a.continue_to);
  a.phi_from = scale.cycle_phi_from;
  a.phi_to = scale.cycle_phi_to;
  if (a.phi_from < a.phi_h && a.phi_h < a.phi_to) {
    if (!a.cycles.cycles.empty()) {
      const auto& first = a.cycles.cycles.front();
      a.phi_branches.push_back(flux::continue_flux_cycle(c, "gas.phi_h", a.phi_from, a.phi_to, first, {},
                                                         scale.cycle_period_factor * first.orbit.T));
    }
    a.phi_homogeneous = flux::homogeneous_bifurcations(c, "gas.phi_h", a.phi_from, a.phi_to);
  }
  Config h = c;
  h.run.t_end = scale.hopping_t_end;
  h.run.t_skip = std::min(2e4, 0.1 * scale.hopping_t_end);
  h.run.seed = seed * 1000 + 100;  // apart from Fig. 3's noisy seeds 1, 2, ...
  a.hopping = flux::hopping_map(h, scale.hopping_K, scale.hopping_seeds, clustering_params(h), jobs);
  a.hopping_seeds = scale.hopping_seeds;
  a.hopping_t_end = scale.hopping_t_end;
  return a;
}

// --export: the sweep's complete runs, results only (summary.json), into DIR/<sweep>/; of the
// states sweep also the first replica's counts.csv, which Fig. 1(a-c) draws.
void export_results(const sweep::SweepPlan& plan, const sweep::RunStore& store, const fs::path& to,
                    bool with_first_counts) {
  auto options = sweep::export_options();
  if (with_first_counts) options.first_replica_out_files = {layout::kCounts.name};
  const auto r = sweep::copy_complete_runs(plan, store, sweep::RunStore(to), options);
  fmt::print(stderr, "reproduce: {} into {}\n", sweep::copy_summary(r, store.dir().string()), to.string());
}

// One MD sweep of the report: its plan written to DIR/plans, run (locally, or submitted to Slurm,
// or not at all with --no-run), then read back: one RunResult per run, complete or not.
std::vector<report::RunResult> md_sweep(const fs::path& dir, const report::MdSweepSpec& spec, const ReproduceOptions& o,
                                        int jobs) {
  const fs::path plan_file = dir / "plans" / (spec.name + ".toml");
  fs::create_directories(plan_file.parent_path());
  const std::string text = report::plan_text(spec);
  write_file_atomic(plan_file, text);
  const auto plan = sweep::parse_plan(text, plan_file.string());
  const sweep::RunStore store(dir / "sweeps" / spec.name);
  if (!o.import_dir.empty() && fs::is_directory(fs::path(o.import_dir) / spec.name)) {
    const sweep::RunStore source(fs::path(o.import_dir) / spec.name);
    const auto copied = sweep::copy_complete_runs(plan, source, store, {});
    fmt::print(stderr, "reproduce: {}: {}\n", spec.name, sweep::copy_summary(copied, source.dir().string()));
  }
  auto runs = sweep::all_runs(plan, store);  // with the points a refinement added before
  const fs::path exe = sweep::self_executable();
  if (o.slurm && !o.no_run) {
    // Through `granclock sweep --slurm`, so the job array is the sweep machinery's own.
    std::vector<std::string> argv{exe.string(), "sweep", plan_file.string(), "--out", store.dir().string(), "--slurm"};
    if (!o.partition.empty()) argv.insert(argv.end(), {"--partition", o.partition});
    if (!o.time_limit.empty()) argv.insert(argv.end(), {"--time", o.time_limit});
    const auto res = sweep::run_capture(argv);
    fmt::print(stderr, "{}", res.output);
    if (!WIFEXITED(res.status) || WEXITSTATUS(res.status) != 0) {
      throw std::runtime_error(
          fmt::format("submitting {} to Slurm failed ({})", spec.name, sweep::describe_wait_status(res.status)));
    }
  } else if (!o.no_run) {
    store.write_manifest(plan, runs);
    sweep::LocalOptions lo;
    lo.exe = exe;
    lo.jobs = jobs;
    lo.redraw = ::isatty(STDERR_FILENO) != 0;
    lo.label = "reproduce: " + spec.name;
    const auto report_round = [&](const sweep::LocalResult& r) {
      if (r.signal) stopped(r.signal);
      if (r.failed > 0 || r.failed_before > 0) {
        fmt::print(stderr, "reproduce: {} run(s) of {} failed (see {}); the report shows the others\n",
                   r.failed + r.failed_before, spec.name, store.dir().string());
      }
    };
    if (spec.refine_v_step <= 0) {
      report_round(sweep::run_local(plan, runs, store, lo));
    } else {
      // Rounds of bisection in v' where neighbouring majorities differ (sweep --refine).
      const auto refine = sweep::parse_refine(fmt::format("drive.v_prime:{}", spec.refine_v_step), plan);
      runs = sweep::refine_locally(plan, store, refine, lo, [&](const sweep::RefineRound& r) {
               report_round(r.result);
               if (!r.fresh.empty()) {
                 fmt::print(stderr, "reproduce: {}: refine round {}: {} new point(s) in v' (down to {:g})\n", spec.name,
                            r.round + 1, r.fresh.size(), spec.refine_v_step);
               }
               return true;
             }).runs;
    }
  }
  if (!o.export_dir.empty()) export_results(plan, store, fs::path(o.export_dir) / spec.name, spec.draws_first_replica);
  std::vector<report::RunResult> out;
  for (const auto& run : runs) {
    report::RunResult rr;
    rr.label = fmt::format("φ_h = {:g}, v' = {:g}", run.config.gas.phi_h, run.config.drive.v_prime);
    if (plan.replicas > 1) rr.label += fmt::format(", replica {}", run.replica + 1);
    rr.point = run.point;
    rr.replica = run.replica;
    rr.out = store.run_dir(run) / sweep::files::kOut;
    rr.config = run.config;
    rr.complete = store.status(run) == sweep::RunStatus::Complete;
    if (rr.complete) {
      rr.summary = read_json(store.summary_file(run));
      const auto marker = store.completion(run).value_or(nlohmann::json::object());
      rr.finished = marker.value("finished", std::string());
      rr.wall_seconds = marker.value("wall_seconds", -1.0);
      rr.host = marker.value("host", std::string());
    }
    out.push_back(std::move(rr));
  }
  return out;
}

std::string machine_text() {
  std::string model = "unknown CPU";
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return fmt::format("{} ({} usable cores, host {})", model, sweep::available_cpus(), sweep::host_name());
}

std::string command_text(const ReproduceOptions& o) {
  std::string c = fmt::format("granclock reproduce --scale {} --out {}", o.scale, o.out);
  if (o.seed != 0) c += fmt::format(" --seed {}", o.seed);
  if (o.slurm) c += " --slurm";
  return c;
}

// The opening line's estimate: the reference duration of the scale, scaled by a 2 s calibration of
// this host against the host that measured it (granclock bench's hs_periodic_n1600 figure), and by
// the workers (the MD is most of the time, and its runs outnumber the workers).
std::string duration_estimate(const report::ReproduceScale& scale, int jobs, const ReproduceOptions& o) {
  if (scale.name == "test") return "seconds";
  if (o.no_run || o.slurm) return "the MD runs are not run here";
  if (scale.reference_seconds <= 0 || scale.reference_rate <= 0)
    return "hours: the MD sweeps print their ETA as runs complete, and resume when run again";
  const double rate = calibrate_hs_periodic_rate(2.0);
  const double estimate = scale.reference_seconds * (scale.reference_rate / rate) * 2.0 / std::min(jobs, 2);
  return fmt::format(
      "estimated {} on this host (a 2 s calibration: {:.3g} collisions/s in granclock bench's hs_periodic_n1600, "
      "against {:.3g} on the host where this scale took {} on 2 workers); the MD sweeps print their ETA as runs "
      "complete",
      sweep::duration_text(estimate), rate, scale.reference_rate, sweep::duration_text(scale.reference_seconds));
}

void reproduce(const ReproduceOptions& o) {
  const auto t0 = Clock::now();
  auto scale = report::reproduce_scale(o.scale);
  scale.md_states.seed = scale.md_grid.seed = o.seed;
  const fs::path dir = o.out;
  fs::create_directories(dir);
  const int jobs = o.jobs > 0 ? static_cast<int>(o.jobs) : sweep::available_cpus();
  report::ReproduceData d;
  d.scale = scale;
  d.command = command_text(o);
  d.version = version_text();
  d.machine = machine_text();
  d.started = sweep::utc_now();
  d.jobs = jobs;
  fmt::print(stderr, "reproduce: scale {} into {} on {} worker(s); {}\n", scale.name, dir.string(), jobs,
             duration_estimate(scale, jobs, o));

  // [1] Flux model phase diagram: docs/MODEL.md defaults (K = 3 ring, N0 = 1600, e = e_w = 0.9, m_h/m_l = 8).
  Config base;
  if (scale.flux_t_end > 0) base.run.t_end = scale.flux_t_end;
  if (scale.flux_t_skip > 0) base.run.t_skip = scale.flux_t_skip;
  std::vector<double> vs;
  for (int i = 0; i <= 12 * scale.flux_v_per_unit / 10; ++i) vs.push_back(0.3 + i / double(scale.flux_v_per_unit));
  const std::vector<double> phis{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  stage(1, fmt::format("flux model phase diagram: {} points (deterministic, t = {:g})", vs.size() * phis.size(),
                       base.run.t_end));
  flux_scan(base, phis, vs, static_cast<unsigned>(jobs), d.flux_points, d.stability_points);
  // The same at phi_h = 0.2 with the window a sphere's centre can pass, H - 2r (Beyond the paper).
  Config narrow = base;
  narrow.cell.window_H = base.cell.window_H - 2.0;
  std::vector<report::StatePoint> unused;
  flux_scan(narrow, {0.2}, vs, static_cast<unsigned>(jobs), d.flux_points_h4, unused);
  d.flux_v_step = 1.0 / scale.flux_v_per_unit;

  // [2] Fig. 3: the middle of the oscillating window at phi_h = 0.2 (on a 0.05 grid), else the default v'.
  Config det = base;
  det.gas.phi_h = 0.2;
  double lo = 0, hi = 0;
  bool found = false;
  for (const auto& p : d.flux_points) {
    if (std::abs(p.phi_h - 0.2) > 1e-9 || p.state != "OSC") continue;
    if (!found) lo = p.v_prime;
    hi = p.v_prime;
    found = true;
  }
  if (found) {
    det.drive.v_prime = std::round(20 * 0.5 * (lo + hi)) / 20;
    d.fig3_choice = fmt::format(
        "At φ_h = 0.2 the deterministic model oscillates for v' in [{:.3f}, {:.3f}] on this grid; Fig. 3 is run in "
        "the middle of that window, v' = {:g}, all spheres starting in compartment 1 (one light sphere moved to "
        "compartment 2 as the initial asymmetry). Noise: Euler–Maruyama on each directed window flux.",
        lo, hi, det.drive.v_prime);
  } else {
    d.fig3_choice = fmt::format("At φ_h = 0.2 no v' of this grid oscillates; Fig. 3 is run at the default v' = {:g}.",
                                det.drive.v_prime);
  }
  stage(2, fmt::format("flux model runs at phi_h = 0.2, v' = {:g} (Fig. 3; {} noisy seeds)", det.drive.v_prime,
                       scale.noisy_seeds));
  d.flux_det = flux_run(det, dir / "flux" / "fig3a_deterministic", "deterministic");
  Config rev = det;
  rev.flux.initial_asymmetry = -1;
  d.flux_reversed = flux_run(rev, dir / "flux" / "deterministic_reversed", "deterministic, reversed asymmetry");
  for (int seed = 1; seed <= scale.noisy_seeds; ++seed) {
    Config c = det;
    c.flux.noise_K = 2.8;
    c.run.seed = o.seed * 1000 + static_cast<std::uint64_t>(seed);  // master seed 0: seeds 1, 2, ...
    d.flux_noisy.push_back(flux_run(c, dir / "flux" / fmt::format("noisy_seed{}", seed), fmt::format("seed {}", seed)));
  }
  fmt::print(stderr,
             "reproduce: the flux model's cycles at v' = {:g} (Floquet, Lyapunov, continuation in v') and "
             "hopping against K ({} values, {} seeds each)\n",
             det.drive.v_prime, scale.hopping_K.size(), scale.hopping_seeds);
  d.attractors = gather_attractors(det, scale, o.seed, jobs);

  // [3], [4] MD sweeps.
  const std::string how = o.no_run  ? "not run (--no-run): the report shows the runs already complete"
                          : o.slurm ? "submitted as Slurm job arrays"
                                    : fmt::format("run locally on {} worker(s)", jobs);
  stage(3, fmt::format("MD states at phi_h = 0.2, v' = 0.6 / 0.8 / 0.65, {} run(s) each, t = {:g} (Fig. 1a-c, "
                       "Fig. 2): {}",
                       scale.md_states.replicas, scale.md_states.t_end, how));
  d.md_states = md_sweep(dir, scale.md_states, o, jobs);
  // Window flux and temperature measured in each state run (read once: the report draws them), and
  // the flux model with the temperature the MD measured (its T / Eq. (3) ratio in the oscillating run).
  for (const auto& r : d.md_states) {
    if (!r.complete || !r.has_series()) continue;  // runs copied in with --import: summary.json only
    const std::string state = r.summary.value(summary_key::kState, std::string("undecided"));
    d.flux_comparisons.push_back(
        report::compare_flux_model(r.out, r.config, fmt::format("v' = {:g} ({})", r.config.drive.v_prime, state)));
    const double ratio = d.flux_comparisons.back().T_ratio;
    if (state != "OSC" || d.T_md_scale > 0 || !std::isfinite(ratio)) continue;
    d.T_md_scale = ratio;
    d.T_md_source = r.label;
    std::vector<report::StatePoint> no_stability;  // the stability analysis knows no temperature scale
    fmt::print(stderr, "reproduce: flux model with T x {:.3f} (measured in the MD run at {})\n", ratio, r.label);
    flux_scan(base, {0.2}, vs, static_cast<unsigned>(jobs), d.flux_points_T_md, no_stability, ratio);
  }
  stage(4, fmt::format("MD phase diagram: {} x {} points{}, {} run(s) each, t = {:g} (Fig. 1d): {}",
                       scale.md_grid.v_prime.size(), scale.md_grid.phi_h.size(),
                       scale.md_grid.refine_v_step > 0
                           ? fmt::format(" refined in v' down to {:g}", scale.md_grid.refine_v_step)
                           : std::string(),
                       scale.md_grid.replicas, scale.md_grid.t_end, how));
  d.md_grid = md_sweep(dir, scale.md_grid, o, jobs);
  if (o.slurm) d.md_note = "the MD runs were submitted to Slurm; run the same command again when they have finished";
  if (o.no_run) d.md_note = "drawn with --no-run from the runs complete at that time";
  d.drawn_only = o.no_run;

  // The flux law measured in the MD (data/flux_surface.csv), at the MD's points with the MD's run length.
  fmt::print(stderr, "reproduce: the flux model with the MD's measured fluxes at the MD's points\n");
  {
    PointProgress progress("measured flux model");
    d.measured_flux = report::gather_measured_flux(
        base, report::md_phase_points(d), scale.md_grid.t_end, scale.md_grid.t_skip, scale.md_grid.dt_sample,
        scale.measured_noisy_seeds, d.flux_v_step / 2, static_cast<unsigned>(jobs),
        [&progress](std::size_t done, std::size_t total) { progress.tick(done, total); });
    if (d.measured_flux.computed) progress.finish(d.measured_flux.md.size() + d.measured_flux.scan.size());
  }

  stage(5, "figures, snapshots and the report");
  d.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  report::write_reproduce_report(dir, d);
  fmt::print("reproduce: wrote {} and {} ({})\n", (dir / "index.html").string(), (dir / "report.md").string(),
             sweep::duration_text(std::chrono::duration<double>(Clock::now() - t0).count()));
}

}  // namespace

void register_reproduce_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "reproduce", "re-run the paper (MD and flux model) and write DIR/index.html and DIR/report.md with its figures");
  auto o = std::make_shared<ReproduceOptions>();
  cmd->add_option("--out,-o", o->out, "report directory")->capture_default_str();
  cmd->add_option("--scale", o->scale,
                  "quick: minutes (short MD runs, coarse grid; the first line estimates it for this host); paper: the "
                  "paper's run lengths "
                  "(hours, resumable; --slurm for a cluster); test: seconds, for the end-to-end test")
      ->check(CLI::IsMember(report::scale_names()))
      ->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "concurrent runs and threads (default: every usable core)")
      ->check(CLI::Range(1u, 1024u));
  auto* no_run = cmd->add_flag("--no-run", o->no_run,
                               "run no MD: draw the report from the MD runs already complete in DIR (e.g. while a "
                               "Slurm array is still going)");
  auto* slurm =
      cmd->add_flag("--slurm", o->slurm, "submit the MD sweeps as Slurm job arrays (granclock sweep --slurm)");
  cmd->add_option("--partition", o->partition, "--slurm: partition")->needs(slurm);
  cmd->add_option("--time", o->time_limit, "--slurm: time limit per run, e.g. 01:00:00")->needs(slurm);
  cmd->add_option("--seed", o->seed,
                  "master seed: every MD replica's seed derives from it (and the noisy flux model's); runs of "
                  "another master seed are other runs, so a report per seed shows whether its verdicts hold")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1} << 40))
      ->capture_default_str();
  cmd->add_option("--import", o->import_dir,
                  "before the MD sweeps run, copy in the complete runs of DIR/md_states and DIR/md_phase_diagram "
                  "(written by --export here or elsewhere); the sweeps then resume with the rest")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--export", o->export_dir,
                  "after the MD sweeps, copy their complete runs, results only (summary.json, about 5 kB a run), "
                  "into DIR/md_states and DIR/md_phase_diagram, small enough to commit");
  no_run->excludes(slurm);
  cmd->callback([o] { reproduce(*o); });
}

}  // namespace granclock::cli
