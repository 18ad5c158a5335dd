#include "analysis/Statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace granclock::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();

[[noreturn]] void invalid(const std::string& what) {
  throw std::invalid_argument("statistics: " + what);
}

std::string num(double v) {
  // std::to_string prints fixed with 6 decimals, which hides small or huge values; %.17g keeps them.
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void check_level(double level, const char* who) {
  if (!(level > 0 && level < 1)) invalid(std::string(who) + ": level must be in (0, 1), got " + num(level));
}

// Acklam's rational approximation of the normal quantile for p in (0, 0.5] (relative error < 1.2e-9),
// followed by one Halley step on Phi(x) - p, Phi(x) = erfc(-x / sqrt 2) / 2. The step converges
// cubically, so one is enough to reach double precision. Only the lower half is evaluated here: for
// p > 0.5 the caller reflects, because 1 - p is then exact and the upper tail keeps its relative accuracy.
double normal_quantile_lower(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double p_low = 0.02425;  // below: the tail form in sqrt(-2 log p); above: the central form

  double x;
  if (p < p_low) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  // Halley: with e = Phi(x) - p and u = e / phi(x), x -= u / (1 + x u / 2). Skipped in the extreme
  // tail (p below ~1e-309, subnormal) where exp(x^2 / 2) overflows; Acklam alone is used there.
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  const double u = e * std::sqrt(2 * std::numbers::pi) * std::exp(0.5 * x * x);
  if (std::isfinite(u)) x -= u / (1 + 0.5 * x * u);
  return x;
}

// log of x^a e^-x / Gamma(a): the common factor of the series and the continued fraction.
double gamma_log_prefactor(double a, double x) {
  return a * std::log(x) - x - std::lgamma(a);
}

// A cap far above what is needed: near x ~ a both the series and the continued fraction take
// O(sqrt(a)) terms (a few hundred for a = 1000), so this is reached only for absurd a.
constexpr int kMaxGammaTerms = 1'000'000;

// P(a, x) = x^a e^-x / Gamma(a) * sum_n x^n / (a (a+1) ... (a+n)), for x < a + 1.
double gamma_p_series(double a, double x) {
  double term = 1 / a, sum = term;
  for (int n = 1; n < kMaxGammaTerms; ++n) {
    term *= x / (a + n);
    sum += term;
    if (term < sum * kEps) break;
  }
  return sum * std::exp(gamma_log_prefactor(a, x));
}

// Q(a, x) = x^a e^-x / Gamma(a) * 1 / (x+1-a - 1(1-a) / (x+3-a - 2(2-a) / (x+5-a - ...))), for x >= a + 1,
// evaluated with the modified Lentz method (tiny guards against a zero denominator).
double gamma_q_continued_fraction(double a, double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < kMaxGammaTerms; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1) < kEps) break;
  }
  return std::exp(gamma_log_prefactor(a, x)) * h;
}

// Q(a, x) = 1 - P(a, x), for arguments already checked: accurate relative to its own size where the
// continued fraction is used (the upper tail), which 1 - P is not.
double gamma_q(double a, double x) {
  if (x == 0) return 1;
  if (x == kInf) return 0;
  if (x < a + 1) return std::max(0.0, 1 - gamma_p_series(a, x));
  return std::min(1.0, gamma_q_continued_fraction(a, x));
}

void check_dof(double dof, const char* who) {
  if (!(dof > 0) || !std::isfinite(dof))
    invalid(std::string(who) + ": dof must be positive and finite, got " + num(dof));
}

// Density of the chi-square distribution, for the Newton steps of chi_square_quantile.
double chi_square_pdf(double x, double dof) {
  const double k = dof / 2;
  return std::exp((k - 1) * std::log(x) - x / 2 - k * std::numbers::ln2 - std::lgamma(k));
}

