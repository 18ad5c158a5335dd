#pragma once
// "Beyond the paper": the flux model tested against the MD it claims to describe. From an MD run's
// counts.csv and crossings.csv, the window flux per sphere and the compartment temperature as
// functions of the compartment's content (analysis::measure_flux_by_total), next to the flux
// model's Eq. (2) with its temperature Eq. (3), and Eq. (2) at the temperature the MD measured;
// from profiles.csv, each species' own temperature at the window height.
#include <filesystem>
#include <string>
#include <vector>

#include "core/Config.hpp"
#include "report/Document.hpp"

namespace granclock::report {

struct FluxComparisonRow {
  double N = 0, Nl = 0, Nh = 0;                               // mean content of the bin
  double exposure = 0;                                        // compartment-time in the bin
  double light = 0, light_err = 0, heavy = 0, heavy_err = 0;  // MD flux per sphere per window
  double T = 0, T_err = 0;                                    // MD compartment temperature
  double model_light = 0, model_heavy = 0, model_T = 0;       // Eq. (2) with Eq. (3)
  double eq2_light_at_T = 0, eq2_heavy_at_T = 0;              // Eq. (2) at the MD's T
};

struct FluxComparison {
  std::string label;  // "v' = 0.65 (OSC)"
  Config config;
  std::vector<FluxComparisonRow> rows;
  double T_ratio = 0;                             // exposure-weighted mean of T_MD / T_Eq3
  double T_light_window = 0, T_heavy_window = 0;  // profiles.csv, h <= z < h + H, all compartments
  long long crossings = 0;
};

// Reads the run directory `out` (counts.csv, crossings.csv, profiles.csv, config as given).
[[nodiscard]] FluxComparison compare_flux_model(const std::filesystem::path& out, const Config& cfg,
                                                const std::string& label);

// Figure (three panels: light flux, heavy flux, temperature against N) with its CSV; returns its files.
FigureFiles flux_comparison_figure(const std::filesystem::path& report_dir, const std::string& stem,
                                   const std::vector<FluxComparison>& runs);

}  // namespace granclock::report
