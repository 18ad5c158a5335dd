#pragma once
// Noise-induced hopping between the flux model's two cycles (docs/MODEL.md §5.10): over a list of
// noise amplitudes K and several seeds per K, the reversal fraction of the cluster's steps and the
// time the cluster keeps one direction (1-2-3 or 3-2-1) before it hops to the other.
//
// A hop is a step whose direction differs from the previous step's. The residence on a cycle is the
// time between successive hops; the first and the last residence of a run are censored (the run
// does not see their start or their end), so the mean residence is the exponential maximum-likelihood
// estimate with censoring (analysis/Statistics). Memoryless hopping means exponential residences:
// checked by a chi-square test against the fitted exponential in equal-probability bins.
#include <vector>

#include "analysis/Clustering.hpp"
#include "analysis/Statistics.hpp"
#include "core/Config.hpp"

namespace granclock::flux {

struct CycleResidences {
  std::vector<double> complete, censored;
  std::vector<double> dwells;  // times between successive switches (the gas' series), as the MD's
  int switches = 0, step_pairs = 0, reversals = 0;
};

// From one series' switches over the analysed span [t_first, t_last].
[[nodiscard]] CycleResidences cycle_residences(const analysis::SeriesClustering& s, double t_first, double t_last);

// Chi-square goodness of fit of complete durations to an exponential of the given mean, in k equal-
// probability bins (k from the sample size, 3 to 8; dof = k - 2 for the fitted mean). NaN p-value
// when fewer than 30 durations.
struct ExponentialFit {
  double chi2 = 0, p_value = std::numeric_limits<double>::quiet_NaN();
  int bins = 0, n = 0;
};
[[nodiscard]] ExponentialFit exponential_fit(const std::vector<double>& durations, double mean);

struct HoppingPoint {
  double K = 0;
  int seeds = 0;
  CycleResidences pooled;
  double reversal_fraction = std::numeric_limits<double>::quiet_NaN();
  analysis::Interval reversal_ci;  // Wilson, 95 %
  analysis::LifetimeEstimate residence;
  ExponentialFit exponential;
};

// Runs the noisy model of cfg (flux.noise_K set to each K, run.seed + s for s < seeds) on `threads`
// threads; each run is analysed with `clustering` (the gas' series). Deterministic for given inputs.
[[nodiscard]] std::vector<HoppingPoint> hopping_map(const Config& cfg, const std::vector<double>& Ks, int seeds,
                                                    const analysis::ClusteringParams& clustering, int threads);

}  // namespace granclock::flux
