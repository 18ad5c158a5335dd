// Periodic orbits, Floquet multipliers and Lyapunov spectra against systems with exact or published
// answers (the Hopf normal form, the Lorenz system), then the flux model's two cycles.
#include "flux/PeriodicOrbit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flux/FluxRun.hpp"
#include "test_systems.hpp"

using namespace granclock;
using namespace granclock::flux;
using std::numbers::pi;

TEST(PeriodicOrbit, HopfNormalFormCycleFromAPoorGuess) {
  const double mu = 0.5, omega = 2 * pi, lambda = 0.3;
  const auto sys = testsys::hopf_normal_form(mu, omega, lambda);
  Vec guess(3);
  guess << 1.2 * std::sqrt(mu), 0.1, 0.2;  // off the cycle in every direction
  const auto o = find_periodic_orbit(sys, guess, 0.9);
  ASSERT_TRUE(o.converged) << "residual " << o.residual;
  const double T = 2 * pi / omega;
  EXPECT_NEAR(o.T, T, 1e-9 * T);
  EXPECT_NEAR(std::hypot(o.z0(0), o.z0(1)), std::sqrt(mu), 1e-9);
  EXPECT_NEAR(o.z0(2), 0, 1e-9);
  // Radial: d(delta r)/dt = (mu - 3 r^2) delta r = -2 mu delta r; the decoupled axis: -lambda.
  ASSERT_EQ(o.multipliers.size(), 2U);
  EXPECT_NEAR(std::abs(o.multipliers[0]), std::exp(-lambda * T), 1e-9);
  EXPECT_NEAR(std::abs(o.multipliers[1]), std::exp(-2 * mu * T), 1e-9);
  EXPECT_NEAR(std::abs(o.trivial_multiplier - 1.0), 0, 1e-9);
  EXPECT_TRUE(o.stable());
}

TEST(PeriodicOrbit, AnUnstableCycleHasAMultiplierOutsideTheUnitCircle) {
  // lambda < 0: the cycle repels along the third axis; shooting still finds it (it is not simulated).
  const auto sys = testsys::hopf_normal_form(0.5, 1.0, -0.2);
  Vec guess(3);
  guess << 0.6, 0.1, 0.05;
  const auto o = find_periodic_orbit(sys, guess, 6.0);
  ASSERT_TRUE(o.converged);
  EXPECT_NEAR(o.largest_multiplier(), std::exp(0.2 * 2 * pi), 1e-8);
  EXPECT_FALSE(o.stable());
}

TEST(PeriodicOrbit, GuessFindsTheReturnAndRefusesAnEquilibrium) {
  const auto cyc = testsys::hopf_normal_form(0.5, 2 * pi, 0.3);
  Vec z(3);
  z << 0.05, 0, 0.5;
  const auto g = guess_periodic_orbit(cyc, z, 30, 5, 0.01);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->T, 1.0, 0.01);
  const auto settles = testsys::hopf_normal_form(-0.5, 2 * pi, 0.3);  // mu < 0: a stable focus
  EXPECT_FALSE(guess_periodic_orbit(settles, z, 60, 5, 0.01).has_value());
}

TEST(Lyapunov, HopfNormalFormSpectrumIsZeroAndTheFloquetExponents) {
  const double mu = 0.5, lambda = 0.3;
  const auto sys = testsys::hopf_normal_form(mu, 2 * pi, lambda);
  Vec z(3);
  z << 0.5, 0.2, 0.4;
  const auto s = lyapunov_spectrum(sys, z, {.t_transient = 50, .t_total = 400, .t_renorm = 0.5, .blocks = 20});
  ASSERT_EQ(s.exponents.size(), 3U);
  const double exact[3] = {0.0, -lambda, -2 * mu};
  // The block error, plus the frame's own relaxation (about 1 / t_block) which blocks do not average out.
  const double bias = 1.0 / (s.time / s.blocks);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(s.exponents[i], exact[i], 4 * s.errors[i] + bias) << "exponent " << i << " +- " << s.errors[i];
}

