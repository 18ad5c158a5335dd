// analysis/Statistics: quantiles against reference values (computed with mpmath at 40 digits unless
// a closed form is given), hand-worked examples, and Monte Carlo checks of coverage and rejection
// rates with fixed seeds. Every Monte Carlo bound is stated in units of its binomial standard error
// sigma = sqrt(q (1 - q) / trials), computed here, and allows 3 sigma.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/Statistics.hpp"

using namespace granclock::analysis;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double binomial_sigma(double q, int trials) {
  return std::sqrt(q * (1 - q) / trials);
}

double rel_err(double got, double want) {
  return std::fabs(got - want) / std::fabs(want);
}

// Standard normal CDF, independent of the code under test.
double phi(double x) {
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

}  // namespace

// ---- normal_quantile -------------------------------------------------------------------------

TEST(Statistics, NormalQuantileKnownValues) {
  EXPECT_LT(rel_err(normal_quantile(0.975), 1.959963984540054), 2e-15);
  EXPECT_LT(rel_err(normal_quantile(0.025), -1.959963984540054), 2e-15);
  EXPECT_EQ(normal_quantile(0.5), 0.0);
  EXPECT_LT(rel_err(normal_quantile(1e-10), -6.361340902404056), 1e-14);
  // The double nearest 1 - 1e-10 is 1 - 1.000000082740371e-10, hence not quite -q(1e-10).
  EXPECT_LT(rel_err(normal_quantile(1 - 1e-10), 6.361340889697422), 1e-14);
  EXPECT_EQ(normal_quantile(0.0), -kInf);
  EXPECT_EQ(normal_quantile(1.0), kInf);
  EXPECT_THROW((void)normal_quantile(-0.1), std::invalid_argument);
  EXPECT_THROW((void)normal_quantile(1.5), std::invalid_argument);
  EXPECT_THROW((void)normal_quantile(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

// Phi(normal_quantile(p)) == p in relative terms, over the central region, both tails and down to
// 1e-300 (where Acklam's approximation alone is only good to ~1e-9, so the Halley step is what is tested).
// Rounding x alone moves Phi by ~x^2 * 1e-16 relative (x ~ 37 at 1e-300), hence 1e-12.
TEST(Statistics, NormalQuantileRoundTripsThroughErfc) {
  std::vector<double> ps;
  for (int k = 0; 1e-300 * std::pow(7.3, k) < 0.4; ++k) ps.push_back(1e-300 * std::pow(7.3, k));
  for (int k = 0; 0.01 + 0.0137 * k < 1; ++k) ps.push_back(0.01 + 0.0137 * k);
  for (const double p : ps) {
    const double x = normal_quantile(p);
    EXPECT_LT(rel_err(phi(x), p), 1e-12) << "p = " << p;
    // Upper half: q = 1 - p >= 0.5, whose upper tail 1 - q is exact in double (it differs from p once p
    // is below ~1e-16, and is 0 for p below 1e-17, which is then skipped).
    const double q = 1 - p;
    if (p <= 0.5 && q < 1) {
      EXPECT_LT(rel_err(0.5 * std::erfc(normal_quantile(q) / std::numbers::sqrt2), 1 - q), 1e-12) << "q = 1 - " << p;
    }
  }
  EXPECT_EQ(normal_quantile(0.25), -normal_quantile(0.75));  // 1 - 0.75 is exact; 1 - 0.7 would not be
}

// ---- regularized_gamma_p / chi-square --------------------------------------------------------

TEST(Statistics, RegularizedGammaPKnownValues) {
  // Series branch (x < a + 1) and continued-fraction branch (x >= a + 1).
  EXPECT_LT(rel_err(regularized_gamma_p(3, 2), 0.3233235838169365), 1e-14);
  EXPECT_LT(rel_err(regularized_gamma_p(0.5, 0.1), 0.3452791539814230), 1e-14);
  EXPECT_LT(rel_err(regularized_gamma_p(10, 15), 0.9301463393005902), 1e-14);
  EXPECT_NEAR(regularized_gamma_p(2.5, 30), 0.9999999999878454, 1e-15);
  EXPECT_LT(rel_err(regularized_gamma_p(1000, 1010), 0.6276789447369947), 1e-11);
  // Closed forms across the branch switch: P(1, x) = 1 - e^-x, P(1/2, x) = erf(sqrt x).
  for (int k = 0; 0.01 * std::pow(1.37, k) < 60; ++k) {
    const double x = 0.01 * std::pow(1.37, k);
    EXPECT_NEAR(regularized_gamma_p(1, x), -std::expm1(-x), 1e-15) << x;
    EXPECT_NEAR(regularized_gamma_p(0.5, x), std::erf(std::sqrt(x)), 1e-15) << x;
  }
  EXPECT_EQ(regularized_gamma_p(4, 0), 0.0);
  EXPECT_EQ(regularized_gamma_p(4, kInf), 1.0);
  EXPECT_THROW((void)regularized_gamma_p(0, 1), std::invalid_argument);
  EXPECT_THROW((void)regularized_gamma_p(1, -1), std::invalid_argument);
}

TEST(Statistics, ChiSquareCdfKnownValues) {
  // dof 2 is the exponential with mean 2: F(x) = 1 - e^{-x/2}.
  EXPECT_NEAR(chi_square_cdf(3, 2), -std::expm1(-1.5), 1e-15);
  EXPECT_NEAR(chi_square_cdf(3.841458820694124, 1), 0.95, 1e-14);
  EXPECT_EQ(chi_square_cdf(-1, 3), 0.0);
  EXPECT_EQ(chi_square_cdf(0, 3), 0.0);
  EXPECT_THROW((void)chi_square_cdf(1, 0), std::invalid_argument);
  EXPECT_THROW((void)chi_square_cdf(1, -2), std::invalid_argument);
}

TEST(Statistics, ChiSquareQuantileTabulatedValues) {
  // References: mpmath bisection on the regularized incomplete gamma at 40 digits, for p as the double
  // it is stored as (this matters in the upper tail: for the decimal 0.999999 the dof-3 quantile is
  // 30.66484970621360, 2e-12 relative away).
  // (The often-quoted 241.0579773 for chi2_{0.975}(200) is off in the 7th digit: its CDF is 0.9750002.)
  struct Case {
    double p, dof, want;
  };
  const Case cases[] = {
      {0.975, 2, 7.377758908227871},    {0.025, 2, 0.05063561596857975},  {0.95, 1, 3.841458820694124},
      {0.025, 20, 9.590777392264867},   {0.975, 200, 241.0578955063109},  {0.975, 8, 17.53454613948465},
      {0.025, 6, 1.237344245791203},    {0.5, 2000, 1999.333372853930},   {0.001, 2000, 1810.241581869953},
      {1e-8, 1, 1.570796326794897e-16}, {0.999999, 3, 30.66484970615427},
  };
  for (const Case& c : cases)
    EXPECT_LT(rel_err(chi_square_quantile(c.p, c.dof), c.want), 1e-12) << "p = " << c.p << ", dof = " << c.dof;
  // dof 2 in closed form: x = -2 log(1 - p).
  EXPECT_LT(rel_err(chi_square_quantile(0.3, 2), -2 * std::log1p(-0.3)), 1e-13);
  EXPECT_EQ(chi_square_quantile(0, 5), 0.0);
  EXPECT_EQ(chi_square_quantile(1, 5), kInf);
  EXPECT_THROW((void)chi_square_quantile(1.1, 5), std::invalid_argument);
  EXPECT_THROW((void)chi_square_quantile(0.5, 0), std::invalid_argument);
}

// cdf(quantile(p)) == p for every integer dof 1..2000 and a few non-integer ones, from the far lower
// tail to the upper one. The tolerance is relative to the nearer tail (min(p, 1-p)), so the upper
// tail is held to the same standard as the lower.
TEST(Statistics, ChiSquareQuantileRoundTripsThroughCdf) {
  const double ps[] = {1e-10, 1e-3, 0.025, 0.3, 0.5, 0.8, 0.975, 0.9999};
  std::vector<double> dofs;
  dofs.reserve(2004);
  for (int k = 1; k <= 2000; ++k) dofs.push_back(k);
  for (const double k : {0.3, 1.5, 7.25, 333.3}) dofs.push_back(k);
  for (const double k : dofs) {
    for (const double p : ps) {
      const double x = chi_square_quantile(p, k);
      ASSERT_TRUE(std::isfinite(x) && x > 0) << "p = " << p << ", dof = " << k;
      ASSERT_LE(std::fabs(chi_square_cdf(x, k) - p), 1e-11 * std::min(p, 1 - p)) << "p = " << p << ", dof = " << k;
    }
  }
}

// ---- wilson_interval -------------------------------------------------------------------------

TEST(Statistics, WilsonHandComputedCase) {
  // 7 of 10 at 95 %: z = 1.959964, z^2/n = 0.3841459, centre = (0.7 + 0.1920729) / 1.3841459 = 0.6444934,
  // half = z / 1.3841459 * sqrt(0.7 * 0.3 / 10 + 3.841459 / 400) = 0.2477153 -> [0.3967781, 0.8922087].
  const Interval ci = wilson_interval(7, 10);
  EXPECT_NEAR(ci.lo, 0.3967781474611453, 1e-13);
  EXPECT_NEAR(ci.hi, 0.8922087325936990, 1e-13);
  // Lower level, narrower interval; mirrored count, mirrored interval.
  const Interval ci90 = wilson_interval(7, 10, 0.90);
  EXPECT_GT(ci90.lo, ci.lo);
  EXPECT_LT(ci90.hi, ci.hi);
  const Interval mirror = wilson_interval(3, 10);
  EXPECT_NEAR(mirror.lo, 1 - ci.hi, 1e-15);
  EXPECT_NEAR(mirror.hi, 1 - ci.lo, 1e-15);
}

TEST(Statistics, WilsonEdgeCases) {
  // 0/n: the lower end is exactly 0 and the upper one z^2 / (n + z^2) (the two roots of the quadratic).
  const double z2 = 1.959963984540054 * 1.959963984540054;
  const Interval none = wilson_interval(0, 20);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, z2 / (20 + z2), 1e-15);
  const Interval all = wilson_interval(20, 20);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 20 / (20 + z2), 1e-15);
  const Interval nothing = wilson_interval(0, 0);
  EXPECT_EQ(nothing.lo, 0.0);
  EXPECT_EQ(nothing.hi, 1.0);
  // Large n, interior: never outside [0, 1] and never degenerate.
  const Interval one = wilson_interval(1, 1000000);
  EXPECT_GT(one.lo, 0.0);
  EXPECT_LT(one.lo, 1e-6);
  EXPECT_GT(one.hi, 1e-6);
  EXPECT_THROW((void)wilson_interval(11, 10), std::invalid_argument);
  EXPECT_THROW((void)wilson_interval(-1, 10), std::invalid_argument);
  EXPECT_THROW((void)wilson_interval(1, -1), std::invalid_argument);
  EXPECT_THROW((void)wilson_interval(1, 10, 1.0), std::invalid_argument);
  EXPECT_THROW((void)wilson_interval(1, 10, 0.0), std::invalid_argument);
}

// Coverage by simulation. Wilson's coverage is not exactly 95 %: it oscillates with n and p (Brown, Cai
// & DasGupta, Statist. Sci. 16 (2001) 101). For the cases below its exact coverage (binomial sum, computed
// separately) is 0.9785, 0.9752, 0.9567, 0.9659, 0.9440 and 0.9283, so the bound is |coverage - 0.95| <=
// 0.03 + 3 sigma, with sigma = sqrt(0.95 * 0.05 / 20000) = 0.0015 the Monte Carlo error. A wrong z (e.g.
// the 90 % one) or the Wald interval at small n fall outside.
TEST(Statistics, WilsonCoverageMonteCarlo) {
  struct Case {
    int n;
    double p;
  };
  const Case cases[] = {{10, 0.5}, {20, 0.3}, {50, 0.7}, {100, 0.05}, {200, 0.5}, {40, 0.2}};
  constexpr int kTrials = 20000;
  const double sigma = binomial_sigma(0.95, kTrials);
  std::mt19937_64 rng(20240611);
  for (const Case& c : cases) {
    std::binomial_distribution<int> draw(c.n, c.p);
    int covered = 0;
    for (int t = 0; t < kTrials; ++t) {
      const Interval ci = wilson_interval(draw(rng), c.n);
      covered += ci.lo <= c.p && c.p <= ci.hi;
    }
    const double coverage = static_cast<double>(covered) / kTrials;
    EXPECT_LE(std::fabs(coverage - 0.95), 0.03 + 3 * sigma) << "n = " << c.n << ", p = " << c.p;
  }
}

// ---- exponential_lifetime --------------------------------------------------------------------

TEST(Statistics, ExponentialLifetimeHandCase) {
  // T = 1 + 2 + 3 + 4 = 10, d = 3: mean 10/3; 95 % interval [20 / chi2_{0.975}(8), 20 / chi2_{0.025}(6)]
  // = [20 / 17.53454613948465, 20 / 1.237344245791203] = [1.140605513305166, 16.16365055079015].
  const LifetimeEstimate e = exponential_lifetime({1, 2, 3}, {4});
  EXPECT_DOUBLE_EQ(e.mean, 10.0 / 3.0);
  EXPECT_EQ(e.completed, 3);
  EXPECT_EQ(e.censored, 1);
  EXPECT_DOUBLE_EQ(e.exposure, 10.0);
  EXPECT_LT(rel_err(e.ci.lo, 1.140605513305166), 1e-12);
  EXPECT_LT(rel_err(e.ci.hi, 16.16365055079015), 1e-12);
  // A higher level widens it on both sides.
  const LifetimeEstimate e99 = exponential_lifetime({1, 2, 3}, {4}, 0.99);
  EXPECT_LT(e99.ci.lo, e.ci.lo);
  EXPECT_GT(e99.ci.hi, e.ci.hi);
}

TEST(Statistics, ExponentialLifetimeNothingCompleted) {
  // Exposure 10 without an end: mean >= 20 / chi2_{0.95}(2) = 20 / (-2 ln 0.05) = 3.338082006953341.
  const LifetimeEstimate e = exponential_lifetime({}, {4, 6});
  EXPECT_TRUE(std::isnan(e.mean));
  EXPECT_EQ(e.completed, 0);
  EXPECT_EQ(e.censored, 2);
  EXPECT_DOUBLE_EQ(e.exposure, 10.0);
  EXPECT_LT(rel_err(e.ci.lo, 20 / (-2 * std::log(0.05))), 1e-13);
  EXPECT_EQ(e.ci.hi, kInf);
  const LifetimeEstimate empty = exponential_lifetime({}, {});
  EXPECT_TRUE(std::isnan(empty.mean));
  EXPECT_EQ(empty.ci.lo, 0.0);
  EXPECT_EQ(empty.ci.hi, kInf);
}

TEST(Statistics, ExponentialLifetimeRejectsBadDurations) {
  EXPECT_THROW((void)exponential_lifetime({1, -2}, {}), std::invalid_argument);
  EXPECT_THROW((void)exponential_lifetime({1}, {std::numeric_limits<double>::quiet_NaN()}), std::invalid_argument);
  EXPECT_THROW((void)exponential_lifetime({kInf}, {}), std::invalid_argument);
  EXPECT_THROW((void)exponential_lifetime({1}, {2}, 1.5), std::invalid_argument);
  try {
    (void)exponential_lifetime({1, -2.5}, {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("-2.5"), std::string::npos) << ex.what();
  }
}

namespace {

// n units with exponential lifetimes of mean `mean`, each observed until an independent
// Uniform(0, horizon) censoring time (random right-censoring, as when runs stop at different times).
struct Durations {
  std::vector<double> complete, censored;
};
Durations censored_exponential(std::mt19937_64& rng, int n, double mean, double horizon) {
  std::exponential_distribution<double> life(1 / mean);
  std::uniform_real_distribution<double> stop(0, horizon);
  Durations d;
  for (int i = 0; i < n; ++i) {
    const double t = life(rng), c = stop(rng);
    (t <= c ? d.complete : d.censored).push_back(std::min(t, c));
  }
  return d;
}

}  // namespace

// The chi-square interval is exact only for type-II censoring; with random censoring it is conservative,
// so only coverage >= 0.95 - 3 sigma is required (sigma = sqrt(0.95 * 0.05 / 4000) = 0.0034). It must not
// be grossly conservative either (<= 0.99, which a wrong level or swapped dof would exceed).
TEST(Statistics, ExponentialLifetimeCoverageMonteCarlo) {
  constexpr int kTrials = 4000;
  constexpr double kMean = 2.0;
  const double sigma = binomial_sigma(0.95, kTrials);
  std::mt19937_64 rng(7);
  for (const int n : {3, 15, 60}) {
    int covered = 0;
    for (int t = 0; t < kTrials; ++t) {
      const Durations d = censored_exponential(rng, n, kMean, 6.0);
      const LifetimeEstimate e = exponential_lifetime(d.complete, d.censored);
      covered += e.ci.lo <= kMean && kMean <= e.ci.hi;
    }
    const double coverage = static_cast<double>(covered) / kTrials;
    EXPECT_GE(coverage, 0.95 - 3 * sigma) << "n = " << n;
    EXPECT_LE(coverage, 0.99) << "n = " << n;
  }
}

// Large sample: the MLE's standard error is mean / sqrt(d); it must lie within 3 of those of the truth.
TEST(Statistics, ExponentialLifetimeMleIsUnbiasedForLargeSample) {
  constexpr double kMean = 2.0;
  std::mt19937_64 rng(11);
  const Durations d = censored_exponential(rng, 200000, kMean, 6.0);
  const LifetimeEstimate e = exponential_lifetime(d.complete, d.censored);
  ASSERT_GT(e.completed, 100000);
  const double se = kMean / std::sqrt(e.completed);
  EXPECT_LE(std::fabs(e.mean - kMean), 3 * se) << "mean " << e.mean << ", se " << se;
  EXPECT_LT(e.ci.lo, e.mean);
  EXPECT_GT(e.ci.hi, e.mean);
  // Ignoring the censored durations would be far off (this is what the estimator is for).
  double complete_sum = 0;
  for (const double t : d.complete) complete_sum += t;
  EXPECT_GT(std::fabs(complete_sum / e.completed - kMean), 30 * se);
}

// ---- log_rank_test ---------------------------------------------------------------------------

// Worked by hand (+ censored). a: 1, 2, 2, 4+, 5    b: 2, 3, 3+, 6, 7+
// At each event time t, with n1/n2 at risk (time >= t) and d1/d2 events:
//   t  n1 n2 n  d1 d2 d   E1 = d n1 / n   V = d n1 n2 (n - d) / (n^2 (n - 1))
//   1   5  5 10  1  0 1   1/2             1*5*5*9 / (100*9) = 1/4
//   2   4  5  9  2  1 3   4/3             3*4*5*6 / (81*8)  = 5/9
//   3   2  4  6  0  1 1   1/3             1*2*4*5 / (36*5)  = 2/9   (3+ is still at risk at 3)
//   5   1  2  3  1  0 1   1/3             1*1*2*2 / (9*2)   = 2/9   (4+ left before 5)
//   6   0  2  2  0  1 1   0               0
// O1 = 4, E1 = 1/2 + 4/3 + 1/3 + 1/3 = 5/2, V = 1/4 + 5/9 + 2/9 + 2/9 = 5/4,
// chi2 = (4 - 5/2)^2 / (5/4) = (9/4) / (5/4) = 9/5 = 1.8, p = P(chi2_1 > 1.8) = erfc(sqrt(0.9)) = 0.1797125.
TEST(Statistics, LogRankHandWorkedExampleWithTies) {
  const SurvivalSample a{{1, 2, 2, 4, 5}, {true, true, true, false, true}};
  const SurvivalSample b{{2, 3, 3, 6, 7}, {true, true, false, true, false}};
  const LogRankResult r = log_rank_test(a, b);
  EXPECT_NEAR(r.chi2, 1.8, 1e-9);
  EXPECT_NEAR(r.p_value, 0.1797124948789998, 1e-12);
  EXPECT_NEAR(r.observed1, 4.0, 1e-12);
  EXPECT_NEAR(r.expected1, 2.5, 1e-12);
  EXPECT_EQ(r.n1, 5);
  EXPECT_EQ(r.n2, 5);
  // Swapping the samples flips O1 - E1 but not the statistic; input order does not matter.
  const LogRankResult swapped = log_rank_test(b, a);
  EXPECT_NEAR(swapped.chi2, 1.8, 1e-9);
  EXPECT_NEAR(swapped.observed1 - swapped.expected1, -1.5, 1e-12);
  const SurvivalSample a_shuffled{{5, 4, 2, 1, 2}, {true, false, true, true, true}};
  EXPECT_NEAR(log_rank_test(a_shuffled, b).chi2, 1.8, 1e-9);
}

TEST(Statistics, LogRankIdenticalSamplesAndDegenerateCases) {
  const SurvivalSample s{{0.5, 1.0, 1.0, 2.0, 3.5, 4.0}, {true, false, true, true, false, true}};
  const LogRankResult same = log_rank_test(s, s);
  EXPECT_NEAR(same.chi2, 0.0, 1e-12);
  EXPECT_NEAR(same.p_value, 1.0, 1e-12);
  // No events at all.
  const SurvivalSample c1{{1, 2}, {false, false}}, c2{{3}, {false}};
  const LogRankResult none = log_rank_test(c1, c2);
  EXPECT_EQ(none.chi2, 0.0);
  EXPECT_EQ(none.p_value, 1.0);
  // Empty samples.
  const LogRankResult empty = log_rank_test({}, {});
  EXPECT_EQ(empty.chi2, 0.0);
  EXPECT_EQ(empty.p_value, 1.0);
  EXPECT_THROW((void)log_rank_test({{1, 2}, {true}}, s), std::invalid_argument);
  EXPECT_THROW((void)log_rank_test(s, {{1}, {true, false}}), std::invalid_argument);
  EXPECT_THROW((void)log_rank_test(s, {{std::numeric_limits<double>::quiet_NaN()}, {true}}), std::invalid_argument);
}

namespace {

// The durations of censored_exponential as survival data (the log-rank test sorts by time, so
// listing the complete ones first changes nothing).
SurvivalSample survival_sample(std::mt19937_64& rng, int n, double mean, double horizon) {
  const Durations d = censored_exponential(rng, n, mean, horizon);
  SurvivalSample s;
  s.time = d.complete;
  s.time.insert(s.time.end(), d.censored.begin(), d.censored.end());
  s.event.assign(d.complete.size(), true);
  s.event.resize(s.time.size(), false);
  return s;
}

}  // namespace

// Under the null (both samples from one censored exponential) the 5 % test rejects 5 % of the time:
// within 3 sigma = 3 sqrt(0.05 * 0.95 / 2000) = 0.0146.
TEST(Statistics, LogRankNullRejectionRate) {
  constexpr int kReps = 2000;
  std::mt19937_64 rng(3);
  int rejected = 0;
  for (int r = 0; r < kReps; ++r) {
    const SurvivalSample a = survival_sample(rng, 30, 1.0, 3.0), b = survival_sample(rng, 40, 1.0, 3.0);
    rejected += log_rank_test(a, b).p_value < 0.05;
  }
  const double rate = static_cast<double>(rejected) / kReps;
  EXPECT_LE(std::fabs(rate - 0.05), 3 * binomial_sigma(0.05, kReps)) << rate;
}

// Means 1 and 2 (hazard ratio 2), 80 per sample: about 110 events, so the expected z is about
// ln 2 * sqrt(110 / 4) = 3.6 and the power about 0.95; require a rejection rate above 0.8.
TEST(Statistics, LogRankDetectsATwofoldDifference) {
  constexpr int kReps = 500;
  std::mt19937_64 rng(5);
  int rejected = 0;
  for (int r = 0; r < kReps; ++r) {
    const SurvivalSample a = survival_sample(rng, 80, 1.0, 4.0), b = survival_sample(rng, 80, 2.0, 4.0);
    const LogRankResult res = log_rank_test(a, b);
    rejected += res.p_value < 0.05 && res.observed1 > res.expected1;  // the shorter-lived sample ends early
  }
  EXPECT_GT(static_cast<double>(rejected) / kReps, 0.8);
}

// ---- mann_kendall ----------------------------------------------------------------------------

// Strictly increasing, n = 10: all 45 pairs concordant, S = 45, Var = 10 * 9 * 25 / 18 = 125,
// z = (45 - 1) / sqrt(125) = 3.935479640399630, p = erfc(z / sqrt 2) = 8.303070332644973e-5.
TEST(Statistics, MannKendallMonotoneSeries) {
  std::vector<double> x;
  x.reserve(10);
  for (int i = 0; i < 10; ++i) x.push_back(0.5 * i * i + 1);  // monotone, not linear: only ranks count
  const TrendTest up = mann_kendall(x);
  EXPECT_EQ(up.n, 10);
  EXPECT_EQ(up.S, 45.0);
  EXPECT_DOUBLE_EQ(up.variance, 125.0);
  EXPECT_NEAR(up.z, 3.935479640399630, 1e-13);
  EXPECT_LT(rel_err(up.p_value, 8.303070332644973e-5), 1e-11);
  EXPECT_DOUBLE_EQ(up.kendall_tau, 1.0);
  const std::vector<double> rev(x.rbegin(), x.rend());
  const TrendTest down = mann_kendall(rev);
  EXPECT_EQ(down.S, -45.0);
  EXPECT_NEAR(down.z, -3.935479640399630, 1e-13);
  EXPECT_DOUBLE_EQ(down.kendall_tau, -1.0);
  EXPECT_LT(rel_err(down.p_value, up.p_value), 1e-14);
}

// x = 2 1 2 3 1 3 3 (n = 7). S by rows (later greater minus later smaller):
//   2: +3 -2 = 1;  1: +4 = 4;  2: +3 -1 = 2;  3: -1;  1: +2;  3: 0   -> S = 8.
// Ties: value 1 twice, 2 twice, 3 three times:
//   Var = [7*6*19 - (2*1*9 + 2*1*9 + 3*2*11)] / 18 = (798 - 102) / 18 = 116/3 (116/3 < 798/18: ties shrink it).
// z = (8 - 1) / sqrt(116/3) = 1.125718161579685, p = 0.2602848338696486;
// tau-b = 8 / sqrt(21 * (21 - 5)) = 8 / sqrt(336) = 0.4364357804719848.
TEST(Statistics, MannKendallTiesCorrection) {
  const TrendTest t = mann_kendall({2, 1, 2, 3, 1, 3, 3});
  EXPECT_EQ(t.S, 8.0);
  EXPECT_NEAR(t.variance, 116.0 / 3.0, 1e-12);
  EXPECT_NEAR(t.z, 1.125718161579685, 1e-13);
  EXPECT_NEAR(t.p_value, 0.2602848338696486, 1e-13);
  EXPECT_NEAR(t.kendall_tau, 0.4364357804719848, 1e-14);
}

TEST(Statistics, MannKendallSmallAndDegenerate) {
  EXPECT_EQ(mann_kendall({}).p_value, 1.0);
  const TrendTest two = mann_kendall({1, 2});
  EXPECT_EQ(two.S, 1.0);
  EXPECT_EQ(two.z, 0.0);
  EXPECT_EQ(two.p_value, 1.0);
  const TrendTest flat = mann_kendall({3, 3, 3, 3, 3});
  EXPECT_EQ(flat.S, 0.0);
  EXPECT_EQ(flat.variance, 0.0);
  EXPECT_EQ(flat.p_value, 1.0);
  EXPECT_EQ(flat.kendall_tau, 0.0);
  // S = 0 exactly: z = 0 (the continuity correction does not push it past zero).
  const TrendTest zero = mann_kendall({1, 3, 2, 2, 3, 1});
  EXPECT_EQ(zero.S, 0.0);
  EXPECT_EQ(zero.z, 0.0);
  EXPECT_EQ(zero.p_value, 1.0);
  EXPECT_THROW((void)mann_kendall({1, std::numeric_limits<double>::quiet_NaN(), 2}), std::invalid_argument);
}

// i.i.d. noise has no trend: the 5 % test rejects within 3 sigma = 0.0146 of 5 % over 2000 series of 30;
// the same noise on a clear slope is detected almost always.
TEST(Statistics, MannKendallNullRejectionRateAndPower) {
  constexpr int kReps = 2000, kN = 30;
  std::mt19937_64 rng(13);
  std::normal_distribution<double> noise(0, 1);
  int rejected = 0, detected = 0;
  for (int r = 0; r < kReps; ++r) {
    std::vector<double> x(kN), trend(kN);
    for (int i = 0; i < kN; ++i) {
      x[i] = noise(rng);
      trend[i] = x[i] + 0.1 * i;  // 3 sigma of noise over the series
    }
    rejected += mann_kendall(x).p_value < 0.05;
    detected += mann_kendall(trend).p_value < 0.05;
  }
  const double rate = static_cast<double>(rejected) / kReps;
  EXPECT_LE(std::fabs(rate - 0.05), 3 * binomial_sigma(0.05, kReps)) << rate;
  EXPECT_GT(static_cast<double>(detected) / kReps, 0.9);
}

// Kolmogorov's distribution at its classic critical values: Q = 0.10, 0.05, 0.01.
TEST(Statistics, KolmogorovTailAtItsCriticalValues) {
  EXPECT_NEAR(kolmogorov_tail(1.2238), 0.10, 2e-4);
  EXPECT_NEAR(kolmogorov_tail(1.3581), 0.05, 2e-4);
  EXPECT_NEAR(kolmogorov_tail(1.6276), 0.01, 2e-4);
  EXPECT_DOUBLE_EQ(kolmogorov_tail(0.0), 1.0);
}

TEST(Statistics, KsTwoSampleDistanceWithTies) {
  EXPECT_DOUBLE_EQ(ks_two_sample({1, 1, 2}, {1, 2, 2}).D, 1.0 / 3.0);  // after 1: 2/3 against 1/3
  const auto same = ks_two_sample({3, 1, 2}, {2, 3, 1});
  EXPECT_DOUBLE_EQ(same.D, 0.0);
  EXPECT_DOUBLE_EQ(same.p_value, 1.0);
  EXPECT_DOUBLE_EQ(ks_two_sample({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}).D, 1.0);
  EXPECT_DOUBLE_EQ(ks_two_sample({}, {1.0}).p_value, 1.0);
}

// Two samples of one distribution: the 5 % test rejects within 3 sigma of 5 % over 2000 pairs
// (the asymptotic law with Stephens' correction is slightly conservative at n = 40, m = 60);
// exponentials of means 1 and 2 are told apart most of the time (a test that never rejects: 5 %).
TEST(Statistics, KsTwoSampleNullRejectionRateAndPower) {
  constexpr int kReps = 2000;
  std::mt19937_64 rng(17);
  std::exponential_distribution<double> e1(1.0), e2(1.0 / 2.0);
  int rejected = 0, detected = 0;
  for (int r = 0; r < kReps; ++r) {
    std::vector<double> a(40), b(60), c(60);
    for (auto& x : a) x = e1(rng);
    for (auto& x : b) x = e1(rng);
    for (auto& x : c) x = e2(rng);
    rejected += ks_two_sample(a, b).p_value < 0.05;
    detected += ks_two_sample(a, c).p_value < 0.05;
  }
  const double rate = static_cast<double>(rejected) / kReps;
  EXPECT_LE(rate, 0.05 + 3 * binomial_sigma(0.05, kReps)) << rate;
  EXPECT_GE(rate, 0.02) << rate;
  const double power = static_cast<double>(detected) / kReps;
  EXPECT_GT(power, 0.7) << power;
}
