// analysis/WindowNoise against crossings whose noise is known: Poisson crossings (K^2 = 1) with a
// drifting mean net flux, bursts of m (K^2 = m), immediate recrossings (K^2 << 1), and the coverage
// of the interval over many Poisson data sets. Random numbers: std::mt19937_64 with fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/WindowNoise.hpp"

using namespace granclock;
using namespace granclock::analysis;

namespace {

using Rate = std::function<double(double t)>;

// A Poisson process of crossings from -> to of one species, of intensity rate(t) <= rate_max, on
// [0, t_end) (thinning: candidates at rate_max, each kept with probability rate(t) / rate_max).
// Each one is `burst` crossings at the same time.
void add_poisson(std::vector<WindowCrossing>& out, std::mt19937_64& rng, int species, int from, int to, double t_end,
                 double rate_max, const Rate& rate, int burst = 1) {
  std::exponential_distribution<double> gap(rate_max);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double t = gap(rng); t < t_end;) {
    if (u(rng) * rate_max < rate(t)) {
      for (int i = 0; i < burst; ++i) out.push_back({t, species, from, to});
    }
    t += gap(rng);
  }
}

Rate constant(double rate) {
  return [rate](double) { return rate; };
}

// Both directions of the three windows of a K = 3 ring (window w joins w and w + 1 mod 3), both
// species, at constant rates per direction.
std::vector<WindowCrossing> poisson_ring(std::mt19937_64& rng, double t_end, double light, double heavy,
                                         int burst = 1) {
  std::vector<WindowCrossing> x;
  for (int w = 0; w < 3; ++w) {
    for (int species = 0; species < 2; ++species) {
      const double rate = species == 0 ? light : heavy;
      add_poisson(x, rng, species, w, (w + 1) % 3, t_end, rate, constant(rate), burst);
      add_poisson(x, rng, species, (w + 1) % 3, w, t_end, rate, constant(rate), burst);
    }
  }
  return x;
}

WindowNoiseParams ring_params(double t_skip, double t_end, std::vector<double> dts) {
  WindowNoiseParams p;
  p.K = 3;
  p.cyclic = true;
  p.t_skip = t_skip;
  p.t_end = t_end;
  p.dts = std::move(dts);
  return p;
}

const WindowNoiseRow& row(const std::vector<WindowNoiseRow>& rows, int species, double dt) {
  for (const auto& r : rows) {
    if (r.species == species && r.dt == dt) return r;
  }
  throw std::logic_error("no such row");
}

// |K^2 - expected| < 3 sigma, with sigma the estimator's own block error (which must exist).
void expect_k_squared_near(const NoiseEstimate& e, double expected, const std::string& label) {
  ASSERT_TRUE(std::isfinite(e.K2_err)) << label;
  EXPECT_GT(e.K2_err, 0) << label;
  EXPECT_LT(std::abs(e.K2 - expected), 3 * e.K2_err) << label << ": K^2 = " << e.K2 << " +- " << e.K2_err;
}

}  // namespace

