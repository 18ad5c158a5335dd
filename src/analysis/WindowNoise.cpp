#include "analysis/WindowNoise.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

// Why the difference estimator has expectation 1 for Poisson intervals. Let the crossings a -> b and
// b -> a of window w in interval j be independent Poisson numbers A_j, B_j with means alpha_j, beta_j
// (any rates, varying in time as they like), independent between intervals. With D = net_j - net_j+1,
//     E[D^2] = Var D + (E D)^2 = alpha_j + beta_j + alpha_j+1 + beta_j+1 + (m_j - m_j+1)^2,
// m_j = alpha_j - beta_j the mean net number, since a Poisson number's variance is its mean and the
// four numbers are independent; and E[total_j + total_j+1] = alpha_j + beta_j + alpha_j+1 + beta_j+1.
// So wherever the mean net number is the same in neighbouring intervals, E[numerator] = E[denominator]
// term by term, exactly, and K^2, the ratio of their sums, tends to 1 (its bias as a ratio falls as
// one over the crossings counted). A slow drift of the mean net flux leaves (m_j - m_j+1)^2 / 2, of
// order (Δt dm/dt)^2, where the plain estimator keeps the whole variance of m_j over the run.

namespace granclock::analysis {

namespace {

constexpr double kNaN = NoiseEstimate::kNaN;
constexpr int kMinBlocks = 10;  // fewer blocks: no error quoted

[[noreturn]] void bad(const char* parameter, const std::string& why) {
  throw std::invalid_argument(fmt::format("window noise: {}: {}", parameter, why));
}

// A crossing placed on its window: sign +1 for a -> b (window w joins a = w and b = w + 1), -1 back.
struct PlacedCrossing {
  double t = 0;
  int species = 0, window = 0, sign = 0;
};

int window_count(const WindowNoiseParams& p) {
  if (p.cyclic) return p.K == 2 ? 1 : p.K;
  return p.K - 1;
}

// Which window joins from and to, and in which direction; nullopt where no window joins them.
std::optional<PlacedCrossing> place(const WindowCrossing& x, const WindowNoiseParams& p) {
  const int K = p.K;
  if (x.from == x.to) return std::nullopt;
  if (p.cyclic && K == 2) return PlacedCrossing{x.t, x.species, 0, x.from == 0 ? +1 : -1};
  const bool forward = x.to == x.from + 1 || (p.cyclic && x.from == K - 1 && x.to == 0);
  const bool backward = x.from == x.to + 1 || (p.cyclic && x.to == K - 1 && x.from == 0);
  if (forward) return PlacedCrossing{x.t, x.species, x.from, +1};
  if (backward) return PlacedCrossing{x.t, x.species, x.to, -1};
  return std::nullopt;
}

void validate(const WindowNoiseParams& p) {
  if (p.K < 2) bad("K", fmt::format("{} compartments (at least 2)", p.K));
  if (!std::isfinite(p.t_skip)) bad("t_skip", fmt::format("{} (not finite)", p.t_skip));
  if (!std::isfinite(p.t_end) || !(p.t_end > p.t_skip))
    bad("t_end", fmt::format("{} (must be finite and > t_skip = {})", p.t_end, p.t_skip));
  if (p.dts.empty()) bad("dts", "no interval length given");
  for (const double dt : p.dts) {
    if (!(dt > 0) || !std::isfinite(dt)) bad("dts", fmt::format("interval length {} (must be > 0)", dt));
  }
  if (p.blocks < kMinBlocks) bad("blocks", fmt::format("{} (at least {})", p.blocks, kMinBlocks));
  if (!(p.level > 0 && p.level < 1)) bad("level", fmt::format("{} (must be in (0, 1))", p.level));
}

// The crossings in [t_skip, t_end) on their windows; refuses what no window of the cell can carry.
std::vector<PlacedCrossing> place_all(const std::vector<WindowCrossing>& crossings, const WindowNoiseParams& p) {
  std::vector<PlacedCrossing> placed;
  placed.reserve(crossings.size());
  for (std::size_t i = 0; i < crossings.size(); ++i) {
    const WindowCrossing& x = crossings[i];
    if (x.species != 0 && x.species != 1) bad("crossings", fmt::format("crossing {}: species {}", i, x.species));
    if (!std::isfinite(x.t)) bad("crossings", fmt::format("crossing {}: time {}", i, x.t));
    const bool in_range = x.from >= 0 && x.from < p.K && x.to >= 0 && x.to < p.K;
    const auto where = in_range ? place(x, p) : std::nullopt;
    if (!where) {
      bad("crossings", fmt::format("crossing {}: from {} to {} (0-based): no window joins them on a {} of K = {}", i,
                                   x.from, x.to, p.cyclic ? "ring" : "line", p.K));
    }
    if (x.t >= p.t_skip && x.t < p.t_end) placed.push_back(*where);
  }
  if (placed.empty()) bad("crossings", fmt::format("none in [t_skip, t_end) = [{}, {})", p.t_skip, p.t_end));
  return placed;
}

// net and total per window and interval, for one species and one Δt: [window][interval].
struct IntervalCounts {
  std::vector<std::vector<double>> net, total;
  [[nodiscard]] std::size_t intervals() const { return net.empty() ? 0 : net.front().size(); }
};

IntervalCounts count_intervals(const std::vector<PlacedCrossing>& placed, int species, double t_skip, double dt,
                               std::size_t n, int windows) {
  IntervalCounts c;
  c.net.assign(static_cast<std::size_t>(windows), std::vector<double>(n, 0.0));
  c.total = c.net;
  for (const PlacedCrossing& x : placed) {
    if (x.species != species) continue;
    const double j = std::floor((x.t - t_skip) / dt);
    if (j < 0 || j >= static_cast<double>(n)) continue;  // in the remainder after the last interval
    const auto w = static_cast<std::size_t>(x.window), jj = static_cast<std::size_t>(j);
    c.net[w][jj] += x.sign;
    c.total[w][jj] += 1;
  }
  return c;
}

// Student's t quantile for p near 1 from the normal one, by the Cornish-Fisher expansion
// (Abramowitz & Stegun 26.7.5); for dof >= 9, as kMinBlocks ensures, within 1e-3 of the exact value.
double student_quantile(double p, double dof) {
  const double z = normal_quantile(p), z2 = z * z;
  const double g1 = (z2 + 1) * z / 4;
  const double g2 = ((5 * z2 + 16) * z2 + 3) * z / 96;
  const double g3 = (((3 * z2 + 19) * z2 + 17) * z2 - 15) * z / 384;
  const double g4 = ((((79 * z2 + 776) * z2 + 1482) * z2 - 1920) * z2 - 945) * z / 92160;
  return z + g1 / dof + g2 / (dof * dof) + g3 / (dof * dof * dof) + g4 / (dof * dof * dof * dof);
}

// The difference estimator over the pairs with both intervals selected, with its block error.
void difference_estimate(const IntervalCounts& c, const std::vector<bool>& selected, int blocks, double level,
                         NoiseEstimate& e) {
  const std::size_t n = c.intervals();
  if (n < 2) return;
  const std::size_t pairs = n - 1;
  const std::size_t B = std::min(static_cast<std::size_t>(blocks), pairs);
  std::vector<double> y(B, 0.0), x(B, 0.0);
  for (std::size_t j = 0; j < pairs; ++j) {
    if (!selected[j] || !selected[j + 1]) continue;
    ++e.pairs;
    const std::size_t b = j * B / pairs;
    for (std::size_t w = 0; w < c.net.size(); ++w) {
      const double d = c.net[w][j] - c.net[w][j + 1];
      y[b] += d * d / 2;
      x[b] += (c.total[w][j] + c.total[w][j + 1]) / 2;
    }
  }
  double X = 0, Y = 0;
  for (std::size_t b = 0; b < B; ++b) {
    X += x[b];
    Y += y[b];
    e.blocks_seen += x[b] > 0;
  }
  if (!(X > 0)) return;
  e.K2 = Y / X;
  e.K = std::sqrt(e.K2);
  if (e.blocks_seen < kMinBlocks) return;
  double ss = 0;
  for (std::size_t b = 0; b < B; ++b) ss += (y[b] - e.K2 * x[b]) * (y[b] - e.K2 * x[b]);
  const auto seen = static_cast<double>(e.blocks_seen);  // empty blocks add nothing, and no freedom
  e.K2_err = std::sqrt(seen / (seen - 1) * ss) / X;
  if (e.K > 0) e.K_err = e.K2_err / (2 * e.K);
  const double t = student_quantile((1 + level) / 2, e.blocks_seen - 1);
  e.K_ci = {std::sqrt(std::max(0.0, e.K2 - t * e.K2_err)), std::sqrt(e.K2 + t * e.K2_err)};
}

// Var(net) / mean(total) over the selected intervals, per window, the windows pooled.
void plain_estimate(const IntervalCounts& c, const std::vector<bool>& selected, NoiseEstimate& e) {
  const auto used = static_cast<std::size_t>(std::count(selected.begin(), selected.end(), true));
  e.intervals = used;
  if (used < 2) return;
  double variance_sum = 0, total_sum = 0;
  for (std::size_t w = 0; w < c.net.size(); ++w) {
    double net_sum = 0;
    for (std::size_t j = 0; j < c.intervals(); ++j) {
      if (!selected[j]) continue;
      net_sum += c.net[w][j];
      total_sum += c.total[w][j];
    }
    const double mean = net_sum / static_cast<double>(used);
    double ss = 0;
    for (std::size_t j = 0; j < c.intervals(); ++j) {
      if (selected[j]) ss += (c.net[w][j] - mean) * (c.net[w][j] - mean);
    }
    variance_sum += ss / static_cast<double>(used - 1);
  }
  const auto windows = static_cast<double>(c.net.size()), per_interval = static_cast<double>(used);
  e.mean_total = total_sum / per_interval / windows;
  if (e.mean_total > 0) e.K2_plain = variance_sum / windows / e.mean_total;
}

NoiseEstimate estimate(const IntervalCounts& c, const std::vector<bool>& selected, const WindowNoiseParams& p) {
  NoiseEstimate e;
  plain_estimate(c, selected, e);
  difference_estimate(c, selected, p.blocks, p.level, e);
  return e;
}

// Whether each interval is "cluster" (the largest compartment holds more than f_c of the gas at the
// interval's midpoint); see the header.
std::vector<bool> cluster_intervals(const CountSeries& counts, double t_skip, double dt, std::size_t n, double f_c) {
  std::vector<bool> cluster(n, false);
  for (std::size_t j = 0; j < n; ++j) {
    const double mid = t_skip + (static_cast<double>(j) + 0.5) * dt;
    const auto after = std::upper_bound(counts.t.begin(), counts.t.end(), mid);
    if (after == counts.t.begin()) bad("counts", fmt::format("no sample at or before t = {}", mid));
    const auto s = static_cast<std::size_t>(after - counts.t.begin()) - 1;
    double largest = 0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(counts.K); ++k)
      largest = std::max(largest, counts.Nl[s][k] + counts.Nh[s][k]);
    cluster[j] = largest > f_c * counts.total(s);
  }
  return cluster;
}

void validate_counts(const CountSeries& c, const WindowNoiseParams& p) {
  if (!(p.f_c > 0 && p.f_c < 1)) bad("f_c", fmt::format("{} (must be in (0, 1))", p.f_c));
  if (c.K != p.K) bad("counts", fmt::format("K = {}, but the cell has K = {}", c.K, p.K));
  const std::size_t n = c.size(), K = static_cast<std::size_t>(c.K);
  if (c.Nl.size() != n || c.Nh.size() != n) bad("counts", "ragged columns");
  for (std::size_t s = 0; s < n; ++s) {
    if (c.Nl[s].size() != K || c.Nh[s].size() != K)
      bad("counts", fmt::format("sample {} does not have K = {} entries", s, K));
    if (!std::isfinite(c.t[s]) || (s > 0 && !(c.t[s] > c.t[s - 1])))
      bad("counts", fmt::format("times not finite and increasing at sample {}", s));
    if (!(c.total(s) > 0)) bad("counts", fmt::format("sample {} holds no sphere", s));
  }
}

std::vector<WindowNoiseRow> measure(const std::vector<WindowCrossing>& crossings, const CountSeries* counts,
                                    const WindowNoiseParams& p) {
  validate(p);
  if (counts != nullptr) validate_counts(*counts, p);
  const std::vector<PlacedCrossing> placed = place_all(crossings, p);
  const int windows = window_count(p);
  std::vector<WindowNoiseRow> rows;
  for (int species = 0; species < 2; ++species) {
    for (const double dt : p.dts) {
      WindowNoiseRow r;
      r.species = species;
      r.dt = dt;
      r.windows = windows;
      r.intervals = static_cast<std::size_t>(std::floor((p.t_end - p.t_skip) / dt));
      const IntervalCounts c = count_intervals(placed, species, p.t_skip, dt, r.intervals, windows);
      r.all = estimate(c, std::vector<bool>(r.intervals, true), p);
      if (counts != nullptr) {
        std::vector<bool> cluster = cluster_intervals(*counts, p.t_skip, dt, r.intervals, p.f_c);
        r.cluster = estimate(c, cluster, p);
        cluster.flip();
        r.spread = estimate(c, cluster, p);
      }
      rows.push_back(r);
    }
  }
  return rows;
}

}  // namespace

std::vector<WindowNoiseRow> measure_window_noise(const std::vector<WindowCrossing>& crossings,
                                                 const WindowNoiseParams& p) {
  return measure(crossings, nullptr, p);
}

std::vector<WindowNoiseRow> measure_window_noise(const std::vector<WindowCrossing>& crossings,
                                                 const CountSeries& counts, const WindowNoiseParams& p) {
  return measure(crossings, &counts, p);
}

}  // namespace granclock::analysis
