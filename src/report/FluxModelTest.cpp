#include "report/FluxModelTest.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "analysis/WindowFlux.hpp"
#include "flux/FluxLaws.hpp"
#include "io/ConfigFile.hpp"
#include "io/CountsCsv.hpp"
#include "io/MdOutputs.hpp"
#include "io/OutputLayout.hpp"
#include "report/Figures.hpp"

namespace granclock::report {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Count-weighted temperature of one species over the profile bins inside the window slot.
void window_temperatures(const fs::path& profiles, const Config& cfg, double& T_light, double& T_heavy) {
  T_light = T_heavy = kNaN;
  std::ifstream in(profiles);
  std::string line;
  if (!std::getline(in, line)) return;  // no profiles (a run without t >= t_skip samples)
  const double lo = cfg.cell.window_h, hi = cfg.cell.window_h + cfg.cell.window_H;
  double sum[2] = {0, 0}, weight[2] = {0, 0};
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string compartment, species, z_lo, z_hi, n, T, count;
    std::getline(ss, compartment, ',');
    std::getline(ss, species, ',');
    std::getline(ss, z_lo, ',');
    std::getline(ss, z_hi, ',');
    std::getline(ss, n, ',');
    std::getline(ss, T, ',');
    std::getline(ss, count, ',');
    const double a = std::stod(z_lo), b = std::stod(z_hi), w = std::stod(count), t = std::stod(T);
    if (a < lo - 1e-9 || b > hi + 1e-9 || w <= 0 || std::isnan(t)) continue;
    const int s = species == layout::species_name(0) ? 0 : 1;
    sum[s] += w * t;
    weight[s] += w;
  }
  if (weight[0] > 0) T_light = sum[0] / weight[0];
  if (weight[1] > 0) T_heavy = sum[1] / weight[1];
}

double ratio(double a, double b) {
  return b > 0 ? a / b : kNaN;
}

}  // namespace

FluxComparison compare_flux_model(const fs::path& out, const Config& cfg, const std::string& label) {
  FluxComparison fc;
  fc.label = label;
  fc.config = cfg;
  const CountSeries counts = read_counts_csv(out / layout::kCounts.name);
  std::vector<analysis::WindowCrossing> crossings;
  for (const auto& c : read_crossings_csv(out / layout::kCrossings.name))
    crossings.push_back({c.t, c.species, c.from - 1, c.to - 1});
  fc.crossings = static_cast<long long>(crossings.size());
  analysis::WindowFluxParams p;
  p.windows = analysis::windows_per_compartment(cfg.cell.K, cfg.cell.cyclic);
  p.t_skip = cfg.run.t_skip;
  p.dN = std::max(10.0, std::round(cfg.gas.N0 / 40.0));
  // Bins seen for less than 2 % of the analysed compartment-time are too noisy to show.
  p.min_exposure = 0.02 * (counts.t.empty() ? 0.0 : counts.t.back() - cfg.run.t_skip);
  p.content = analysis::ContentBetweenSamples::UpdatedByCrossings;  // exact: crossings.csv has every change
  const flux::PaperFluxLaw law(cfg);
  const double ml = law.balance().m.m_l, mh = law.balance().m.m_h;
  double tw = 0, tsum = 0;
  for (const auto& b : analysis::measure_flux_by_total(counts, crossings, p)) {
    FluxComparisonRow r;
    r.N = b.Nl_mean + b.Nh_mean;
    r.Nl = b.Nl_mean;
    r.Nh = b.Nh_mean;
    r.exposure = b.exposure;
    // The larger of the two errors (the block error alone is unreliable where few blocks saw the bin).
    const auto err = [&](int s) {
      const double e = std::isnan(b.flux_err_block[s]) ? b.flux_err_poisson[s]
                                                       : std::max(b.flux_err_block[s], b.flux_err_poisson[s]);
      return e;
    };
    r.light = ratio(b.flux[0], r.Nl);
    r.light_err = ratio(err(0), r.Nl);
    r.heavy = ratio(b.flux[1], r.Nh);
    r.heavy_err = ratio(err(1), r.Nh);
    r.T = b.T_mean;
    r.T_err = b.T_err;
    r.model_T = law.temperature(r.Nl, r.Nh);
    r.model_light = law.per_sphere(ml, r.model_T);
    r.model_heavy = law.per_sphere(mh, r.model_T);
    r.eq2_light_at_T = std::isnan(r.T) ? kNaN : law.per_sphere(ml, r.T);
    r.eq2_heavy_at_T = std::isnan(r.T) ? kNaN : law.per_sphere(mh, r.T);
    if (!std::isnan(r.T) && r.model_T > 0) {
      tsum += b.exposure * r.T / r.model_T;
      tw += b.exposure;
    }
    fc.rows.push_back(r);
  }
  fc.T_ratio = tw > 0 ? tsum / tw : kNaN;
  window_temperatures(out / layout::kProfiles.name, cfg, fc.T_light_window, fc.T_heavy_window);
  return fc;
}

