// `granclock md`: runs the event-driven MD engine (issue #4, part 1) and writes the outputs every
// run shares (config.toml, counts.csv, summary.json with the engine's event statistics).
// Part 1 has solid partitions (no window slots yet), so spheres stay in compartment 1; counts.csv
// has K = cell.K columns per species all the same. Draws the counts figure (counts.gp/.png/.svg)
// unless --no-plot is given (the sweep passes it).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cli/Commands.hpp"
#include "io/Plot.hpp"
#include "io/RunOutput.hpp"
#include "md/MdSystem.hpp"

namespace granclock::cli {

namespace {

nlohmann::json md_stats_json(const md::Simulation& sim, double wall_seconds) {
  using md::BoundaryCategory;
  using md::EventKind;
  const auto& s = sim.stats();
  nlohmann::json events, boundary;
  for (int k = 1; k < static_cast<int>(EventKind::Count); ++k)
    events[md::to_string(static_cast<EventKind>(k))] = s.events[k];
  for (int k = 0; k < static_cast<int>(BoundaryCategory::Count); ++k)
    boundary[md::to_string(static_cast<BoundaryCategory>(k))] = s.boundary[k];
  const double pairs = static_cast<double>(s.pairs());
  const double total = static_cast<double>(s.total());
  const auto& g = sim.grid();
  return {{"engine", "edmd part 1 (solid partitions, no windows)"},
          {"N", sim.size()},
          {"t_end", sim.time()},
          {"events", events},
          {"boundary_events", boundary},
          {"pair_collisions", s.pairs()},
          {"tc_fired", s.tc_fired},
          {"tc_fraction", pairs > 0 ? static_cast<double>(s.tc_fired) / pairs : 0.0},
          {"events_total", s.total()},
          {"invariant_checks", s.checks},
          {"rebases", s.rebases},
          {"wall_seconds", wall_seconds},
          {"events_per_s", wall_seconds > 0 ? total / wall_seconds : 0.0},
          {"collisions_per_s", wall_seconds > 0 ? pairs / wall_seconds : 0.0},
          {"final_energy", {{"kinetic", sim.kinetic_energy()}, {"potential", sim.potential_energy()}}},
          {"grid", {g.cells(0), g.cells(1), g.cells(2)}}};
}

}  // namespace

void register_md_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("md", "run the event-driven MD of the compartment cell (part 1: solid partitions)");
  auto opt = std::make_shared<RunOptions>();
  auto no_plot = std::make_shared<bool>(false);
  add_run_options(*cmd, *opt);
  cmd->add_flag("--no-plot", *no_plot, "do not draw counts.png/svg");
  cmd->callback([opt, no_plot] {
    const Config cfg = load_config(opt->source());
    const md::BoxShape box = md::box_shape(cfg);
    md::Simulation sim = [&] {
      try {
        return md::Simulation(md::make_setup(cfg), md::initial_state(cfg));
      } catch (const std::invalid_argument& e) {
        throw ConfigError(fmt::format("md: {}", e.what()));
      }
    }();
    CountSeries counts;
    counts.K = box.K;
    auto sample = [&] {
      auto c = md::sample_compartments(sim, box);
      counts.push(sim.time(), std::move(c.Nl), std::move(c.Nh), std::move(c.T));
    };
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    auto last_print = start;
    const double t_end = cfg.run.t_end, dt = cfg.run.dt_sample;
    sample();
    const auto n_samples = static_cast<std::int64_t>(std::floor(t_end / dt + 1e-9));
    double step = dt;  // simulated time per slice, adapted so progress lines come on time
    for (std::int64_t k = 1; k <= n_samples + 1; ++k) {
      const double t = k <= n_samples ? static_cast<double>(k) * dt : t_end;
      if (k > n_samples && t <= sim.time()) break;
      while (sim.time() < t) {  // stopping the clock does not perturb the trajectory
        const auto slice_start = clock::now();
        sim.run_until(std::min(t, sim.time() + step));
        const auto now = clock::now();
        const double slice_wall = std::chrono::duration<double>(now - slice_start).count();
        if (cfg.md.progress_interval > 0 && slice_wall > 0.25 * cfg.md.progress_interval)
          step *= 0.5;
        else if (slice_wall < 0.05 * cfg.md.progress_interval && step < dt)
          step *= 2.0;
        if (cfg.md.progress_interval > 0 &&
            std::chrono::duration<double>(now - last_print).count() >= cfg.md.progress_interval) {
          last_print = now;
          const double wall = std::chrono::duration<double>(now - start).count();
          const double rate = static_cast<double>(sim.stats().total()) / wall;
          const double eta = wall * (t_end - sim.time()) / std::max(sim.time(), 1e-12);
          std::string n_text;
          if (counts.size() > 0)
            for (int s = 0; s < box.K; ++s)
              n_text += fmt::format("{}{:.0f}+{:.0f}", s ? " " : "", counts.Nl.back()[s], counts.Nh.back()[s]);
          fmt::print(stderr,
                     "md: t = {:.6g} / {:.6g} ({:.1f}%), {:.3g} events/s, ETA {:.0f} s, pairs {}, TC {}, "
                     "N_l+N_h [{}]\n",
                     sim.time(), t_end, 100.0 * sim.time() / t_end, rate, eta, sim.stats().pairs(),
                     sim.stats().tc_fired, n_text);
        }
      }
      sample();
    }
    const double wall = std::chrono::duration<double>(clock::now() - start).count();
    const auto summary = write_run_outputs(opt->out_dir, cfg, counts, "md", md_stats_json(sim, wall));
    if (!*no_plot)
      plot_counts(opt->out_dir,
                  fmt::format("event-driven MD, N0={}, v'={}, phi_h={}", cfg.gas.N0, cfg.drive.v_prime, cfg.gas.phi_h),
                  box.K);
    fmt::print("{}: t = {:.6g}, {} events ({} pair collisions, TC {}), {:.3g} events/s, state {}\n", opt->out_dir,
               sim.time(), sim.stats().total(), sim.stats().pairs(), sim.stats().tc_fired,
               static_cast<double>(sim.stats().total()) / wall, summary.value("state", std::string("?")));
  });
}

}  // namespace granclock::cli
