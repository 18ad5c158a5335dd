#include "flux/Hopping.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "flux/FluxRun.hpp"

namespace granclock::flux {

CycleResidences cycle_residences(const analysis::SeriesClustering& s, double t_first, double t_last) {
  CycleResidences r;
  r.switches = s.switches;
  r.dwells = s.dwell_times;
  std::vector<double> hops;
  for (std::size_t i = 1; i < s.steps.size(); ++i) {
    ++r.step_pairs;
    if (s.steps[i] != s.steps[i - 1]) {
      ++r.reversals;
      hops.push_back(s.switch_list[i].t);
    }
  }
  if (s.steps.empty()) return r;  // no direction was ever taken: no residence on a cycle
  if (hops.empty()) {
    r.censored.push_back(t_last - t_first);
    return r;
  }
  r.censored.push_back(hops.front() - t_first);
  for (std::size_t j = 1; j < hops.size(); ++j) r.complete.push_back(hops[j] - hops[j - 1]);
  r.censored.push_back(t_last - hops.back());
  return r;
}

ExponentialFit exponential_fit(const std::vector<double>& durations, double mean) {
  ExponentialFit f;
  f.n = static_cast<int>(durations.size());
  if (f.n < 30 || !(mean > 0)) return f;
  f.bins = std::clamp(f.n / 10, 3, 8);
  // Bin j holds durations between the exponential's quantiles j/k and (j+1)/k.
  std::vector<int> observed(f.bins, 0);
  for (double d : durations) {
    const double u = -std::expm1(-d / mean);  // the fitted CDF
    ++observed[std::min(f.bins - 1, static_cast<int>(u * f.bins))];
  }
  const double expected = static_cast<double>(f.n) / f.bins;
  for (int o : observed) f.chi2 += (o - expected) * (o - expected) / expected;
  f.p_value = 1 - analysis::chi_square_cdf(f.chi2, f.bins - 2);
  return f;
}

std::vector<HoppingPoint> hopping_map(const Config& cfg, const std::vector<double>& Ks, int seeds,
                                      const analysis::ClusteringParams& clustering, int threads) {
  const std::size_t runs = Ks.size() * static_cast<std::size_t>(seeds);
  std::vector<CycleResidences> per_run(runs);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < runs;) {
      Config c = cfg;
      c.flux.noise_K = Ks[i / seeds];
      c.run.seed = cfg.run.seed + i % seeds;
      const auto s = analysis::analyse_clustering(run_flux_model(c).counts, clustering);
      per_run[i] = cycle_residences(s, s.t_first, s.t_last);
    }
  };
  std::vector<std::jthread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(work);
  pool.clear();  // joins
  std::vector<HoppingPoint> out;
  for (std::size_t k = 0; k < Ks.size(); ++k) {
    HoppingPoint p;
    p.K = Ks[k];
    p.seeds = seeds;
    for (int s = 0; s < seeds; ++s) {
      const auto& r = per_run[k * seeds + s];
      p.pooled.switches += r.switches;
      p.pooled.step_pairs += r.step_pairs;
      p.pooled.reversals += r.reversals;
      p.pooled.complete.insert(p.pooled.complete.end(), r.complete.begin(), r.complete.end());
      p.pooled.censored.insert(p.pooled.censored.end(), r.censored.begin(), r.censored.end());
      p.pooled.dwells.insert(p.pooled.dwells.end(), r.dwells.begin(), r.dwells.end());
    }
    if (p.pooled.step_pairs > 0) {
      p.reversal_fraction = static_cast<double>(p.pooled.reversals) / p.pooled.step_pairs;
      p.reversal_ci = analysis::wilson_interval(p.pooled.reversals, p.pooled.step_pairs);
    }
    p.residence = analysis::exponential_lifetime(p.pooled.complete, p.pooled.censored);
    p.exponential = exponential_fit(p.pooled.complete, p.residence.mean);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace granclock::flux
