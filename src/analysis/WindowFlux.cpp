#include "analysis/WindowFlux.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace granclock::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void bad(const char* parameter, const std::string& why) {
  throw std::invalid_argument(fmt::format("window flux: {}: {}", parameter, why));
}

// Which bin a content falls in: two integer indices (the second is 0 for the 1-D binning).
struct Binning {
  bool by_total = false;
  double dNl = 1, dNh = 1, dN = 1;

  using Key = std::pair<long long, long long>;
  [[nodiscard]] Key key(double Nl, double Nh) const {
    if (by_total) return {static_cast<long long>(std::floor((Nl + Nh) / dN)), 0};
    return {static_cast<long long>(std::floor(Nl / dNl)), static_cast<long long>(std::floor(Nh / dNh))};
  }
  void set_edges(const Key& k, FluxBin& b) const {
    const auto i = static_cast<double>(k.first), j = static_cast<double>(k.second);
    if (by_total) {
      b.N_lo = i * dN;
      b.N_hi = (i + 1) * dN;
      b.Nl_lo = b.Nh_lo = -kInf;
      b.Nl_hi = b.Nh_hi = kInf;
      return;
    }
    b.Nl_lo = i * dNl;
    b.Nl_hi = (i + 1) * dNl;
    b.Nh_lo = j * dNh;
    b.Nh_hi = (j + 1) * dNh;
    b.N_lo = b.Nl_lo + b.Nh_lo;
    b.N_hi = b.Nl_hi + b.Nh_hi;
  }
};

// What one bin gathers, in total and per block of time (for the block errors).
struct BinSums {
  explicit BinSums(int blocks)
      : window_exposure_b(blocks, 0.0),
        crossings_b{std::vector<double>(blocks, 0.0), std::vector<double>(blocks, 0.0)},
        T_weight_b(blocks, 0.0),
        T_weighted_b(blocks, 0.0) {}
  double exposure = 0, window_exposure = 0, Nl_time = 0, Nh_time = 0;
  std::array<std::uint64_t, 2> crossings{};
  std::size_t T_samples = 0;
  std::vector<double> window_exposure_b;
  std::array<std::vector<double>, 2> crossings_b;
  std::vector<double> T_weight_b, T_weighted_b;  // sum of w and of w T
};

// The ratio R = sum_b y_b / sum_b x_b and the delta-method error of R from B independent blocks,
// sqrt(B/(B-1) sum_b (y_b - R x_b)^2) / sum_b x_b; NaN with fewer than two blocks where x_b > 0.
struct Ratio {
  double value = kNaN, block_err = kNaN;
  int blocks_seen = 0;
};
Ratio block_ratio(const std::vector<double>& y, const std::vector<double>& x) {
  Ratio r;
  const double X = std::accumulate(x.begin(), x.end(), 0.0), Y = std::accumulate(y.begin(), y.end(), 0.0);
  if (!(X > 0)) return r;
  r.value = Y / X;
  double ss = 0;
  for (std::size_t b = 0; b < x.size(); ++b) {
    r.blocks_seen += x[b] > 0;
    const double d = y[b] - r.value * x[b];
    ss += d * d;
  }
  const auto B = static_cast<double>(x.size());
  if (r.blocks_seen >= 2) r.block_err = std::sqrt(B / (B - 1) * ss) / X;
  return r;
}

