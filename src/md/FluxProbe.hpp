#pragma once
// The window flux out of a compartment of fixed content (N_l, N_h), measured in the MD: the
// ingredient of the measured flux law (docs/MODEL.md §5.11). One compartment on a ring
// (cell.K = 1): its partition joins it to itself, so a sphere that leaves through the window
// comes back in through the other side and the content never changes, while the gas at the
// window is the MD's own (rims, a window in both directions, the driven floor). Kernel only: no
// I/O, the caller picks the contents and writes the table.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/Config.hpp"

namespace granclock::md {

struct FluxProbeSpec {
  int n_light = 0, n_heavy = 0;  // the content (at least one sphere)
  double t_warm = 1000;          // the driven steady state forms (not measured)
  double t_measure = 4000;       // crossings counted over this time
  int blocks = 8;                // ... also in this many equal blocks (batch means: the count's real error)
};

struct FluxProbeResult {
  bool complete = false;                     // false: stopped early (nothing measured)
  double t_measured = 0;                     // simulated time the crossings were counted over
  std::array<std::uint64_t, 2> crossings{};  // per species (light, heavy), both directions
  // The same per block of t_measure / blocks: a sphere keeps its energy for many crossings, so
  // the counts are over-dispersed and their spread over blocks, not sqrt(count), is their error.
  std::vector<std::array<std::uint64_t, 2>> block_crossings;
  std::array<double, 2> temperature{};  // per species, m <v^2> / 3 averaged over the measurement (NaN: none)
  std::uint64_t events = 0;
  // The flux through ONE window out of the compartment, per species: a ring compartment has two
  // windows and every crossing here leaves through one of them.
  [[nodiscard]] double flux(int species) const { return static_cast<double>(crossings[species]) / (2.0 * t_measured); }
};

// Runs the cell of `cell` (its geometry, masses, restitution, drive and run.seed; cell.K and
// cell.cyclic are replaced by a ring of one) with the given content. stop() is polled every few
// units of simulated time; when it returns true the probe returns at once, incomplete.
[[nodiscard]] FluxProbeResult probe_window_flux(const Config& cell, const FluxProbeSpec& spec,
                                                const std::function<bool()>& stop = {});

// The configuration probe_window_flux runs (also what `granclock md` would run to watch it).
[[nodiscard]] Config flux_probe_config(const Config& cell, const FluxProbeSpec& spec);

}  // namespace granclock::md