void check_durations(const std::vector<double>& v, const char* which) {
  for (const double t : v) {
    if (!std::isfinite(t) || t < 0)
      invalid(std::string("exponential_lifetime: ") + which + " duration must be finite and >= 0, got " + num(t));
  }
}

}  // namespace

double normal_quantile(double p) {
  if (!(p >= 0 && p <= 1)) invalid("normal_quantile: p must be in [0, 1], got " + num(p));
  if (p == 0) return -kInf;
  if (p == 1) return kInf;
  return p > 0.5 ? -normal_quantile_lower(1 - p) : normal_quantile_lower(p);
}

double regularized_gamma_p(double a, double x) {
  if (!(a > 0) || !std::isfinite(a)) invalid("regularized_gamma_p: a must be positive and finite, got " + num(a));
  if (!(x >= 0)) invalid("regularized_gamma_p: x must be >= 0, got " + num(x));
  if (x == 0) return 0;
  if (x == kInf) return 1;
  if (x < a + 1) return std::min(1.0, gamma_p_series(a, x));
  return std::max(0.0, 1 - gamma_q_continued_fraction(a, x));
}

double chi_square_cdf(double x, double dof) {
  check_dof(dof, "chi_square_cdf");
  if (std::isnan(x)) invalid("chi_square_cdf: x is NaN");
  if (x <= 0) return 0;
  return regularized_gamma_p(dof / 2, x / 2);
}

double chi_square_quantile(double p, double dof) {
  check_dof(dof, "chi_square_quantile");
  if (!(p >= 0 && p <= 1)) invalid("chi_square_quantile: p must be in [0, 1], got " + num(p));
  if (p == 0) return 0;
  if (p == 1) return kInf;

  // Solve g(x) = 0 with g increasing. In the upper half it is Q(x) that is matched to 1 - p (exact for
  // p >= 0.5): 1 - Q is only good to ~1e-16 absolute, which for p = 1 - 1e-6 would already cost ~1e-11
  // relative in x, while Q itself is accurate relative to its size.
  const double a = dof / 2, q = 1 - p;
  const bool upper = p > 0.5;
  const auto g = [&](double x) { return upper ? q - gamma_q(a, x / 2) : regularized_gamma_p(a, x / 2) - p; };

  // Bracket [lo, hi] with g(lo) < 0 <= g(hi); the mean dof is a natural first upper end.
  double lo = 0, hi = std::max(1.0, dof);
  while (g(hi) < 0) {
    lo = hi;
    hi *= 2;
  }
  // Start from the Wilson-Hilferty approximation (chi2/dof)^(1/3) ~ normal, which is close for
  // moderate p and dof; where it falls outside the bracket (small dof, extreme p) bisect instead.
  const double h = 2 / (9 * dof);
  double x = dof * std::pow(1 - h + normal_quantile(p) * std::sqrt(h), 3);
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);

  // Newton's method (g' is the chi-square density), kept inside the shrinking bracket. Stop once a step
  // is below 1e-14 relative: Newton converges quadratically, so the error left is far below 1e-12.
  for (int iter = 0; iter < 5000; ++iter) {
    const double f = g(x);
    if (f == 0) return x;
    (f < 0 ? lo : hi) = x;
    double next = x - f / chi_square_pdf(x, dof);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - x) <= 1e-14 * next) return next;
    x = next;
    if (hi - lo <= 4 * kEps * hi) break;  // bracket exhausted: g is flat to rounding here
  }
  return x;
}