FigureFiles flux_comparison_figure(const fs::path& report_dir, const std::string& stem,
                                   const std::vector<FluxComparison>& runs) {
  const std::string data = stem + ".csv";
  std::string csv =
      "run,N,Nl,Nh,exposure,light,light_err,heavy,heavy_err,T,T_err,model_light,model_heavy,model_T,eq2_light_at_T,"
      "eq2_heavy_at_T\n";
  const auto cell = [](double v) { return std::isnan(v) ? std::string("nan") : fmt::format("{:.6g}", v); };
  for (std::size_t k = 0; k < runs.size(); ++k) {
    for (const auto& r : runs[k].rows) {
      csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", k, cell(r.N), cell(r.Nl), cell(r.Nh),
                         cell(r.exposure), cell(r.light), cell(r.light_err), cell(r.heavy), cell(r.heavy_err),
                         cell(r.T), cell(r.T_err), cell(r.model_light), cell(r.model_heavy), cell(r.model_T),
                         cell(r.eq2_light_at_T), cell(r.eq2_heavy_at_T));
    }
  }
  fs::create_directories(report_dir / kFigureDir);
  write_file_atomic(report_dir / kFigureDir / data, csv);
  static const char* colours[] = {"black", "red", "blue", "dark-green", "orange"};
  // Columns: 1 run, 2 N, 6 light, 7 err, 8 heavy, 9 err, 10 T, 11 err, 12-14 model, 15-16 Eq. (2) at T_MD.
  const auto panel = [&](int col, int err, int model, int at_T, const std::string& ylabel, bool log) {
    std::string s =
        fmt::format("set ylabel '{}'\n{}", ylabel,
                    log ? "set logscale y\nset format y '10^{%L}'\n" : "unset logscale y\nset format y '%g'\n");
    std::string plots;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      if (runs[k].rows.empty()) continue;
      const auto sel = fmt::format("(column(1) == {} ? $2 : NaN)", k);
      const char* c = colours[k % 5];
      plots += fmt::format("{}'{}' skip 1 using {}:{}:{} with yerrorbars pt 7 ps 0.8 lc rgb '{}' title {} noenhanced",
                           plots.empty() ? "" : ", \\\n     ", data, sel, col, err, c,
                           gnuplot_quoted("MD " + runs[k].label));
      plots += fmt::format(", \\\n     '' skip 1 using {}:{} with lines lw 2 lc rgb '{}' title '{}'", sel, model, c,
                           k == 0 ? "flux model (Eq. 2 with Eq. 3)" : "");
      if (at_T > 0) {
        plots += fmt::format(", \\\n     '' skip 1 using {}:{} with lines lw 1.5 dt 2 lc rgb '{}' title '{}'", sel,
                             at_T, c, k == 0 ? "Eq. 2 at the MD temperature" : "");
      }
    }
    return s + (plots.empty() ? "plot NaN notitle\n" : "plot " + plots + "\n");
  };
  std::string body =
      "set datafile separator ','\nset grid\nset key outside right top\nset xlabel 'spheres in the compartment N'\n"
      "set multiplot layout 3,1\n";
  body += "set yrange [1e-7:1e-1]\n" + panel(6, 7, 12, 15, "light flux per sphere and window", true);
  body += panel(8, 9, 13, 16, "heavy flux per sphere and window", true);
  body += "set autoscale y\n" + panel(10, 11, 14, 0, "temperature T", false);
  body += "unset multiplot\n";
  draw_gnuplot(report_dir, stem,
               "# The flux model against the MD: window flux per sphere and compartment temperature vs N.\n"
               "# Data: " +
                   data + " (run index as in the report's table).\n",
               body, 1200, 1250);
  return {std::string(kFigureDir) + "/" + stem + ".png",
          {std::string(kFigureDir) + "/" + stem + ".svg", std::string(kFigureDir) + "/" + data,
           std::string(kFigureDir) + "/" + stem + ".gp"}};
}

}  // namespace granclock::report
