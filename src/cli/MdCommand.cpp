// `granclock md`: runs the event-driven MD engine and writes the outputs every run shares
// (config.toml, counts.csv, summary.json with the engine's event statistics), the MD's own
// (crossings.csv as crossings happen, profiles.csv at the end, snapshots), and a checkpoint
// (checkpoint.bin) every md.checkpoint_every re-basings from which --resume continues. Draws the
// counts figure (counts.gp/.png/.svg) unless --no-plot is given (the sweep passes it).
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/Commands.hpp"
#include "cli/ProgressLine.hpp"
#include "core/StopSignals.hpp"
#include "io/ConfigFile.hpp"
#include "io/MdCheckpoint.hpp"
#include "io/MdOutputs.hpp"
#include "io/MdRunFiles.hpp"
#include "io/OutputLayout.hpp"
#include "io/Plot.hpp"
#include "io/RunOutput.hpp"
#include "io/SummaryKeys.hpp"
#include "md/MdSystem.hpp"
#include "md/Run.hpp"
#include "sweep/LocalRunner.hpp"

namespace granclock::cli {

namespace {

// The progress line of `granclock md`, the note of a stop on its way, and the cost of a long run
// once, so that a run of a day can be stopped now.
class ProgressReporter final : public md::RunObserver {
 public:
  ProgressReporter(ProgressLine& line, std::filesystem::path dir) : line_(line), dir_(std::move(dir)) {}

  void on_progress(const md::Run& run, const md::RunProgress& p) override {
    const auto& counts = run.record().counts;
    std::string n_text;
    if (counts.size() > 0) {
      for (int s = 0; s < run.box().K; ++s)
        n_text += fmt::format("{}{:.0f}+{:.0f}", s ? " " : "", counts.Nl.back()[s], counts.Nh.back()[s]);
    }
    line_.show(fmt::format(
        "md: t = {:.6g} / {:.6g} ({:.1f}%), {:.3g} events/s, {:.3g} collisions per sphere per unit time, ETA {}, "
        "N_l+N_h [{}]",
        p.t, p.t_end, 100.0 * p.t / p.t_end, p.events_per_s, p.collisions_per_sphere,
        sweep::duration_text(p.eta_seconds), n_text));
    if (!estimated_ && p.wall_seconds >= 1.0 && std::isfinite(p.eta_seconds)) {
      estimated_ = true;
      if (p.eta_seconds > 600) {
        line_.note(
            fmt::format("md: this run will take about {} more at the current rate ({:.3g} events/s); Ctrl-C stops "
                        "it with a checkpoint, `granclock md --resume --out {}` continues it\n",
                        sweep::duration_text(p.eta_seconds), p.events_per_s, dir_.string()));
      }
    }
  }

  void on_stop_requested(const md::Run& run) override {
    line_.note(
        fmt::format("md: signal {}: stopping at the next re-basing (every md.rebase_events = {} events, or "
                    "md.rebase_interval = {:g})\n",
                    stop_signal(), run.config().md.rebase_events, run.config().md.rebase_interval));
  }

 private:
  ProgressLine& line_;
  std::filesystem::path dir_;
  bool estimated_ = false;
};

// The configuration and checkpoint of `md --resume --out DIR`, every refusal naming what is wrong.
std::pair<Config, MdCheckpoint> load_resume(const RunOptions& opt) {
  const std::filesystem::path dir = opt.out_dir;
  const std::filesystem::path config_file = dir / layout::kConfig.name,
                              checkpoint_file = dir / layout::kCheckpoint.name;
  if (!opt.config_file.empty() || !opt.overrides.empty())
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
        fmt::format("md --resume: no {} (the run finished, or was never checkpointed: md.checkpoint_every)",
                    checkpoint_file.string()));
  }
  ConfigSource src;
  src.file = config_file;
  Config cfg = load_config(src);
  MdCheckpoint ck = read_resume_checkpoint(dir, cfg);
  return {std::move(cfg), std::move(ck)};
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
    Config cfg;
    std::optional<MdCheckpoint> restart;
    if (*resume) {
      auto [c, ck] = load_resume(*opt);
      cfg = std::move(c);
      restart = std::move(ck);
    } else {
      cfg = load_config(opt->source());
      try {
        md::check_md_config(cfg);  // before anything is written
      } catch (const std::invalid_argument& e) {
        throw ConfigError(e.what());
      }
      refuse_used_out_dir(dir, cfg, *force, true);
    }
    // A fresh run writes nothing before its spheres are placed (too dense a start: exit 2).
    auto run = [&] {
      try {
        if (restart) {
          md::RunRecord record{std::move(restart->counts), std::move(restart->crossings), std::move(restart->profiles)};
          return std::make_unique<md::Run>(cfg, restart->engine, std::move(record), restart->wall_seconds);
        }
        return std::make_unique<md::Run>(cfg);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(fmt::format("md: {}", e.what()));
      }
    }();
    if (restart) {  // a checkpoint that passed its checksum must also be a valid state
      const std::string err = run->simulation().check_invariants();
      if (!err.empty()) {
        throw ConfigError(
            fmt::format("md --resume: {} holds an invalid state: {}", (dir / layout::kCheckpoint.name).string(), err));
      }
    }
    MdRunFiles files(dir, cfg, restart ? &*restart : nullptr, CheckpointFaults{*exit_after, *crash_in});
    restart.reset();
    files.attach(*run);
    ProgressLine line;
    ProgressReporter reporter(line, dir);
    run->add_observer(reporter);
    // SIGINT / SIGTERM: the run stops at its next re-basing (the only moments where the engine's
    // state is complete), writes a checkpoint there and exits with 128 + signal; a second signal
    // kills at once, for a user who cannot wait.
    const StopSignals signals(StopSignals::SecondSignal::Kills);
    run->set_stop_request([] { return stop_signal() != 0; });
    md::RunEnd end{};
    try {
      end = run->run();
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(
          fmt::format("{}. The last checkpoint, if any, is in {}; please report this with the "
                      "run directory",
                      e.what(), files.checkpoint_file().string()));
    }
    if (end == md::RunEnd::Stopped) {
      const int sig = stop_signal();
      line.note(fmt::format(
          "md: stopped by signal {} at t = {}; checkpoint written; continue with\n  granclock md --resume --out {}\n",
          sig, run->simulation().time(), dir.string()));
      std::fflush(nullptr);
      std::_Exit(128 + sig);
    }
    line.close();
    const auto summary = files.finish(*run);
    if (!*no_plot) {
      plot_counts(dir,
                  fmt::format("event-driven MD, N0={}, v'={}, phi_h={}", cfg.gas.N0, cfg.drive.v_prime, cfg.gas.phi_h),
                  run->box().K);
    }
    const auto& st = run->simulation().stats();
    fmt::print("{}: t = {:.6g}, {} events ({} pair collisions, TC {} + {} at walls), {:.3g} events/s, state {}\n",
               opt->out_dir, run->simulation().time(), st.total(), st.pairs(), st.tc_fired, st.tc_wall_fired,
               static_cast<double>(st.total()) / run->wall_seconds(),
               summary.value(summary_key::kState, std::string("?")));
  });
}

}  // namespace granclock::cli