// A hand-worked case: the numbers follow from the definitions, and the ring's window 2 joins
// compartments 2 and 0 (a crossing 0 -> 2 is window 2 backwards, not window 0).
TEST(WindowNoise, HandWorkedCaseFollowsTheDefinitions) {
  const std::vector<WindowCrossing> x = {
      {0.5, 0, 0, 1}, {0.6, 0, 0, 1}, {1.5, 0, 1, 0}, {2.5, 0, 2, 0}, {3.5, 0, 0, 2}};
  const auto rows = measure_window_noise(x, ring_params(0, 4, {1.0}));
  ASSERT_EQ(rows.size(), 2u);
  const NoiseEstimate& e = row(rows, 0, 1.0).all;
  // Window 0: net 2, -1, 0, 0, total 2, 1, 0, 0; window 2: net 0, 0, 1, -1, total 0, 0, 1, 1.
  // Pairs: numerator (9 + 1 + 0) / 2 + (0 + 1 + 4) / 2 = 7.5, denominator (3 + 1 + 0) / 2 + (0 + 1 + 2) / 2 = 3.5.
  EXPECT_NEAR(e.K2, 7.5 / 3.5, 1e-12);
  EXPECT_NEAR(e.K, std::sqrt(7.5 / 3.5), 1e-12);
  // Variances of net (1-based denominators) 4.75 / 3 and 2 / 3, mean total 5 / 12 per window and interval.
  EXPECT_NEAR(e.K2_plain, (4.75 / 3 + 2.0 / 3) / 3 / (5.0 / 12), 1e-12);
  EXPECT_NEAR(e.mean_total, 5.0 / 12, 1e-12);
  EXPECT_EQ(e.pairs, 3u);
  EXPECT_EQ(e.intervals, 4u);
  EXPECT_TRUE(std::isnan(e.K2_err)) << "three pairs are too few blocks for an error";
  EXPECT_EQ(row(rows, 0, 1.0).windows, 3);
  EXPECT_TRUE(std::isnan(row(rows, 1, 1.0).all.K2)) << "no heavy crossing";
}

// Poisson crossings whose mean net flux swings slowly, as an oscillating cluster's does: the
// difference estimator finds K^2 = 1 within its error; Var(net) / mean(total) takes the swing in
// (expected 1 + a^2 rate Δt for rates rate (1 +- a sin)).
TEST(WindowNoise, PoissonWithADriftingMeanGivesOneWherePlainVarianceIsBiased) {
  std::mt19937_64 rng(20260501);
  const double t_end = 2e5, period = 5000, a = 0.5;
  const double rates[2] = {1.0, 0.3};
  std::vector<WindowCrossing> x;
  for (int w = 0; w < 3; ++w) {
    const double phase = 2 * std::numbers::pi * w / 3;
    for (int species = 0; species < 2; ++species) {
      const double r = rates[species];
      const auto swing = [=](double sign) {
        return [=](double t) { return r * (1 + sign * a * std::sin(2 * std::numbers::pi * t / period + phase)); };
      };
      add_poisson(x, rng, species, w, (w + 1) % 3, t_end, r * (1 + a), swing(+1));
      add_poisson(x, rng, species, (w + 1) % 3, w, t_end, r * (1 + a), swing(-1));
    }
  }
  const auto rows = measure_window_noise(x, ring_params(1000, t_end, {10, 30}));
  for (const auto& r : rows) {
    const std::string label = "species " + std::to_string(r.species) + ", dt " + std::to_string(r.dt);
    expect_k_squared_near(r.all, 1.0, label);
    const double plain_expected = 1 + a * a * rates[r.species] * r.dt;
    EXPECT_GT(r.all.K2_plain, 1 + 10 * r.all.K2_err) << label << ": the drift must show in Var(net)";
    EXPECT_NEAR(r.all.K2_plain, plain_expected, 0.1 * plain_expected) << label;
    EXPECT_LT(r.all.K_ci.lo, 1.0) << label;
    EXPECT_GT(r.all.K_ci.hi, 1.0) << label;
  }
}

// Every event a burst of exactly m crossings, together and the same way: net and total scale by m
// and m^2, so K^2 = m.
TEST(WindowNoise, BurstsOfMGiveM) {
  for (const int m : {2, 5}) {
    std::mt19937_64 rng(777 + m);
    const auto x = poisson_ring(rng, 4e4, 0.4, 0.1, m);
    const auto rows = measure_window_noise(x, ring_params(0, 4e4, {5, 50}));
    for (const auto& r : rows) {
      const std::string label =
          "m " + std::to_string(m) + ", species " + std::to_string(r.species) + ", dt " + std::to_string(r.dt);
      expect_k_squared_near(r.all, m, label);
      EXPECT_NEAR(r.all.K_err, r.all.K2_err / (2 * r.all.K), 1e-12) << label << ": delta method";
    }
  }
}