void validate(const CountSeries& c, const std::vector<WindowCrossing>& crossings, const WindowFluxParams& p) {
  if (c.K < 1) bad("counts", fmt::format("K = {}", c.K));
  const std::size_t n = c.t.size(), K = static_cast<std::size_t>(c.K);
  if (c.Nl.size() != n || c.Nh.size() != n || c.T.size() != n)
    bad("counts", fmt::format("{} times but {} N_l, {} N_h, {} T rows", n, c.Nl.size(), c.Nh.size(), c.T.size()));
  for (std::size_t s = 0; s < n; ++s) {
    if (c.Nl[s].size() != K || c.Nh[s].size() != K || c.T[s].size() != K)
      bad("counts", fmt::format("sample {} does not have K = {} entries per column", s, K));
    if (!std::isfinite(c.t[s]) || (s > 0 && !(c.t[s] > c.t[s - 1])))
      bad("counts", fmt::format("times not finite and increasing at sample {} (t = {})", s, c.t[s]));
    for (std::size_t k = 0; k < K; ++k) {
      if (!std::isfinite(c.Nl[s][k]) || !std::isfinite(c.Nh[s][k]))
        bad("counts", fmt::format("non-finite count at sample {}, compartment {}", s, k + 1));
    }
  }
  if (p.windows.size() != K) bad("windows", fmt::format("{} entries for K = {} compartments", p.windows.size(), K));
  for (std::size_t k = 0; k < K; ++k) {
    if (p.windows[k] < 1) bad("windows", fmt::format("compartment {} has {} windows", k + 1, p.windows[k]));
  }
  for (std::size_t i = 0; i < crossings.size(); ++i) {
    const auto& x = crossings[i];
    if (x.species != 0 && x.species != 1) bad("crossings", fmt::format("crossing {}: species {}", i, x.species));
    if (x.from < 0 || x.from >= c.K || x.to < 0 || x.to >= c.K || x.from == x.to)
      bad("crossings", fmt::format("crossing {}: from {} to {} (0-based, K = {})", i, x.from, x.to, c.K));
    if (!std::isfinite(x.t)) bad("crossings", fmt::format("crossing {}: time {}", i, x.t));
  }
  if (!std::isfinite(p.t_skip)) bad("t_skip", fmt::format("{}", p.t_skip));
  if (p.blocks < 2) bad("blocks", fmt::format("{} (at least 2)", p.blocks));
  if (!(p.min_exposure >= 0) || !std::isfinite(p.min_exposure)) bad("min_exposure", fmt::format("{}", p.min_exposure));
}

