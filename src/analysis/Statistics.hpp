#pragma once
// Small, self-contained statistics for the analysis layer (no I/O, no dependencies beyond <cmath>):
// the quantiles needed to put confidence intervals on proportions and lifetimes, and the two
// tests the analysis asks of switch statistics (do two conditions give different dwell times;
// does the dwell time drift over a run). Written here rather than pulled from a library so the
// numbers in summaries are reproducible from this file alone.
//
// Invalid arguments (outside the documented domain, NaN) throw std::invalid_argument.
#include <limits>
#include <vector>

namespace granclock::analysis {

struct Interval {
  double lo = 0, hi = 0;
};

// ---- Quantiles and distributions -------------------------------------------------------------

// Inverse of the standard normal CDF. p in [0, 1] (0 -> -inf, 1 -> +inf). Acklam's rational
// approximation (relative error ~1e-9) polished by one Halley step against std::erfc, which
// brings it to ~1e-15: the intervals below should not inherit a 1e-9 error from their z.
[[nodiscard]] double normal_quantile(double p);

// Regularized lower incomplete gamma function P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0.
// Power series for x < a + 1, where it converges fast; otherwise a continued fraction for Q = 1 - P
// (modified Lentz), which converges fast there. The chi-square CDF is P(dof/2, x/2).
[[nodiscard]] double regularized_gamma_p(double a, double x);

// CDF of the chi-square distribution with dof > 0 degrees of freedom (need not be an integer); 0 for x <= 0.
[[nodiscard]] double chi_square_cdf(double x, double dof);

// The p-quantile of the chi-square distribution: chi_square_cdf(x, dof) == p, to ~1e-12 relative in x.
// p in [0, 1] (0 -> 0, 1 -> +inf). There is no closed form; the CDF is bracketed and inverted by
// Newton's method, falling back to bisection whenever a Newton step would leave the bracket.
[[nodiscard]] double chi_square_quantile(double p, double dof);

// ---- Binomial proportion ---------------------------------------------------------------------

// Two-sided Wilson score interval for a proportion successes / trials at confidence `level` in (0, 1).
// Chosen over the Wald interval because it stays inside [0, 1], is not degenerate at 0/n or n/n
// and its coverage is close to nominal even for small trials. trials == 0 -> {0, 1} (nothing known).
// 0 <= successes <= trials is required.
[[nodiscard]] Interval wilson_interval(int successes, int trials, double level = 0.95);

// ---- Exponential lifetimes -------------------------------------------------------------------

// Mean lifetime of an exponential distribution estimated from complete durations (the end was
// observed) and right-censored ones (observation stopped first, e.g. the run ended): ignoring the
// censored ones would bias the mean low.
struct LifetimeEstimate {
  double mean = std::numeric_limits<double>::quiet_NaN();  // MLE: exposure / completed; NaN when completed == 0
  // Two-sided at `level`. When completed == 0: lo = one-sided lower bound 2T / chi2_{level}(2), hi = +inf.
  Interval ci;
  int completed = 0, censored = 0;
  double exposure = 0;  // T: sum of all durations (complete + censored)
};

// Durations must be finite and >= 0 (std::invalid_argument otherwise); level in (0, 1).
// With d >= 1 completed the interval is [2T / chi2_{(1+level)/2}(2d+2), 2T / chi2_{(1-level)/2}(2d)]
// (see Statistics.cpp for why these degrees of freedom).
[[nodiscard]] LifetimeEstimate exponential_lifetime(const std::vector<double>& complete,
                                                    const std::vector<double>& censored, double level = 0.95);

// ---- Two-sample comparison of survival times -------------------------------------------------

// Right-censored durations: event[i] is true when the end of time[i] was observed, false when it was censored.
struct SurvivalSample {
  std::vector<double> time;
  std::vector<bool> event;
};

struct LogRankResult {
  double chi2 = 0;                      // (O1 - E1)^2 / V, chi-square with 1 dof under the null
  double p_value = 1;                   // upper tail of chi2
  double observed1 = 0, expected1 = 0;  // events in sample a, and their expectation under the null
  int n1 = 0, n2 = 0;                   // sample sizes
};

// Log-rank test of "a and b have the same survival function". Nonparametric, so it needs no
// exponential assumption, and uses censored durations for as long as they were at risk. Ties are
// handled with the hypergeometric variance; a duration censored at an event time counts as at risk
// at that time. No events at all: chi2 = 0, p = 1. time and event of different sizes, or a
// non-finite time: std::invalid_argument.
[[nodiscard]] LogRankResult log_rank_test(const SurvivalSample& a, const SurvivalSample& b);

// ---- Distributions ------------------------------------------------------------------------

struct KsResult {
  double D = 0;        // the largest distance between the two empirical distribution functions
  double p_value = 1;  // two-sided, from Kolmogorov's limit law with Stephens' finite-size correction
  int n = 0, m = 0;
};
// Two-sample Kolmogorov-Smirnov test (e.g. the MD's dwell times against a model's). Ties within and
// across the samples are handled (the distance is taken after every distinct value). p = 1 when a
// sample is empty.
[[nodiscard]] KsResult ks_two_sample(std::vector<double> a, std::vector<double> b);
// Q(lambda) = 2 sum_k (-1)^(k-1) exp(-2 k^2 lambda^2), the Kolmogorov distribution's upper tail.
[[nodiscard]] double kolmogorov_tail(double lambda);

// ---- Trend -----------------------------------------------------------------------------------

struct TrendTest {
  double S = 0;            // Mann-Kendall statistic: sum over i < j of sign(x[j] - x[i])
  double variance = 0;     // Var(S) under the null, corrected for ties in x
  double z = 0;            // (S -+ 1) / sqrt(variance), continuity corrected; 0 when S == 0
  double p_value = 1;      // two-sided, from the normal approximation
  double kendall_tau = 0;  // tau-b between x and its index (equals S / (n(n-1)/2) without ties)
  int n = 0;
};

// Mann-Kendall test of a monotone trend of x against its index (e.g. dwell time against switch
// index): rank based, so it needs no distributional assumption and is insensitive to outliers.
// n < 3 (or all values equal) -> z = 0, p = 1. NaN in x: std::invalid_argument. O(n^2).
[[nodiscard]] TrendTest mann_kendall(const std::vector<double>& x);

}  // namespace granclock::analysis
