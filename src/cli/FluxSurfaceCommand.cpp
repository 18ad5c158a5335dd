// `granclock flux-surface`: the window fluxes F_l(N_l, N_h) and F_h(N_l, N_h) measured in the MD
// (md/FluxProbe.hpp, docs/MODEL.md §5.11) over a grid of contents and v', written as the table
// flux.law = "measured" reads (flux/FluxSurface.hpp). Every probe is appended to the table as it
// completes, so a stopped measurement loses at most the probes in flight and resumes from the file.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "cli/Commands.hpp"
#include "core/StopSignals.hpp"
#include "flux/FluxSurface.hpp"
#include "md/FluxProbe.hpp"

namespace granclock::cli {

namespace {

struct SurfaceOptions {
  RunOptions run;
  std::string table;
  std::vector<double> v_primes{0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.9, 1.0};
  std::vector<int> light{0, 10, 25, 50, 100, 200, 400, 700, 1000, 1440};
  std::vector<int> heavy{0, 5, 15, 40, 100, 200, 400, 640, 960};
  int max_total = 0;  // 0: gas.N0
  double t_warm = 1000, t_measure = 4000;
  int jobs = 0;
};

using Content = std::tuple<double, int, int>;  // v', N_l, N_h

// The grid: every (N_l, N_h) of the two lists with 1 <= N_l + N_h <= max_total, and the corners of
// the region a cell of max_total spheres reaches (N_l + N_h = max_total at the largest heavy count).
std::vector<Content> contents(const SurfaceOptions& o, int max_total) {
  std::set<std::pair<int, int>> nn;
  for (int h : o.heavy) {
    for (int l : o.light)
      if (l + h >= 1 && l + h <= max_total) nn.insert({l, h});
  }
  const int h_max = *std::max_element(o.heavy.begin(), o.heavy.end());
  const int l_max = *std::max_element(o.light.begin(), o.light.end());
  if (max_total - h_max >= 0 && max_total - h_max <= l_max) nn.insert({max_total - h_max, h_max});
  if (max_total - l_max >= 0 && max_total - l_max <= h_max) nn.insert({l_max, max_total - l_max});
  std::vector<Content> out;
  for (double v : o.v_primes)
    for (const auto& [l, h] : nn) out.emplace_back(v, l, h);
  return out;
}

// A table already there: it must be this cell's; its probes are not run again.
std::set<Content> probes_done(const std::filesystem::path& file, const Config& cfg) {
  std::set<Content> done;
  if (!std::filesystem::exists(file)) return done;
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  const flux::FluxSurfaceTable t = flux::parse_flux_surface(text.str(), file.string());
  if (t.cell != flux::flux_surface_cell(cfg)) {
    throw ConfigError(
        fmt::format("--out {}: holds a table of another cell (its '# key = value' lines differ from "
                    "this configuration's); choose another --out",
                    file.string()));
  }
  for (const auto& r : t.rows) done.insert({r.v_prime, r.n_light, r.n_heavy});
  return done;
}

void run_flux_surface(const SurfaceOptions& o) {
  const Config base = load_config(o.run.source());
  const int max_total = o.max_total > 0 ? o.max_total : base.gas.N0;
  const std::filesystem::path file = o.table;
  const std::set<Content> done = probes_done(file, base);
  std::vector<Content> todo;
  for (const auto& c : contents(o, max_total))
    if (!done.contains(c)) todo.push_back(c);
  // Largest contents first: they take longest, and the workers finish together.
  std::stable_sort(todo.begin(), todo.end(), [](const Content& a, const Content& b) {
    return std::get<1>(a) + std::get<2>(a) > std::get<1>(b) + std::get<2>(b);
  });
  if (!std::filesystem::exists(file)) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << flux::format_flux_surface_header(base);
  }
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  fmt::print(stderr, "flux-surface: {} probes to run ({} in {} already), {} workers, t_warm = {}, t_measure = {}\n",
             todo.size(), done.size(), file.string(), jobs, o.t_warm, o.t_measure);
  const StopSignals signals;
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::exception_ptr failure;
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    try {
      for (std::size_t k; (k = next++) < todo.size();) {
        if (stop_signal() != 0) return;
        const auto [v, l, h] = todo[k];
        Config cfg = base;
        cfg.drive.v_prime = v;
        const auto t0 = std::chrono::steady_clock::now();
        const md::FluxProbeResult r =
            md::probe_window_flux(cfg, {l, h, o.t_warm, o.t_measure}, [] { return stop_signal() != 0; });
        if (!r.complete) return;
        flux::FluxSurfaceRow row{
            v,           l,
            h,           r.t_measured,
            r.crossings, r.temperature,
            r.events,    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
        const std::lock_guard lock(mutex);
        std::ofstream(file, std::ios::app) << flux::format_flux_surface_row(row);
        ++finished;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        fmt::print(
            stderr,
            "flux-surface: {}/{} v' = {} N_l = {} N_h = {}: F_l = {:.4g}, F_h = {:.4g} ({:.1f} s) | {:.0f} s elapsed\n",
            finished, todo.size(), v, l, h, r.flux(0), r.flux(1), row.wall_seconds, el);
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      next = todo.size();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(jobs));
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (stop_signal() != 0) {
    fmt::print(stderr,
               "flux-surface: stopped by signal {}; {} probes kept in {}; run the same command again to resume\n",
               stop_signal(), finished, file.string());
    std::exit(128 + stop_signal());
  }
  fmt::print("wrote {} ({} probes)\n", file.string(), done.size() + finished);
}

}  // namespace

void register_flux_surface_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("flux-surface",
                                 "measure the window fluxes F_l(N_l, N_h), F_h(N_l, N_h) in the MD for flux.law = "
                                 "measured (MODEL.md 5.11)");
  auto o = std::make_shared<SurfaceOptions>();
  cmd->add_option("config", o->run.config_file, "TOML configuration file (default: docs/MODEL.md defaults)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set,-s", o->run.overrides, "override a key: section.key=value (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_option("--out,-o", o->table, "the table (CSV); an existing one of the same cell is continued")->required();
  cmd->add_option("--v-prime", o->v_primes, "v' values, comma-separated (default: the MD phase diagram's)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  cmd->add_option("--light", o->light, "light counts N_l of the grid, comma-separated")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--heavy", o->heavy, "heavy counts N_h of the grid, comma-separated")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-total", o->max_total, "largest content N_l + N_h (default: gas.N0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--t-warm", o->t_warm, "simulated time before counting (default 1000)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--t-measure", o->t_measure, "simulated time of counting (default 4000)")->check(CLI::PositiveNumber);
  cmd->add_option("--jobs,-j", o->jobs, "worker threads (default: the cores)")->check(CLI::NonNegativeNumber);
  cmd->callback([o] { run_flux_surface(*o); });
}

}  // namespace granclock::cli