std::vector<FluxBin> measure(const CountSeries& c, const std::vector<WindowCrossing>& crossings,
                             const WindowFluxParams& p, const Binning& binning) {
  validate(c, crossings, p);
  const std::size_t n = c.size(), K = static_cast<std::size_t>(c.K);
  if (n < 2 || c.t.back() <= p.t_skip) return {};
  const double t0 = std::max(c.t.front(), p.t_skip), t_end = c.t.back();
  const double block_length = (t_end - t0) / p.blocks;
  auto block_of = [&](double t) {
    return static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor((t - t0) / block_length)), 0, p.blocks - 1));
  };

  std::map<Binning::Key, BinSums> bins;
  auto bin = [&](double Nl, double Nh) -> BinSums& {
    return bins.try_emplace(binning.key(Nl, Nh), p.blocks).first->second;
  };
  auto expose = [&](BinSums& b, std::size_t block, double dt, double Nl, double Nh, int windows) {
    b.exposure += dt;
    b.window_exposure += dt * windows;
    b.window_exposure_b[block] += dt * windows;
    b.Nl_time += dt * Nl;
    b.Nh_time += dt * Nh;
  };
  auto count = [](BinSums& b, std::size_t block, int species) {
    ++b.crossings[species];
    b.crossings_b[species][block] += 1;
  };

  // The crossings in time order (the MD writes them so; sorting costs little and frees the caller).
  std::vector<std::size_t> order(crossings.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return crossings[a].t < crossings[b].t; });
  std::size_t next = 0;  // the first crossing not yet dealt with

  std::vector<double> Nl(K), Nh(K);  // the content as carried through an interval
  for (std::size_t s = 0; s + 1 < n; ++s) {
    const double a = c.t[s], b = c.t[s + 1];
    while (next < order.size() && crossings[order[next]].t <= a) ++next;  // before this interval
    if (b <= p.t_skip) continue;
    const double lo = std::max(a, p.t_skip);  // the analysed part of the interval
    const std::size_t block = block_of(lo);
    for (std::size_t k = 0; k < K; ++k) {  // the sample's temperature, binned by the sample's content
      const double T = c.T[s][k];
      if (std::isnan(T)) continue;
      BinSums& t_bin = bin(c.Nl[s][k], c.Nh[s][k]);
      t_bin.T_weight_b[block] += b - lo;
      t_bin.T_weighted_b[block] += (b - lo) * T;
      ++t_bin.T_samples;
    }
    Nl = c.Nl[s];
    Nh = c.Nh[s];
    const bool follow = p.content == ContentBetweenSamples::UpdatedByCrossings;
    double piece_start = lo;
    for (; next < order.size() && crossings[order[next]].t <= b; ++next) {
      const WindowCrossing& x = crossings[order[next]];
      const auto from = static_cast<std::size_t>(x.from), to = static_cast<std::size_t>(x.to);
      if (follow && x.t > piece_start) {  // the content changes here: close the piece
        for (std::size_t k = 0; k < K; ++k)
          expose(bin(Nl[k], Nh[k]), block, x.t - piece_start, Nl[k], Nh[k], p.windows[k]);
        piece_start = x.t;
      }
      if (x.t > p.t_skip) count(bin(Nl[from], Nh[from]), block, x.species);
      if (follow) {
        auto& N = x.species == 0 ? Nl : Nh;
        N[from] -= 1;
        N[to] += 1;
      }
    }
    for (std::size_t k = 0; k < K; ++k) expose(bin(Nl[k], Nh[k]), block, b - piece_start, Nl[k], Nh[k], p.windows[k]);
    if (follow) {
      for (std::size_t k = 0; k < K; ++k) {
        // Counts are integers in the MD; the tolerance admits a series written with rounding.
        const auto differs = [](double u, double v) { return std::abs(u - v) > 1e-9 * (1 + std::abs(v)); };
        if (differs(Nl[k], c.Nl[s + 1][k]) || differs(Nh[k], c.Nh[s + 1][k])) {
          bad("crossings",
              fmt::format("from t = {} to {} they take compartment {} from (N_l, N_h) = ({}, {}) to "
                          "({}, {}), but the sample says ({}, {})",
                          a, b, k + 1, c.Nl[s][k], c.Nh[s][k], Nl[k], Nh[k], c.Nl[s + 1][k], c.Nh[s + 1][k]));
        }
      }
    }
  }

  std::vector<FluxBin> rows;
  for (const auto& [key, sums] : bins) {
    if (!(sums.exposure > p.min_exposure)) continue;
    FluxBin r;
    binning.set_edges(key, r);
    r.exposure = sums.exposure;
    r.window_exposure = sums.window_exposure;
    r.Nl_mean = sums.Nl_time / sums.exposure;
    r.Nh_mean = sums.Nh_time / sums.exposure;
    r.crossings = sums.crossings;
    for (int i = 0; i < 2; ++i) {
      const Ratio f = block_ratio(sums.crossings_b[i], sums.window_exposure_b);
      r.flux[i] = f.value;
      r.flux_err_poisson[i] = std::sqrt(static_cast<double>(sums.crossings[i])) / sums.window_exposure;
      r.flux_err_block[i] = f.block_err;
      r.blocks_seen = f.blocks_seen;
    }
    const Ratio T = block_ratio(sums.T_weighted_b, sums.T_weight_b);
    r.T_mean = T.value;
    r.T_err = T.block_err;
    r.T_weight = std::accumulate(sums.T_weight_b.begin(), sums.T_weight_b.end(), 0.0);
    r.T_samples = sums.T_samples;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

std::vector<int> windows_per_compartment(int K, bool cyclic) {
  if (K < 2) bad("K", fmt::format("{} compartments (at least 2)", K));
  std::vector<int> w(static_cast<std::size_t>(K), 2);
  if (!cyclic) w.front() = w.back() = 1;
  return w;
}

std::vector<FluxBin> measure_flux_by_content(const CountSeries& counts, const std::vector<WindowCrossing>& crossings,
                                             const WindowFluxParams& p) {
  if (!(p.dNl > 0) || !std::isfinite(p.dNl)) bad("dNl", fmt::format("bin width {} (must be > 0)", p.dNl));
  if (!(p.dNh > 0) || !std::isfinite(p.dNh)) bad("dNh", fmt::format("bin width {} (must be > 0)", p.dNh));
  Binning binning;
  binning.dNl = p.dNl;
  binning.dNh = p.dNh;
  return measure(counts, crossings, p, binning);
}

std::vector<FluxBin> measure_flux_by_total(const CountSeries& counts, const std::vector<WindowCrossing>& crossings,
                                           const WindowFluxParams& p) {
  if (!(p.dN > 0) || !std::isfinite(p.dN)) bad("dN", fmt::format("bin width {} (must be > 0)", p.dN));
  Binning binning;
  binning.by_total = true;
  binning.dN = p.dN;
  return measure(counts, crossings, p, binning);
}

}  // namespace granclock::analysis
