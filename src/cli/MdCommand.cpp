// `granclock md`: runs the event-driven MD engine and writes the outputs every run shares
// (config.toml, counts.csv, summary.json with the engine's event statistics), the MD's own
// (crossings.csv as crossings happen, profiles.csv at the end, snapshots), and a checkpoint
// (checkpoint.bin) every md.checkpoint_every re-basings from which --resume continues. Draws the
// counts figure (counts.gp/.png/.svg) unless --no-plot is given (the sweep passes it).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <vector>

#include "cli/Commands.hpp"
#include "cli/ProgressLine.hpp"
#include "core/StopSignals.hpp"
#include "io/ConfigFile.hpp"
#include "io/MdCheckpoint.hpp"
#include "io/MdOutputs.hpp"
#include "io/OutputLayout.hpp"
#include "io/Plot.hpp"
#include "io/RunOutput.hpp"
#include "md/MdSystem.hpp"
#include "sweep/LocalRunner.hpp"

namespace granclock::cli {

namespace {

// Crossings per wall and direction, and the light fraction (summary.json "crossings").
nlohmann::json crossings_json(const md::CrossingTally& tally, const Config& cfg, const md::BoxShape& box) {
  const int K = cfg.cell.K;
  nlohmann::json walls = nlohmann::json::array();
  const bool ring = cfg.cell.cyclic || cfg.md.geometry == MdGeometry::Periodic;
  for (int w = ring ? 0 : 1; w < K; ++w) {
    const int below = (w + K - 1) % K, above = w;  // 0-based compartments at x < x_w and x > x_w
    nlohmann::json dirs;
    for (int d = 0; d < 2; ++d) {
      const int from = d == 0 ? below : above, to = d == 0 ? above : below;
      dirs[fmt::format("{}_to_{}", from + 1, to + 1)] = {{"light", tally.count(w, d, 0)},
                                                         {"heavy", tally.count(w, d, 1)}};
    }
    walls.push_back({{"x", w * box.compartment_length}, {"between", {below + 1, above + 1}}, {"crossings", dirs}});
  }
  const auto light = tally.total(0), heavy = tally.total(1);
  return {{"total", light + heavy},
          {"light", light},
          {"heavy", heavy},
          {"light_fraction", light + heavy > 0 ? static_cast<double>(light) / static_cast<double>(light + heavy) : 0.0},
          {"walls", walls}};
}

nlohmann::json md_stats_json(const md::Simulation& sim, double wall_seconds) {
  using md::BoundaryCategory;
  using md::EventKind;
  const auto& s = sim.stats();
  nlohmann::json events, boundary;
  for (int k = 1; k < static_cast<int>(EventKind::Count); ++k)
    events[md::to_string(static_cast<EventKind>(k))] = s.events[k];
  for (int k = 0; k < static_cast<int>(BoundaryCategory::Count); ++k)
    boundary[md::to_string(static_cast<BoundaryCategory>(k))] = s.boundary[k];
  const auto pairs = static_cast<double>(s.pairs());
  const auto total = static_cast<double>(s.total());
  const auto& g = sim.grid();
  std::vector<int> layer_factors;  // the grid's layers (as planned at the last re-basing)
  layer_factors.reserve(static_cast<std::size_t>(g.cells(2)));
  for (int l = 0; l < g.cells(2); ++l) layer_factors.push_back(g.layer_factor(l));
  return {{"engine", "edmd (partition walls with window slots)"},
          {"N", sim.size()},
          {"t_end", sim.time()},
          {"events", events},
          {"boundary_events", boundary},
          {"pair_collisions", s.pairs()},
          {"tc_fired", s.tc_fired},
          {"tc_fraction", pairs > 0 ? static_cast<double>(s.tc_fired) / pairs : 0.0},
          {"tc_wall_fired", s.tc_wall_fired},
          {"wall_lifts", s.lifts},
          {"events_total", s.total()},
          {"invariant_checks", s.checks},
          {"rebases", s.rebases},
          {"syncs", s.syncs},
          {"wall_seconds", wall_seconds},
          {"events_per_s", wall_seconds > 0 ? total / wall_seconds : 0.0},
          {"collisions_per_s", wall_seconds > 0 ? pairs / wall_seconds : 0.0},
          {"final_energy", {{"kinetic", sim.kinetic_energy()}, {"potential", sim.potential_energy()}}},
          {"grid", {g.cells(0), g.cells(1), g.cells(2)}},
          {"grid_layer_factors", layer_factors}};
}

}  // namespace

void register_md_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("md", "run the event-driven MD of the compartment cell");
  auto opt = std::make_shared<RunOptions>();
  auto no_plot = std::make_shared<bool>(false);
  auto resume = std::make_shared<bool>(false);
  auto force = std::make_shared<bool>(false);
  auto exit_after = std::make_shared<std::int64_t>(0);
  auto crash_in = std::make_shared<std::int64_t>(0);
  add_run_options(*cmd, *opt);
  cmd->add_flag("--no-plot", *no_plot, "do not draw counts.png/svg");
  cmd->add_flag("--resume", *resume,
                "continue the run in --out DIR from DIR/checkpoint.bin with DIR/config.toml (no CONFIG, no --set); "
                "the outputs are those of the uninterrupted run");
  cmd->add_option("--exit-after-checkpoint", *exit_after,
                  "(testing) exit with status 3 right after writing checkpoint N, as if the run were killed")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--crash-in-checkpoint", *crash_in,
                  "(testing) die (status 4) half way through writing checkpoint N, as a kill would")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--force", *force, "start afresh even if --out DIR holds the outputs of a run (they are overwritten)");
  cmd->callback([opt, no_plot, resume, force, exit_after, crash_in] {
    const std::filesystem::path dir = opt->out_dir;
    const std::filesystem::path config_file = dir / layout::kConfig.name,
                                checkpoint_file = dir / layout::kCheckpoint.name,
                                snapshot_dir = dir / layout::kSnapshots.name;
    Config cfg;
    std::optional<MdCheckpoint> restart;
    if (*resume) {
      if (!opt->config_file.empty() || !opt->overrides.empty())
        throw ConfigError("md --resume: the run's configuration is DIR/config.toml; give neither CONFIG nor --set");
      if (!std::filesystem::exists(checkpoint_file) && std::filesystem::exists(dir / layout::kSummary.name)) {
        throw ConfigError(fmt::format(
            "md --resume: the run in {} is complete ({} written, no checkpoint left); nothing to resume, nothing "
            "rewritten (to run it again: the same command without --resume, with --force)",
            dir.string(), layout::kSummary.name));
      }
      if (!std::filesystem::exists(config_file)) {
        throw ConfigError(
            fmt::format("md --resume: no {} (the run's configuration, written when it started)", config_file.string()));
      }
      if (!std::filesystem::exists(checkpoint_file)) {
        throw ConfigError(
            fmt::format("md --resume: no {} (the run finished, or was never checkpointed: "
                        "md.checkpoint_every)",
                        checkpoint_file.string()));
      }
      ConfigSource src;
      src.file = config_file;
      cfg = load_config(src);
      try {
        restart = read_md_checkpoint(checkpoint_file);
      } catch (const std::runtime_error& e) {
        throw ConfigError(fmt::format("md --resume: {}", e.what()));
      }
      if (restart->config_toml != resolved_toml(cfg)) {
        throw ConfigError(fmt::format("md --resume: {} does not belong to {} (the configuration differs)",
                                      checkpoint_file.string(), config_file.string()));
      }
    } else {
      cfg = load_config(opt->source());
      try {
        md::check_md_config(cfg);  // before anything is written
      } catch (const std::invalid_argument& e) {
        throw ConfigError(e.what());
      }
      refuse_used_out_dir(dir, cfg, *force, true);
    }
    const md::BoxShape box = md::box_shape(cfg);
    md::Simulation sim = [&] {
      try {
        if (restart) return md::Simulation(md::make_setup(cfg), restart->engine);
        return md::Simulation(md::make_setup(cfg), md::initial_state(cfg));
      } catch (const std::invalid_argument& e) {
        throw ConfigError(fmt::format("md: {}", e.what()));
      }
    }();
    if (!restart) {  // a fresh run writes nothing before its spheres are placed (too dense a start: exit 2)
      std::filesystem::create_directories(dir);
      std::filesystem::remove(checkpoint_file);   // a fresh run: an old checkpoint is not ours,
      std::filesystem::remove_all(snapshot_dir);  // nor are old snapshots
      write_resolved_config(cfg, config_file);    // now, so that a killed run can be resumed
    }
    if (restart) {  // a checkpoint that passed its checksum must also be a valid state
      const std::string err = sim.check_invariants();
      if (!err.empty())
        throw ConfigError(fmt::format("md --resume: {} holds an invalid state: {}", checkpoint_file.string(), err));
    }
    CountSeries counts;
    counts.K = box.K;
    md::CrossingTally tally(box.K);
    md::ProfileAccumulator profiles(box.K, cfg.md.profile_dz);
    if (restart) {
      counts = std::move(restart->counts);
      tally = std::move(restart->crossings);
      profiles = std::move(restart->profiles);
    }
    CrossingLog crossing_log(dir / layout::kCrossings.name, restart.has_value(),
                             restart ? restart->crossings_bytes : 0);
    sim.set_crossing_observer([&](const md::Crossing& c) {
      tally.add(c, box.compartment_length);
      crossing_log.add(c, sim.original_index(c.i));
    });
    const double wall_before = restart ? restart->wall_seconds : 0.0;
    restart.reset();
    auto sample = [&] {
      const auto k = static_cast<long long>(counts.size());  // this sample's index
      if (cfg.md.snapshot_every > 0 && k % cfg.md.snapshot_every == 0) {
        std::filesystem::create_directories(snapshot_dir);
        write_md_snapshot(snapshot_dir / layout::snapshot_name(k), sim);
      }
      auto c = md::sample_compartments(sim, box);
      counts.push(sim.time(), std::move(c.Nl), std::move(c.Nh), std::move(c.T));
      if (sim.time() >= cfg.run.t_skip) profiles.add_sample(sim);
    };
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    auto elapsed = [&] { return wall_before + std::chrono::duration<double>(clock::now() - start).count(); };
    // Checkpoints at re-basings, where the engine's state is complete (see md::EngineState): a run
    // resumed from one continues bit for bit. The samples taken so far travel with it.
    std::int64_t written = 0;
    const std::string config_text = resolved_toml(cfg);
    // SIGINT / SIGTERM: the run stops at its next re-basing (the only moments where the engine's
    // state is complete), writes a checkpoint there and exits with 128 + signal; a second signal
    // kills at once, for a user who cannot wait.
    const StopSignals signals(StopSignals::SecondSignal::Kills);
    ProgressLine line;
    std::uint64_t rebases_seen = sim.stats().rebases;  // a sync (a re-basing at an event count) leaves it
    sim.set_rebase_hook([&](const md::Simulation& s) {
      const int sig = stop_signal();
      const bool origin = s.stats().rebases != rebases_seen;
      rebases_seen = s.stats().rebases;
      const bool due = origin && cfg.md.checkpoint_every > 0 &&
                       s.stats().rebases % static_cast<std::uint64_t>(cfg.md.checkpoint_every) == 0;
      if (!due && sig == 0) return;
      // The log first: the checkpoint records its length, which must be on disk.
      const std::uint64_t log_bytes = crossing_log.flush();
      const MdCheckpoint ck{config_text, elapsed(), s.state(), counts, tally, log_bytes, profiles};
      if (written + 1 == *crash_in) write_md_checkpoint_and_die_half_way(checkpoint_file, ck);
      write_md_checkpoint(checkpoint_file, ck);
      if (sig != 0) {
        line.note(fmt::format(
            "md: stopped by signal {} at t = {}; checkpoint written; continue with\n  granclock md --resume --out {}\n",
            sig, s.time(), dir.string()));
        std::fflush(nullptr);
        std::_Exit(128 + sig);
      }
      if (++written == *exit_after) {
        fmt::print(stderr, "md: exiting after checkpoint {} at t = {} (--exit-after-checkpoint)\n", written, s.time());
        std::exit(3);
      }
    });
    auto last_print = start;
    const double t_end = cfg.run.t_end, dt = cfg.run.dt_sample, interval = cfg.md.progress_interval;
    const auto n_samples = static_cast<std::int64_t>(std::floor(t_end / dt + 1e-9));
    // Each engine call is bounded by events (not only by simulated time), with a budget adapted to
    // take about a tenth of the progress interval, so progress lines come on time however slowly
    // simulated time runs. Stopping the clock does not perturb the trajectory.
    std::uint64_t budget = 20000;
    const double t_first = sim.time();
    const std::uint64_t events_first = sim.stats().total(), pairs_first = sim.stats().pairs();
    bool estimated = false, told_signal = false;
    // Watchdog: simulated time must advance. A sequence of ever shorter collisions (a Zeno
    // sequence) would otherwise keep the run busy for ever; 1e8 events in less than 1e-6 of
    // simulated time never happen otherwise (1e8 events are of order one collision per sphere
    // even for the largest allowed N0).
    constexpr std::uint64_t kWatchEvents = 100'000'000;
    constexpr double kWatchTime = 1e-6;
    double t_watch = sim.time();
    std::uint64_t events_watch = sim.stats().total();
    auto progress = [&](clock::time_point now) {
      const double wall = std::chrono::duration<double>(now - start).count();
      const double t_done = sim.time() - t_first;
      const double rate = static_cast<double>(sim.stats().total() - events_first) / std::max(wall, 1e-9);
      // Collisions per sphere per unit time: each pair collision involves two spheres.
      const double per_sphere = t_done > 0 ? 2.0 * static_cast<double>(sim.stats().pairs() - pairs_first) /
                                                 (static_cast<double>(sim.size()) * t_done)
                                           : std::nan("");
      const double eta = t_done > 0 ? wall * (t_end - sim.time()) / t_done : std::nan("");
      std::string n_text;
      if (counts.size() > 0) {
        for (int s = 0; s < box.K; ++s)
          n_text += fmt::format("{}{:.0f}+{:.0f}", s ? " " : "", counts.Nl.back()[s], counts.Nh.back()[s]);
      }
      line.show(fmt::format(
          "md: t = {:.6g} / {:.6g} ({:.1f}%), {:.3g} events/s, {:.3g} collisions per sphere per unit time, ETA {}, "
          "N_l+N_h [{}]",
          sim.time(), t_end, 100.0 * sim.time() / t_end, rate, per_sphere, sweep::duration_text(eta), n_text));
      // The cost of the whole run, once, when it is long: so that a run of a day can be stopped now.
      if (!estimated && wall >= 1.0 && t_done > 0) {
        estimated = true;
        if (eta > 600) {
          line.note(
              fmt::format("md: this run will take about {} more at the current rate ({:.3g} events/s); Ctrl-C stops "
                          "it with a checkpoint, `granclock md --resume --out {}` continues it\n",
                          sweep::duration_text(eta), rate, dir.string()));
        }
      }
    };
    // Sample k is taken at k dt (k = 0: the initial state), the last one at t_end.
    for (auto k = static_cast<std::int64_t>(counts.size()); k <= n_samples + 1; ++k) {
      const double t = k <= n_samples ? static_cast<double>(k) * dt : t_end;
      if (k > n_samples && t <= counts.t.back()) break;
      while (sim.time() < t) {
        const auto slice_start = clock::now();
        const bool reached = sim.run_until(t, budget);
        const auto now = clock::now();
        const double slice_wall = std::chrono::duration<double>(now - slice_start).count();
        const double target = interval > 0 ? 0.1 * interval : 0.2;
        // The budget grows only when it was what ended the slice: a fast stretch of reaching the
        // sample times must not leave a budget too large for a slow stretch that follows.
        if (slice_wall > 2 * target && budget > 1000) budget /= 2;
        if (!reached && slice_wall < 0.5 * target && budget < (std::uint64_t{1} << 40)) budget *= 2;
        if (sim.time() > t_watch + kWatchTime) {
          t_watch = sim.time();
          events_watch = sim.stats().total();
        } else if (sim.stats().total() - events_watch > kWatchEvents) {
          throw std::runtime_error(fmt::format(
              "md: simulated time is stuck at t = {:.17g}: {} events advanced it by less than {:g} (a sequence of "
              "ever shorter collisions, e.g. a sphere caught at a window rim); the run is stopped. The last "
              "checkpoint, if any, is in {}; please report this with the run directory",
              sim.time(), sim.stats().total() - events_watch, kWatchTime, checkpoint_file.string()));
        }
        if (stop_signal() != 0 && !told_signal) {
          told_signal = true;
          line.note(
              fmt::format("md: signal {}: stopping at the next re-basing (every md.rebase_events = {} events, or "
                          "md.rebase_interval = {:g})\n",
                          static_cast<int>(stop_signal()), cfg.md.rebase_events, cfg.md.rebase_interval));
        }
        if (interval > 0 && std::chrono::duration<double>(now - last_print).count() >= interval) {
          last_print = now;
          progress(now);
        }
      }
      sample();
    }
    line.close();
    const double wall = elapsed();
    crossing_log.flush();
    write_profiles_csv(dir / layout::kProfiles.name, profiles, box.compartment_length * box.Y);
    nlohmann::json stats = md_stats_json(sim, wall);
    stats["crossings"] = crossings_json(tally, cfg, box);
    stats["profile_samples"] = profiles.samples;
    const auto summary = write_run_outputs(dir, cfg, counts, "md", stats);
    std::filesystem::remove(checkpoint_file);                                           // the outputs are complete
    std::filesystem::remove(std::filesystem::path(checkpoint_file.string() + ".tmp"));  // a crashed write's leftover
    if (!*no_plot) {
      plot_counts(dir,
                  fmt::format("event-driven MD, N0={}, v'={}, phi_h={}", cfg.gas.N0, cfg.drive.v_prime, cfg.gas.phi_h),
                  box.K);
    }
    fmt::print("{}: t = {:.6g}, {} events ({} pair collisions, TC {} + {} at walls), {:.3g} events/s, state {}\n",
               opt->out_dir, sim.time(), sim.stats().total(), sim.stats().pairs(), sim.stats().tc_fired,
               sim.stats().tc_wall_fired, static_cast<double>(sim.stats().total()) / wall,
               summary.value("state", std::string("?")));
  });
}

}  // namespace granclock::cli