TEST(Lyapunov, LorenzSystemIsChaoticWithThePublishedExponent) {
  // sigma = 10, rho = 28, beta = 8/3: lambda_1 = 0.9056, lambda_2 = 0, lambda_3 = -14.5723 (Sprott,
  // Chaos and Time-Series Analysis, 2003); their sum is -(sigma + 1 + beta) exactly (the trace).
  const auto sys = testsys::lorenz(10, 28, 8.0 / 3);
  Vec z(3);
  z << 1, 1, 20;
  const auto s = lyapunov_spectrum(sys, z, {.t_transient = 20, .t_total = 1000, .t_renorm = 0.1, .blocks = 25});
  EXPECT_NEAR(s.exponents[0], 0.9056, 4 * s.errors[0]) << "+- " << s.errors[0];
  EXPECT_GT(s.exponents[0], 10 * s.errors[0]);  // chaos, seen significantly
  EXPECT_NEAR(s.exponents[1], 0.0, 4 * s.errors[1] + 1.0 / (s.time / s.blocks));
  EXPECT_NEAR(s.exponents[0] + s.exponents[1] + s.exponents[2], -(10 + 1 + 8.0 / 3), 1e-4);
}

namespace {

Config paper_osc_config(double asymmetry) {
  Config cfg;  // the paper's cell at phi_h = 0.2, v' = 0.85: the flux model oscillates
  cfg.flux.initial_asymmetry = asymmetry;
  return cfg;
}

PeriodicOrbit flux_cycle(const Config& cfg) {
  const auto sys = reduced_flux_system(cfg);
  const auto g = guess_periodic_orbit(sys, reduce_state(initial_state(cfg)), 1e5, 6e4, 20);
  if (!g) return {};
  return find_periodic_orbit(sys, g->z, g->T);
}

// Compartment k -> k + 1 (mod 3), both species, in reduced coordinates via the full state.
Vec rotated(const Vec& z, const Config& cfg, int shift) {
  const State y = expand_state(z, cfg.gas.n_light(), cfg.gas.n_heavy());
  State r(6);
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < 3; ++k) r[s * 3 + (k + shift) % 3] = y[s * 3 + k];
  return reduce_state(r);
}

}  // namespace

TEST(FluxCycles, TheTwoDirectionsAreMirrorImagesWithTheSameFloquetMultipliers) {
  const Config up = paper_osc_config(1), down = paper_osc_config(-1);
  const auto a = flux_cycle(up), b = flux_cycle(down);
  ASSERT_TRUE(a.converged && b.converged) << a.residual << " " << b.residual;
  EXPECT_LE(a.residual, 1e-9);
  EXPECT_NEAR(a.T, b.T, 1e-7 * a.T);
  ASSERT_EQ(a.multipliers.size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(a.multipliers[i]), std::abs(b.multipliers[i]), 1e-6);
  EXPECT_NEAR(std::abs(a.trivial_multiplier - 1.0), 0, 1e-6);
  EXPECT_TRUE(a.stable());
  // A rotating wave: a third of a period later the state is the rotated one, and the directions differ.
  const auto sys = reduced_flux_system(up);
  const Vec third = flow(sys, a.z0, a.T / 3);
  const double d_fwd = (third - rotated(a.z0, up, 1)).norm(), d_back = (third - rotated(a.z0, up, 2)).norm();
  EXPECT_LT(std::min(d_fwd, d_back), 1e-6 * a.z0.norm());
  const Vec third_b = flow(sys, b.z0, b.T / 3);
  const bool a_forward = d_fwd < d_back;
  EXPECT_LT((third_b - rotated(b.z0, down, a_forward ? 2 : 1)).norm(), 1e-6 * b.z0.norm());
}

TEST(FluxCycles, LargestLyapunovExponentOnTheAttractorIsZeroWithinItsError) {
  const Config cfg = paper_osc_config(1);
  const auto sys = reduced_flux_system(cfg);
  const auto o = flux_cycle(cfg);
  ASSERT_TRUE(o.converged);
  const auto s = lyapunov_spectrum(sys, reduce_state(initial_state(cfg)),
                                   {.t_transient = 1e5, .t_total = 40 * o.T, .t_renorm = o.T / 20, .blocks = 20});
  EXPECT_NEAR(s.exponents[0], 0.0, 4 * s.errors[0] + 1.0 / (s.time / s.blocks));
  // The next one is the slowest Floquet exponent ln|mu| / T.
  EXPECT_NEAR(s.exponents[1], std::log(o.largest_multiplier()) / o.T, 4 * s.errors[1] + 1.0 / (s.time / s.blocks));
}
