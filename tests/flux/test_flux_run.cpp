// Integrators: RK4 order, agreement with the adaptive Dormand-Prince, conservation, noise streams.
#include <gtest/gtest.h>

#include <cmath>

#include "flux/FluxRun.hpp"
#include "io/CountsCsv.hpp"

using namespace granclock;
using namespace granclock::flux;

namespace {

Config oscillating(double t_end = 4000) {
  Config c;  // defaults: phi_h = 0.2, v' = 0.85 (oscillating window, docs/FLUX_MODEL.md)
  c.run.t_end = t_end;
  c.run.dt_sample = 500;
  c.run.t_skip = 0;
  return c;
}

double max_abs_diff(const CountSeries& a, const CountSeries& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < a.K; ++k) {
      d = std::max({d, std::abs(a.Nl[i][k] - b.Nl[i][k]), std::abs(a.Nh[i][k] - b.Nh[i][k])});
    }
  }
  return d;
}

}  // namespace

TEST(RK4, ConvergesAtFourthOrder) {
  Config c = oscillating();
  c.flux.integrator = IntegratorKind::Adaptive;
  c.flux.rtol = 1e-13;
  c.flux.atol = 1e-11;
  const auto ref = run_flux_model(c).counts;
  c.flux.integrator = IntegratorKind::RK4;
  std::vector<double> err;
  for (double dt : {50.0, 25.0, 12.5}) {
    c.flux.dt = dt;
    err.push_back(max_abs_diff(run_flux_model(c).counts, ref));
  }
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double ratio = err[i - 1] / err[i];
    EXPECT_GT(ratio, 13.0) << "dt halving " << i << ": errors " << err[i - 1] << " -> " << err[i];
    EXPECT_LT(ratio, 19.0) << "dt halving " << i << ": errors " << err[i - 1] << " -> " << err[i];
  }
}

TEST(RK4, DefaultStepAgreesWithAdaptive) {
  Config c = oscillating(40000);
  const auto rk4 = run_flux_model(c).counts;
  c.flux.integrator = IntegratorKind::Adaptive;
  const auto ad = run_flux_model(c);
  EXPECT_GT(ad.stats.steps, 10);
  EXPECT_LT(max_abs_diff(rk4, ad.counts), 1e-4);  // particles, out of 1600, through 40000 time units
}

TEST(Conservation, DeterministicTotalsExactToRounding) {
  const auto r = run_flux_model(oscillating(40000));
  EXPECT_LT(r.stats.max_total_drift, 1e-9);
  EXPECT_GE(r.stats.min_count, 0.0);
}

TEST(Conservation, NoisyTotalsExactAndNoNegativeCounts) {
  Config c = oscillating(100000);
  c.run.dt_sample = 10;
  c.flux.noise_K = 2.8;
  const auto r = run_flux_model(c);
  EXPECT_LT(r.stats.max_total_drift, 1e-8);
  EXPECT_GE(r.stats.min_count, 0.0);
  // Strong noise near empty compartments exercises the capping of outflows.
  c.flux.noise_K = 10;
  const auto strong = run_flux_model(c);
  EXPECT_GT(strong.stats.clipped_steps, 0);
  EXPECT_GE(strong.stats.min_count, 0.0);
  EXPECT_LT(strong.stats.max_total_drift, 1e-8);
}

TEST(Noise, SameSeedIsBitIdenticalDifferentSeedDiffers) {
  Config c = oscillating(20000);
  c.run.dt_sample = 10;
  c.flux.noise_K = 2.8;
  const auto a = counts_csv_text(run_flux_model(c).counts);
  const auto b = counts_csv_text(run_flux_model(c).counts);
  EXPECT_EQ(a, b);
  c.run.seed = 2;
  EXPECT_NE(a, counts_csv_text(run_flux_model(c).counts));
}

