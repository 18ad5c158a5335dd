#pragma once
// The window flux and the compartment temperature measured as functions of a compartment's content
// (N_l, N_h), from a count series (counts.csv) and the window crossings (crossings.csv): what the
// flux model assumes, F_i(N_l, N_h) per window (docs/MODEL.md §5.2, flux::PaperFluxLaw) and
// T(N_l, N_h) (§5.3), seen in the MD. Plain data in and out: no files, no flux model.
//
// The estimator. The time after t_skip is cut into pieces in which every compartment's content is
// constant (see ContentBetweenSamples). In each piece of length dt, compartment k adds dt to the
// exposure of the bin of its content and dt * windows[k] to the bin's window exposure W; a crossing
// of species i out of k counts in the bin of k's content when it happens. Then, per window,
//     F_i = C_i / W,
// the maximum-likelihood intensity of a point process whose rate depends on the content only.
//
// Errors of F_i (both are reported; the block error is the honest one where blocks_seen is large,
// say 10 or more, and the larger of the two is the safer choice where it is not):
// - Poisson, sqrt(C_i) / W: exact (by the martingale central limit theorem, even though W is random)
//   when, given the content, crossings are independent events. In the MD they are not: a sphere that
//   has just crossed can cross straight back, and spheres leave in bursts, so successive crossings
//   are correlated and this is a lower bound.
// - Block: [t_skip, t_end] is cut into `blocks` equal blocks of time (each sampling interval goes
//   whole to the block where it starts); with C_b, W_b the bin's count and window exposure in
//   block b, the ratio estimator's variance is
//       var F = B/(B-1) sum_b (C_b - F W_b)^2 / W^2      (B = blocks, empty blocks included).
//   It takes in every correlation of the residuals C_b - F W_b shorter than a block (recrossings,
//   bursts, compartments exchanging the same spheres), and needs only those residuals to be
//   independent between blocks; the content itself (hence W_b) may stay correlated far longer, e.g.
//   over an OSC dwell time. It is itself uncertain by about 1/sqrt(2 (blocks_seen - 1)), and NaN
//   when fewer than two blocks saw the bin.
//
// Temperature: the samples' T_k (the temperature of compartment k's whole content, both species,
// counts.csv), each weighted by the time it stands for (its sampling interval, clipped at t_skip),
// NaN skipped, binned by the sample's content; its error is the block error of the same ratio form.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "analysis/Counts.hpp"

namespace granclock::analysis {

// One passage through a window (crossings.csv, with compartments 0-based).
struct WindowCrossing {
  double t = 0;
  int species = 0;       // 0 light, 1 heavy
  int from = 0, to = 0;  // 0-based compartments
};

enum class ContentBetweenSamples {
  // The sample at t_s stands for [t_s, t_{s+1}): the counts are taken as piecewise constant between
  // samples, and a crossing in (t_s, t_{s+1}] counts in the bin of its source's content at t_s. The
  // content drifts within an interval (by about the square root of the crossings in it), which blurs
  // the bins by that much; it needs only the counts to be sampled, not every change recorded.
  HeldFromSample,
  // The sample at t_s, updated at every crossing: exact, since a sphere belongs to the compartment
  // of its centre, which moves to another compartment only through a window. The content so carried
  // to t_{s+1} must equal that sample, or std::invalid_argument names the interval (crossings that do
  // not belong to these counts, or are incomplete). Needs every crossing in the analysed time.
  UpdatedByCrossings,
};

struct WindowFluxParams {
  std::vector<int> windows;   // windows of each compartment [k] (windows_per_compartment)
  double t_skip = 0;          // only (t_skip, t_end] is analysed (t_end: the last sample)
  double dNl = 20, dNh = 10;  // bin widths of measure_flux_by_content: bin [j dNl, (j+1) dNl) x ...
  double dN = 20;             // bin width of measure_flux_by_total, along N = N_l + N_h
  double min_exposure = 0;    // report only bins with more exposure (compartment-time) than this
  int blocks = 20;            // time blocks of the block errors (at least 2)
  ContentBetweenSamples content = ContentBetweenSamples::HeldFromSample;
};

struct FluxBin {
  // The bin, [lo, hi). measure_flux_by_content bins N_l and N_h, and N spans Nl_lo + Nh_lo to
  // Nl_hi + Nh_hi; measure_flux_by_total bins N, and N_l, N_h span (-inf, inf).
  double Nl_lo = 0, Nl_hi = 0, Nh_lo = 0, Nh_hi = 0, N_lo = 0, N_hi = 0;
  double Nl_mean = 0, Nh_mean = 0;           // the content actually seen, exposure-weighted: evaluate a law here
  double exposure = 0;                       // compartment-time spent in the bin
  double window_exposure = 0;                // the sum of exposure x windows of the compartment: W
  int blocks_seen = 0;                       // blocks with exposure in the bin
  std::array<std::uint64_t, 2> crossings{};  // out of the bin, per species (0 light, 1 heavy)
  std::array<double, 2> flux{};              // per window: crossings / W
  std::array<double, 2> flux_err_poisson{};  // sqrt(crossings) / W (a lower bound, see above)
  std::array<double, 2> flux_err_block{};    // NaN when blocks_seen < 2
  double T_mean = 0, T_err = 0;              // NaN where no sample with a temperature fell in the bin
  double T_weight = 0;                       // the time the samples with a temperature stand for
  std::size_t T_samples = 0;                 // (sample, compartment) pairs with a temperature in the bin

  [[nodiscard]] double centre_Nl() const { return 0.5 * (Nl_lo + Nl_hi); }
  [[nodiscard]] double centre_Nh() const { return 0.5 * (Nh_lo + Nh_hi); }
  [[nodiscard]] double centre_N() const { return 0.5 * (N_lo + N_hi); }
};

// How many windows each compartment has (docs/MODEL.md §2.1, flux::CompartmentGraph): 2 on a ring
// (for K = 2 too: the walls at x = 0 and x = L_x are two windows between the same pair), 1 for the
// end compartments of a line. Throws std::invalid_argument for K < 2.
[[nodiscard]] std::vector<int> windows_per_compartment(int K, bool cyclic);

// Bins by (N_l, N_h) with widths dNl, dNh. Rows ordered by N_l bin, then N_h bin. Throws
// std::invalid_argument naming the parameter: "counts" (ragged rows, K < 1, times not increasing,
// a non-finite count), "windows" (not K entries, or one below 1), "crossings" (species not 0/1,
// compartment outside 0..K-1, from == to, non-finite time; and see UpdatedByCrossings), "dNl", "dNh",
// "blocks", "min_exposure", "t_skip".
[[nodiscard]] std::vector<FluxBin> measure_flux_by_content(const CountSeries& counts,
                                                           const std::vector<WindowCrossing>& crossings,
                                                           const WindowFluxParams& p);

// The 1-D projection: bins by N = N_l + N_h only (width dN), whatever the composition; each row's
// Nl_mean, Nh_mean is where to evaluate a law F_i(N_l, N_h) to draw it against the row (exact for a
// law N_i f(N) in a narrow bin; otherwise the law at the mean content, not the mean of the law).
// Where the composition at a given N wanders slowly (OSC), a wide bin mixes compositions block by
// block, and the block error, rightly, grows with that spread. Throws as measure_flux_by_content,
// with "dN" for the width.
[[nodiscard]] std::vector<FluxBin> measure_flux_by_total(const CountSeries& counts,
                                                         const std::vector<WindowCrossing>& crossings,
                                                         const WindowFluxParams& p);

}  // namespace granclock::analysis
