#pragma once
// The flux surfaces F_l(N_l, N_h) and F_h(N_l, N_h) measured in the MD (docs/MODEL.md §5.11): the
// table `granclock flux-surface` writes (one row per content and v': the crossings counted over a
// time), and a smooth law fitted to it once. Nothing here is fitted to the phase diagram: the
// contents are held fixed in a probe compartment, and the fit is a Poisson regression of the
// counts, so rare crossings (a cold cluster's heavy spheres) weigh as their counts say.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/Config.hpp"

namespace granclock::flux {

// One probe: the content, how long the crossings were counted, their numbers per species (both
// directions of the one window; the flux through ONE window is crossings / (2 t)), and the
// species' temperatures m <v^2> / 3 over the measurement (NaN where the species is absent).
struct FluxSurfaceRow {
  double v_prime = 0;
  int n_light = 0, n_heavy = 0;
  double t_measured = 0;
  std::array<std::uint64_t, 2> crossings{};
  std::array<double, 2> temperature{};
  std::uint64_t events = 0;
  double wall_seconds = 0;
  [[nodiscard]] int count(int species) const { return species == 0 ? n_light : n_heavy; }
};

struct FluxSurfaceTable {
  // The keys the fluxes depend on (cell, gas, floor; not the content or the drive), as written.
  std::vector<std::pair<std::string, std::string>> cell;
  std::vector<FluxSurfaceRow> rows;
  [[nodiscard]] std::vector<double> v_primes() const;  // measured, ascending
};

// The keys a table records and a run must share with it.
[[nodiscard]] const std::vector<std::string>& flux_surface_keys();
[[nodiscard]] std::vector<std::pair<std::string, std::string>> flux_surface_cell(const Config& cfg);

// Text format: '# key = value' lines, one column header, then one CSV row per probe. parse throws
// ConfigError naming `source` and the line.
[[nodiscard]] std::string format_flux_surface_header(const Config& cfg);
[[nodiscard]] std::string format_flux_surface_row(const FluxSurfaceRow& row);
[[nodiscard]] FluxSurfaceTable parse_flux_surface(std::string_view text, const std::string& source);

// The table shipped with granclock (data/flux_surface.csv, compiled in), and the table a run uses:
// flux.surface_file when set, else the shipped one.
[[nodiscard]] const FluxSurfaceTable& builtin_flux_surface();
[[nodiscard]] const FluxSurfaceTable& flux_surface_for(const Config& cfg);

// ln(rate per sphere) of one species at one v' as a polynomial of total degree `degree` in
// u = sqrt((N_l + kOffset) / kScale) and w = sqrt((N_h + kOffset) / kScale), fitted by Poisson
// maximum likelihood to the counts (each row's expected count is 2 t N_s exp(P)). The square roots
// spread the few-sphere contents, where the rate changes fastest; the offset keeps the slope finite
// at an empty species. deviance/dof near 1 means the polynomial describes the counts within their
// Poisson noise (crossings come in bursts, so 1-2 is the floor; docs/MODEL.md §5.11).
struct LogRateFit {
  static constexpr double kScale = 1000.0, kOffset = 5.0;
  int degree = 0;
  std::vector<double> coefficients;  // of u^a w^b, a + b <= degree, by total degree then falling a
  double deviance = 0;
  int points = 0, dof = 0;
  std::uint64_t crossings = 0;
  [[nodiscard]] double log_rate(double Nl, double Nh) const;
  // d ln(rate) / dN_l and / dN_h
  [[nodiscard]] std::pair<double, double> gradient(double Nl, double Nh) const;
};
[[nodiscard]] LogRateFit fit_log_rate(const std::vector<FluxSurfaceRow>& rows, int species, int degree);

}  // namespace granclock::flux
