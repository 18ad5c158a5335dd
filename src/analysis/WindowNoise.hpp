#pragma once
// The noise amplitude K of the flux model measured from window crossings (docs/MODEL.md §5.5, §5.8).
// The noisy flux model moves F dt + K sqrt(F dt) xi spheres per window, direction and species in a
// step dt, so the net number through a window in an interval Δt has the variance
// K^2 (F_ab + F_ba) Δt: K^2 is the variance of the net number over the mean total number. Crossings
// that are independent (Poisson) give K^2 = 1; bursts (m spheres at once) give m; a sphere that
// crosses and comes straight back adds to the total but not to the net, and gives K^2 < 1 once Δt
// is much longer than the return time. Plain data in and out: no files, no flux model.
//
// The estimator. [t_skip, t_end] is cut into n = floor((t_end - t_skip) / Δt) consecutive intervals
// (the remainder at the end is left out). Per window w and interval j, with a, b its two compartments,
//     net_wj = (crossings a -> b) - (crossings b -> a),   total_wj = (a -> b) + (b -> a),
// and over the consecutive pairs (j, j + 1), pooled over the windows,
//     K^2 = sum_wj (net_wj - net_w,j+1)^2 / 2  /  sum_wj (total_wj + total_w,j+1) / 2.
// Why the difference: a cluster that builds and empties moves a mean net flux that changes over its
// dwell time; Var(net) takes that change in as noise (the plain estimator Var(net) / mean(total),
// also reported, is biased upward by it), the difference of neighbours removes all of it that is
// slow on the scale Δt. What it assumes: the mean net flux changes little from one interval to the
// next (its change adds (E net_j - E net_j+1)^2 / 2 to the numerator), and the correlation time of
// the crossings is short against Δt, or K^2 depends on Δt (it is then the Δt-dependent Fano
// factor of the net number, which is what the flux model's noise over a step of that length needs).
// Unbiased for Poisson intervals: see WindowNoise.cpp.
//
// The error: the pairs are cut into B blocks of consecutive pairs (pair j goes to block
// floor(j B / (n - 1)), B = min(blocks, n - 1)); with y_b, x_b the numerator and denominator sums of
// block b (all windows), X = sum_b x_b, the ratio's block variance (as analysis/WindowFlux does it)
//     var K^2 = S/(S-1) sum_b (y_b - K^2 x_b)^2 / X^2     (S = blocks_seen, the blocks with x_b > 0)
// takes in every correlation shorter than a block (windows exchanging the same spheres, bursts,
// recrossings). It is NaN where fewer than 10 blocks saw a pair (an error from fewer blocks is itself
// uncertain by more than 1/sqrt(2 * 9) = 24 %). K = sqrt(K^2) with the delta-method error
// err(K^2) / (2 K); the interval at `level` is K^2 +- t err(K^2) (t: Student's quantile with
// blocks_seen - 1 degrees of freedom, as a block variance has), mapped through the square root.
//
// States (measure_window_noise with counts): an interval is "cluster" when at its midpoint (the last
// count sample at or before it, counts held between samples) the largest compartment holds more
// than f_c of the gas, otherwise "spread". No hysteresis, unlike analysis/Clustering: the point is
// what the noise is in either state, not when episodes begin and end. A pair counts in a state when
// both its intervals are in it; the blocks stay those of the whole run.
//
// Windows follow flux::CompartmentGraph: on a ring window w joins w and w + 1 (mod K), on a line w
// joins w and w + 1 (w < K - 1). For K = 2 on a ring the two walls join the same pair and a crossing
// does not say through which it went: they are taken as one window (independent Poisson crossings
// through both are still Poisson, so K^2 keeps its meaning).
#include <cstddef>
#include <limits>
#include <vector>

#include "analysis/Counts.hpp"
#include "analysis/Statistics.hpp"
#include "analysis/WindowFlux.hpp"

namespace granclock::analysis {

struct WindowNoiseParams {
  int K = 3;                // compartments
  bool cyclic = true;       // ring or line
  double t_skip = 0;        // the analysed time [t_skip, t_end]
  double t_end = 0;         // (a run stopped early: its last count sample)
  std::vector<double> dts;  // interval lengths Δt, each > 0
  int blocks = 20;          // blocks of the error (at least 10)
  double f_c = 0.6;         // the state's threshold, in (0, 1) (with counts only)
  double level = 0.95;      // of the intervals, in (0, 1)
};

struct NoiseEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t pairs = 0;            // consecutive pairs of intervals used
  std::size_t intervals = 0;        // intervals used by the plain estimator
  int blocks_seen = 0;              // blocks holding at least one pair with a crossing
  double mean_total = kNaN;         // crossings per window and interval, both directions
  double K2 = kNaN, K2_err = kNaN;  // the difference estimator and its block error
  double K = kNaN, K_err = kNaN;    // sqrt(K2), err(K2) / (2 K)
  Interval K_ci{kNaN, kNaN};        // at params.level
  double K2_plain = kNaN;           // Var(net) / mean(total), pooled over the windows
};

struct WindowNoiseRow {
  int species = 0;                // 0 light, 1 heavy
  double dt = 0;                  // Δt
  std::size_t intervals = 0;      // n
  int windows = 0;                // windows pooled
  NoiseEstimate all;              // every interval
  NoiseEstimate cluster, spread;  // by state; empty (pairs = 0) without counts
};

// One row per species (light first) and Δt (in the order given). Throws std::invalid_argument naming
// the parameter: "t_skip" or "t_end" (not finite, t_end <= t_skip), "dts" (empty, a Δt not > 0 or
// not finite), "blocks" (< 10), "level", "K" (< 2), "crossings" (species not 0/1, compartments out of
// range, equal or not joined by a window, a time not finite; or none in [t_skip, t_end)).
// A Δt that leaves fewer than two intervals gives a row with intervals < 2 and NaN estimates.
[[nodiscard]] std::vector<WindowNoiseRow> measure_window_noise(const std::vector<WindowCrossing>& crossings,
                                                               const WindowNoiseParams& p);

// The same, with each estimate also split by the state of the gas read from counts (its K must be
// p.K, its times increasing, and a sample at or before every interval's midpoint): "counts" or
// "f_c" named in the exception otherwise.
[[nodiscard]] std::vector<WindowNoiseRow> measure_window_noise(const std::vector<WindowCrossing>& crossings,
                                                               const CountSeries& counts, const WindowNoiseParams& p);

}  // namespace granclock::analysis