// Each crossing followed, after an exponential return time of mean tau, by the same sphere crossing
// back: over Δt >> tau nearly every excursion is inside one interval and cancels in net, K^2 << 1;
// over Δt << tau the crossings look independent again, K^2 near 1.
TEST(WindowNoise, ImmediateRecrossingsGiveFarBelowOneOverLongIntervals) {
  std::mt19937_64 rng(4242);
  const double t_end = 2e4, tau = 2;
  std::exponential_distribution<double> back(1 / tau);
  std::vector<WindowCrossing> x;
  for (const auto& c : poisson_ring(rng, t_end, 0.5, 0.2)) {
    x.push_back(c);
    x.push_back({c.t + back(rng), c.species, c.to, c.from});
  }
  const auto rows = measure_window_noise(x, ring_params(100, t_end - 100, {0.05, 200}));
  for (int species = 0; species < 2; ++species) {
    const NoiseEstimate& longer = row(rows, species, 200).all;
    EXPECT_LT(longer.K2, 0.2) << "species " << species;
    EXPECT_LT(longer.K_ci.hi, 0.6) << "species " << species;
    const NoiseEstimate& shorter = row(rows, species, 0.05).all;
    EXPECT_NEAR(shorter.K2, 1.0, 0.1) << "species " << species;
  }
}

// The 95 % interval over many independent Poisson data sets contains the true K = 1 in a fraction
// consistent with 0.95 (within 3 binomial standard errors).
TEST(WindowNoise, IntervalCoversTheTrueKAtItsLevel) {
  const int datasets = 200;
  int covered = 0, trials = 0;
  for (int d = 0; d < datasets; ++d) {
    std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(d));
    const auto x = poisson_ring(rng, 4000, 0.5, 0.2);
    for (const auto& r : measure_window_noise(x, ring_params(0, 4000, {10}))) {
      ASSERT_TRUE(std::isfinite(r.all.K_ci.lo) && std::isfinite(r.all.K_ci.hi));
      covered += r.all.K_ci.lo <= 1.0 && 1.0 <= r.all.K_ci.hi;
      ++trials;
    }
  }
  const double share = static_cast<double>(covered) / trials;
  const double sigma = std::sqrt(0.95 * 0.05 / trials);
  EXPECT_LT(std::abs(share - 0.95), 3 * sigma) << covered << " of " << trials << " intervals contain 1";
}

// With a count series, the estimate splits by state: here the crossings are bursts of 2 while
// compartment 1 holds 80 % of the gas and independent while the gas is spread.
TEST(WindowNoise, SplitsByTheStateOfTheCounts) {
  const double episode = 2000, t_end = 8e4;
  const auto in_cluster = [&](double t) { return static_cast<long long>(std::floor(t / episode)) % 2 == 1; };
  CountSeries counts;
  counts.K = 3;
  for (int sample = 0; sample <= 1600; ++sample) {  // every 50 up to t_end
    const double t = 50.0 * sample;
    if (in_cluster(t)) {
      counts.push(t, {200, 25, 25}, {40, 5, 5}, {1, 1, 1});
    } else {
      counts.push(t, {84, 83, 83}, {17, 17, 16}, {1, 1, 1});
    }
  }
  std::mt19937_64 rng(99);
  std::vector<WindowCrossing> x;
  for (const auto& c : poisson_ring(rng, t_end, 0.5, 0.2)) {
    x.push_back(c);
    if (in_cluster(c.t)) x.push_back(c);  // the burst's second crossing
  }
  const auto rows = measure_window_noise(x, counts, ring_params(0, t_end, {10}));
  for (const auto& r : rows) {
    const std::string label = "species " + std::to_string(r.species);
    expect_k_squared_near(r.cluster, 2.0, label + ", cluster");
    expect_k_squared_near(r.spread, 1.0, label + ", spread");
    EXPECT_GT(r.all.K2, r.spread.K2 + 3 * r.all.K2_err) << label;
    EXPECT_LT(r.all.K2, r.cluster.K2 - 3 * r.all.K2_err) << label;
    // Pairs straddling a change of state belong to neither.
    EXPECT_EQ(r.cluster.pairs + r.spread.pairs + 39, r.all.pairs) << label;
  }
}