TEST(Noise, PhiloxNormalsHaveUnitMomentsAndAreCounterBased) {
  double s1 = 0, s2 = 0, s4 = 0;
  const int n = 200000;
  for (int i = 0; i < n / 4; ++i) {
    double z[4];
    philox_normals4(7, static_cast<std::uint64_t>(i), 3, z);
    for (double x : z) {
      s1 += x;
      s2 += x * x;
      s4 += x * x * x * x;
    }
  }
  EXPECT_NEAR(s1 / n, 0.0, 5 * std::sqrt(1.0 / n));
  EXPECT_NEAR(s2 / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(s4 / n, 3.0, 5 * std::sqrt(96.0 / n));
  double a[4], b[4];
  philox_normals4(7, 123, 3, a);
  philox_normals4(7, 123, 3, b);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a[i], b[i]);
  philox_normals4(7, 123, 4, b);
  EXPECT_NE(a[0], b[0]);
}

TEST(InitialState, AllInCompartmentOneWithAsymmetry) {
  Config c;
  const auto y = initial_state(c);
  EXPECT_EQ(y[0], c.gas.n_light() - 1.0);
  EXPECT_EQ(y[1], 1.0);
  EXPECT_EQ(y[3], c.gas.n_heavy());
  c.flux.initial_asymmetry = -2;
  const auto z = initial_state(c);
  EXPECT_EQ(z[2], 2.0);
  EXPECT_EQ(z[1], 0.0);
}

TEST(CompartmentGraph, LineAndRing) {
  const CompartmentGraph ring(4, true), line(4, false);
  EXPECT_EQ(ring.windows().size(), 4u);
  EXPECT_EQ(line.windows().size(), 3u);
  EXPECT_EQ(line.windows_of(0), 1);
  EXPECT_EQ(line.windows_of(1), 2);
  EXPECT_EQ(ring.windows_of(0), 2);
}

TEST(RK4, StepDividesTheSampleInterval) {
  Config c = oscillating(100);
  c.run.dt_sample = 0.1;  // shorter than flux.dt = 0.5: one step per sample of 0.1
  const auto r = run_flux_model(c);
  EXPECT_DOUBLE_EQ(r.stats.dt_effective, 0.1);
  EXPECT_EQ(r.counts.size(), 1001u);
  c.run.dt_sample = 1.3;  // 0.5 does not divide 1.3: three steps of 1.3/3
  EXPECT_DOUBLE_EQ(run_flux_model(c).stats.dt_effective, 1.3 / 3);
}

TEST(Noise, CappedOutflowsEmptyTheSourceExactly) {
  // Ring of 3; compartment 1 holds 1 light sphere and is asked to give 0.8 to 2 and 0.8 to 3.
  const CompartmentGraph g(3, true);  // windows (1,2), (2,3), (3,1)
  State y{1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  std::vector<double> net{0.8, 0.0, 0.0, 0.0, -0.8, 0.0};  // window (3,1) negative: from 1 to 3
  EXPECT_TRUE(apply_window_transfers(y, g.windows(), net));
  EXPECT_EQ(y[0], 0.0);
  EXPECT_DOUBLE_EQ(y[1], 0.5);  // both outflows scaled by the same factor 1/1.6
  EXPECT_DOUBLE_EQ(y[2], 0.5);
  // Within the content nothing is capped, and inflows count after the outflows.
  State z{1.0, 0.2, 0.0, 3.0, 0.0, 0.0};
  std::vector<double> m{0.5, 0.1, 0.2, 0.0, 0.0, -1.0};
  EXPECT_FALSE(apply_window_transfers(z, g.windows(), m));
  EXPECT_DOUBLE_EQ(z[0], 0.5);
  EXPECT_DOUBLE_EQ(z[1], 0.2 - 0.2 + 0.5);  // gives all it has and receives 0.5
  EXPECT_DOUBLE_EQ(z[2], 0.2);
  EXPECT_DOUBLE_EQ(z[3], 3.0 - 0.1 - 1.0);
  EXPECT_DOUBLE_EQ(z[4], 0.1);
  EXPECT_DOUBLE_EQ(z[5], 1.0);
}