Interval wilson_interval(int successes, int trials, double level) {
  check_level(level, "wilson_interval");
  if (trials < 0 || successes < 0 || successes > trials) {
    invalid("wilson_interval: need 0 <= successes <= trials, got " + std::to_string(successes) + " of " +
            std::to_string(trials));
  }
  if (trials == 0) return {0, 1};
  // Inverting the score test |p_hat - p| <= z sqrt(p (1 - p) / n) for p gives the quadratic whose roots are
  //   (p_hat + z^2 / 2n  -+  z sqrt(p_hat (1 - p_hat) / n + z^2 / 4n^2)) / (1 + z^2 / n).
  const double z = normal_quantile(0.5 * (1 + level));
  const double n = trials, p_hat = successes / n, z2n = z * z / n;
  const double denom = 1 + z2n;
  const double centre = (p_hat + 0.5 * z2n) / denom;
  const double half = z / denom * std::sqrt(p_hat * (1 - p_hat) / n + 0.25 * z2n / n);
  // At 0/n and n/n the root on that side is exactly 0 resp. 1; set it, rather than leave rounding residue.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half),
          successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

LifetimeEstimate exponential_lifetime(const std::vector<double>& complete, const std::vector<double>& censored,
                                      double level) {
  check_level(level, "exponential_lifetime");
  check_durations(complete, "complete");
  check_durations(censored, "censored");
  LifetimeEstimate r;
  r.completed = static_cast<int>(complete.size());
  r.censored = static_cast<int>(censored.size());
  for (const double t : complete) r.exposure += t;
  for (const double t : censored) r.exposure += t;
  const double two_t = 2 * r.exposure;
  if (r.completed == 0) {
    // Nothing ended: no estimate, but a long exposure without an end still bounds the mean from
    // below. P(no end in exposure T) = exp(-T / mean) >= 1 - level  <=>  mean >= 2T / chi2_level(2).
    r.ci = {two_t / chi_square_quantile(level, 2), kInf};
    return r;
  }
  const double d = r.completed;
  r.mean = r.exposure / d;
  // With d ends in total exposure T, 2T / mean ~ chi2(2d) exactly when observation stops at the d-th end
  // (type-II censoring): that pivot gives the upper bound. When observation instead stops at fixed times
  // (type-I / time censoring, which is what a finished run does), d is Poisson-like in T and the exact
  // (Garwood) Poisson limits use 2d + 2 degrees of freedom for the lower bound of the mean. Using 2d + 2
  // there and 2d at the upper end gives an interval that covers at least `level` in both cases
  // (conservative for time-censored data, slightly so for type-II). See J. F. Lawless, "Statistical Models
  // and Methods for Lifetime Data" (2nd ed., Wiley 2003), sections 2.4 and 3.5 (exponential distribution).
  r.ci = {two_t / chi_square_quantile(0.5 * (1 + level), 2 * d + 2),
          two_t / chi_square_quantile(0.5 * (1 - level), 2 * d)};
  return r;
}

LogRankResult log_rank_test(const SurvivalSample& a, const SurvivalSample& b) {
  struct Obs {
    double t;
    bool first;  // from sample a
    bool event;
  };
  std::vector<Obs> all;
  all.reserve(a.time.size() + b.time.size());
  // (By position, not by address: a and b may be the same object.)
  const auto add = [&all](const SurvivalSample& s, bool first) {
    if (s.time.size() != s.event.size()) {
      invalid("log_rank_test: " + std::to_string(s.time.size()) + " times but " + std::to_string(s.event.size()) +
              " event flags");
    }
    for (std::size_t i = 0; i < s.time.size(); ++i) {
      if (!std::isfinite(s.time[i])) invalid("log_rank_test: time must be finite, got " + num(s.time[i]));
      all.push_back({s.time[i], first, s.event[i]});
    }
  };
  add(a, true);
  add(b, false);
  std::sort(all.begin(), all.end(), [](const Obs& x, const Obs& y) { return x.t < y.t; });

  LogRankResult r;
  r.n1 = static_cast<int>(a.time.size());
  r.n2 = static_cast<int>(b.time.size());
  // Walk the distinct times. At each time with d = d1 + d2 ends among n = n1 + n2 at risk, d1 is
  // hypergeometric under the null: E[d1] = d n1 / n, Var[d1] = d (n1/n) (n2/n) (n - d) / (n - 1).
  // Everything with time t (ended or censored) is at risk at t and leaves afterwards.
  double at_risk1 = r.n1, at_risk2 = r.n2, variance = 0;
  for (std::size_t i = 0; i < all.size();) {
    double d1 = 0, d2 = 0, leave1 = 0, leave2 = 0;
    std::size_t j = i;
    for (; j < all.size() && all[j].t == all[i].t; ++j) {
      (all[j].first ? leave1 : leave2) += 1;
      if (all[j].event) (all[j].first ? d1 : d2) += 1;
    }
    const double d = d1 + d2, n = at_risk1 + at_risk2;
    if (d > 0) {
      r.observed1 += d1;
      r.expected1 += d * at_risk1 / n;
      if (n > 1) variance += d * at_risk1 * at_risk2 * (n - d) / (n * n * (n - 1));
    }
    at_risk1 -= leave1;
    at_risk2 -= leave2;
    i = j;
  }
  if (variance > 0) {
    const double diff = r.observed1 - r.expected1;
    r.chi2 = diff * diff / variance;
    r.p_value = std::erfc(std::sqrt(0.5 * r.chi2));  // chi2(1) upper tail = P(|Z| > sqrt(chi2))
  }
  return r;
}

TrendTest mann_kendall(const std::vector<double>& x) {
  for (const double v : x)
    if (std::isnan(v)) invalid("mann_kendall: x contains NaN");
  TrendTest r;
  r.n = static_cast<int>(x.size());
  long long s = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) s += (x[j] > x[i]) - (x[j] < x[i]);
  r.S = static_cast<double>(s);

  // Var(S) = [n(n-1)(2n+5) - sum over tie groups of t(t-1)(2t+5)] / 18 (Kendall, "Rank Correlation
  // Methods"); tied_pairs = sum t(t-1)/2 also enters tau-b.
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  double tie_term = 0, tied_pairs = 0;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const auto t = static_cast<double>(j - i);
    tie_term += t * (t - 1) * (2 * t + 5);
    tied_pairs += t * (t - 1) / 2;
    i = j;
  }
  const double n = r.n, pairs = n * (n - 1) / 2;
  r.variance = (n * (n - 1) * (2 * n + 5) - tie_term) / 18;
  // tau-b = S / sqrt(pairs (pairs - tied_pairs)): the index has no ties, so only x's ties shrink the denominator.
  if (pairs - tied_pairs > 0) r.kendall_tau = r.S / std::sqrt(pairs * (pairs - tied_pairs));

  if (r.n < 3 || !(r.variance > 0)) return r;
  // S takes steps of 2 (without ties), so move it by 1 towards 0 before the normal approximation.
  if (s > 0) r.z = (r.S - 1) / std::sqrt(r.variance);
  if (s < 0) r.z = (r.S + 1) / std::sqrt(r.variance);
  r.p_value = std::erfc(std::fabs(r.z) / std::numbers::sqrt2);
  return r;
}

double kolmogorov_tail(double lambda) {
  if (lambda <= 0) return 1.0;
  if (lambda < 0.2) return 1.0;  // the series converges slowly here; Q is 1 to 1e-20
  double q = 0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    q += (k % 2 == 1 ? 2.0 : -2.0) * term;
    if (term < 1e-17) break;
  }
  return std::clamp(q, 0.0, 1.0);
}

KsResult ks_two_sample(std::vector<double> a, std::vector<double> b) {
  KsResult r;
  r.n = static_cast<int>(a.size());
  r.m = static_cast<int>(b.size());
  if (a.empty() || b.empty()) return r;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    r.D = std::max(r.D, std::abs(static_cast<double>(i) / r.n - static_cast<double>(j) / r.m));
  }
  const double ne = static_cast<double>(r.n) * r.m / (r.n + r.m);
  r.p_value = kolmogorov_tail((std::sqrt(ne) + 0.12 + 0.11 / std::sqrt(ne)) * r.D);
  return r;
}

}  // namespace granclock::analysis