// The other cells: a line (window w joins w and w + 1 only) and the ring of two (its two walls
// are one window, since a crossing does not say which wall it went through).
TEST(WindowNoise, LineAndRingOfTwoHaveTheirWindows) {
  std::mt19937_64 rng(5);
  std::vector<WindowCrossing> line, ring2;
  for (int w = 0; w < 2; ++w) {
    add_poisson(line, rng, 0, w, w + 1, 2e4, 0.5, constant(0.5));
    add_poisson(line, rng, 0, w + 1, w, 2e4, 0.5, constant(0.5));
  }
  add_poisson(ring2, rng, 0, 0, 1, 2e4, 1.0, constant(1.0));
  add_poisson(ring2, rng, 0, 1, 0, 2e4, 1.0, constant(1.0));
  WindowNoiseParams p = ring_params(0, 2e4, {10});
  p.cyclic = false;
  const auto line_rows = measure_window_noise(line, p);
  EXPECT_EQ(line_rows.front().windows, 2);
  expect_k_squared_near(line_rows.front().all, 1.0, "line");
  line.push_back({5.0, 0, 0, 2});  // no window joins the ends of a line
  EXPECT_THROW((void)measure_window_noise(line, p), std::invalid_argument);
  p.K = 2;
  p.cyclic = true;
  const auto ring_rows = measure_window_noise(ring2, p);
  EXPECT_EQ(ring_rows.front().windows, 1);
  expect_k_squared_near(ring_rows.front().all, 1.0, "ring of two");
}

TEST(WindowNoise, AnIntervalLongerThanHalfTheRunGivesNoEstimate) {
  std::mt19937_64 rng(8);
  const auto rows = measure_window_noise(poisson_ring(rng, 100, 1, 1), ring_params(0, 100, {60}));
  EXPECT_EQ(rows.front().intervals, 1u);
  EXPECT_TRUE(std::isnan(rows.front().all.K2));
}

// Bad input: std::invalid_argument naming the argument.
TEST(WindowNoise, BadInputNamesTheArgument) {
  std::mt19937_64 rng(3);
  const auto x = poisson_ring(rng, 1000, 0.5, 0.2);
  const auto expect_refused = [](const std::vector<WindowCrossing>& crossings, const WindowNoiseParams& p,
                                 const std::string& name) {
    try {
      (void)measure_window_noise(crossings, p);
      ADD_FAILURE() << "accepted; expected a refusal naming " << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name + ":"), std::string::npos) << e.what();
    }
  };
  expect_refused(x, ring_params(0, 1000, {0}), "dts");
  expect_refused(x, ring_params(0, 1000, {10, -5}), "dts");
  expect_refused(x, ring_params(0, 1000, {}), "dts");
  expect_refused(x, ring_params(0, 1000, {std::numeric_limits<double>::quiet_NaN()}), "dts");
  expect_refused(x, ring_params(500, 500, {10}), "t_end");
  expect_refused(x, ring_params(500, 100, {10}), "t_end");
  expect_refused({}, ring_params(0, 1000, {10}), "crossings");
  expect_refused(x, ring_params(2000, 3000, {10}), "crossings");  // none in the analysed time
  expect_refused({{1.0, 2, 0, 1}}, ring_params(0, 1000, {10}), "crossings");
  expect_refused({{1.0, 0, 0, 3}}, ring_params(0, 1000, {10}), "crossings");
  expect_refused({{1.0, 0, 1, 1}}, ring_params(0, 1000, {10}), "crossings");
  WindowNoiseParams few_blocks = ring_params(0, 1000, {10});
  few_blocks.blocks = 5;
  expect_refused(x, few_blocks, "blocks");
  CountSeries counts;
  counts.K = 2;
  counts.push(0, {1, 1}, {0, 0}, {1, 1});
  EXPECT_THROW((void)measure_window_noise(x, counts, ring_params(0, 1000, {10})), std::invalid_argument);
}
