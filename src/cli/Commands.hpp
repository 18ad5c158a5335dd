#pragma once
// Each sub-command registers itself on the CLI11 app; its callback runs the command.
// Errors: throw ConfigError for bad input (exit 2), std::runtime_error for run failures (exit 1).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/ConfigFile.hpp"

namespace granclock::cli {

// The options every run-like command shares: [CONFIG] [--set k=v ...] --out DIR.
struct RunOptions {
  std::string config_file;
  std::vector<std::string> overrides;
  std::string out_dir;
  [[nodiscard]] ConfigSource source() const;
};
void add_run_options(CLI::App& cmd, RunOptions& opt, bool out_required = true);
// A new run refuses an --out DIR that already holds a run's outputs (config.toml, counts.csv or
// summary.json), unless --force: ConfigError naming --force (and, for the MD, --resume). The
// message says whether they are this configuration's or another's.
void refuse_used_out_dir(const std::filesystem::path& dir, const Config& cfg, bool force, bool can_resume);

// Runs the flux model for cfg and writes DIR's outputs (and the plot if asked); returns summary.json.
// progress: progress lines on stderr every md.progress_interval seconds (0: none).
nlohmann::json run_flux_to_dir(const Config& cfg, const std::filesystem::path& dir, bool plot, bool progress = false);

void register_flux_command(CLI::App& app);
void register_stability_command(CLI::App& app);
void register_cycles_command(CLI::App& app);   // cli/CyclesCommand.cpp
void register_hopping_command(CLI::App& app);  // cli/CyclesCommand.cpp
void register_analyze_command(CLI::App& app);
void register_window_noise_command(CLI::App& app);  // cli/AnalysisCommands.cpp
void register_flux_surface_command(CLI::App& app);  // cli/FluxSurfaceCommand.cpp
void register_plot_command(CLI::App& app);
void register_reproduce_command(CLI::App& app);
void register_sweep_command(CLI::App& app);
void register_md_command(CLI::App& app);     // cli/MdCommand.cpp
void register_bench_command(CLI::App& app);  // cli/BenchCommand.cpp
// Collisions/s of `granclock bench`'s case hs_periodic_n1600 (its reference figure for a host) from
// about `seconds` of wall time (after its warm-up): the calibration behind reproduce's estimate.
double calibrate_hs_periodic_rate(double seconds);
void register_config_command(CLI::App& app);
void register_view_command(CLI::App& app);  // cli/ViewCommand.cpp

}  // namespace granclock::cli
