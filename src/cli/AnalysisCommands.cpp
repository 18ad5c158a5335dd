// `granclock analyze DIR` (recompute summary.json), `granclock window-noise DIR` (the flux noise
// amplitude K from the MD's crossings) and `granclock plot DIR` (draw counts).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/WindowNoise.hpp"
#include "cli/Commands.hpp"
#include "io/CountsCsv.hpp"
#include "io/MdOutputs.hpp"
#include "io/OutputLayout.hpp"
#include "io/Plot.hpp"
#include "io/RunOutput.hpp"
#include "io/Summary.hpp"

namespace granclock::cli {

namespace {

// The run directory's configuration, once its counts.csv has been read in full and found to be the
// table of cell.K compartments: a damaged directory is a bad input (exit 2, the file and the line),
// refused before anything in it is rewritten. (analyze reads the table again: that is cheap.)
Config checked_run_config(const std::filesystem::path& dir) {
  ConfigSource src;
  src.file = dir / layout::kConfig.name;
  const Config cfg = load_config(src);
  (void)read_counts_csv(dir / layout::kCounts.name, cfg.cell.K);
  return cfg;
}

// ---- window-noise ------------------------------------------------------------------------------

constexpr double kNaN = analysis::NoiseEstimate::kNaN;

// "1.234 +- 0.012", or "1.234" where no error could be given, "-" where there is no estimate.
std::string with_error(double value, double error) {
  if (std::isnan(value)) return "-";
  return std::isnan(error) ? fmt::format("{:.3f}", value) : fmt::format("{:.3f} +- {:.3f}", value, error);
}

std::string amplitude_with_interval(const analysis::NoiseEstimate& e) {
  if (std::isnan(e.K)) return "-";
  if (std::isnan(e.K_ci.lo)) return fmt::format("{:.3f}", e.K);
  return fmt::format("{:.3f} [{:.3f}, {:.3f}]", e.K, e.K_ci.lo, e.K_ci.hi);
}

void print_noise_table(const std::vector<analysis::WindowNoiseRow>& rows, const analysis::WindowNoiseParams& p) {
  for (int species = 0; species < 2; ++species) {
    fmt::print("{}: {} windows, t = {} .. {}; K^2 = sum (net_j - net_j+1)^2 / sum (total_j + total_j+1)\n",
               layout::species_name(species), rows.front().windows, p.t_skip, p.t_end);
    fmt::print("{:>8} {:>9} {:>18} {:>24} {:>8} {:>18} {:>18}\n", "dt", "intervals", "K^2", "K [95%]", "plain",
               fmt::format("cluster (>{})", p.f_c), "spread");
    for (const auto& r : rows) {
      if (r.species != species) continue;
      fmt::print("{:>8} {:>9} {:>18} {:>24} {:>8} {:>18} {:>18}\n", r.dt, r.intervals,
                 with_error(r.all.K2, r.all.K2_err), amplitude_with_interval(r.all), with_error(r.all.K2_plain, kNaN),
                 with_error(r.cluster.K2, r.cluster.K2_err), with_error(r.spread.K2, r.spread.K2_err));
    }
  }
}

std::string noise_csv(const std::vector<analysis::WindowNoiseRow>& rows) {
  std::string text = "species,dt,state,intervals,pairs,blocks,mean_total,K2,K2_err,K,K_err,K_lo,K_hi,K2_plain\n";
  for (const auto& r : rows) {
    for (const auto& [state, e] : {std::pair<const char*, const analysis::NoiseEstimate&>{"all", r.all},
                                   {"cluster", r.cluster},
                                   {"spread", r.spread}}) {
      text += fmt::format("{},{:.17g},{},{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                          layout::species_name(r.species), r.dt, state, e.intervals, e.pairs, e.blocks_seen,
                          e.mean_total, e.K2, e.K2_err, e.K, e.K_err, e.K_ci.lo, e.K_ci.hi, e.K2_plain);
    }
  }
  return text;
}

void window_noise_command(const std::filesystem::path& dir, const std::vector<double>& dts, const std::string& out) {
  for (const double dt : dts) {
    if (!(dt > 0) || !std::isfinite(dt)) throw ConfigError(fmt::format("--dt: interval length {} (must be > 0)", dt));
  }
  analysis::WindowNoiseParams p;
  const std::vector<analysis::WindowNoiseRow> rows = run_window_noise(dir, dts, &p);
  print_noise_table(rows, p);
  if (!out.empty()) {
    write_file_atomic(out, noise_csv(rows));
    fmt::print("wrote {}\n", out);
  }
}

}  // namespace

void register_window_noise_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "window-noise", "the flux model's noise amplitude K measured from an MD run's window crossings (MODEL.md 5.8)");
  auto dir = std::make_shared<std::string>();
  auto dts = std::make_shared<std::vector<double>>(std::vector<double>{10, 30, 100, 300, 1000});
  auto out = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "MD run directory (config.toml, counts.csv, crossings.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--dt", *dts, "interval lengths, comma-separated (default 10,30,100,300,1000)")->delimiter(',');
  cmd->add_option("--out", *out, "also write the table as CSV to FILE");
  cmd->callback([dir, dts, out] { window_noise_command(*dir, *dts, *out); });
}

void register_analyze_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("analyze", "recompute DIR/summary.json from DIR/counts.csv and DIR/config.toml");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "run directory")->required()->check(CLI::ExistingDirectory);
  cmd->callback([dir] {
    (void)checked_run_config(*dir);
    const auto j = reanalyse_run(*dir);
    fmt::print("{}: state {}, {} switches, sequence {}, reversal fraction {}\n", *dir, j["state"].get<std::string>(),
               j["switches"].get<int>(), j["sequence"].dump(), j["reversal_fraction"].dump());
  });
}

void register_plot_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("plot", "draw DIR/counts.csv in the paper's Fig. 3 style (PNG and SVG)");
  auto dir = std::make_shared<std::string>();
  auto title = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "run directory")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--title", *title, "figure title (default: the directory name)");
  cmd->callback([dir, title] {
    const Config cfg = checked_run_config(*dir);
    plot_counts(*dir, title->empty() ? std::filesystem::path(*dir).filename().string() : *title, cfg.cell.K);
    fmt::print("wrote {}/{} and {}\n", *dir, layout::kPlotPng.name, layout::kPlotSvg.name);
  });
}

}  // namespace granclock::cli
