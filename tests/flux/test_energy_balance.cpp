// The energy-balance temperature (paper Eq. 3): the cubic's root and each coefficient against a
// direct numerical quadrature of the integral that defines it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "flux/EnergyBalance.hpp"

using namespace granclock;
using namespace granclock::flux;
using std::numbers::pi;

namespace {

// Composite Simpson on [a, b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}

EnergyBalance paper_balance(double v_prime = 0.85, double e_wall = 0.9) {
  Config c;
  c.drive.v_prime = v_prime;
  c.gas.e_wall = e_wall;
  return EnergyBalance::from(c);
}

// 1-D Maxwellian of the velocity component normal to a wall, for mass m at temperature T.
double maxwell1d(double u, double m, double T) {
  return std::sqrt(m / (2 * pi * T)) * std::exp(-m * u * u / (2 * T));
}

}  // namespace

TEST(EnergyCubic, RootSatisfiesCubicOverWideRange) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> logu(-12, 12);
  for (int i = 0; i < 200000; ++i) {
    const double a = std::pow(10.0, logu(rng)), b = std::pow(10.0, logu(rng)), g = std::pow(10.0, logu(rng));
    const double x = solve_energy_cubic(a, b, g);
    ASSERT_GT(x, 0.0);
    const double residual = std::abs((a * x * x + b) * x - g);
    ASSERT_LE(residual, 1e-12 * g) << "alpha=" << a << " beta=" << b << " gamma=" << g << " x=" << x;
  }
}

TEST(EnergyCubic, ElasticWallsGiveEggersTemperature) {
  // e_w = 1: no wall or floor loss, x = gamma/beta1 and T = x^2 scales as V^2 / N^2.
  const auto eb = paper_balance(0.85, 1.0);
  const auto k = eb.coefficients(1000, 0);
  EXPECT_EQ(k.alpha, 0.0);
  EXPECT_EQ(k.beta2, 0.0);
  EXPECT_DOUBLE_EQ(std::sqrt(eb.temperature(1000, 0)), k.gamma / k.beta1);
  const auto eb2 = paper_balance(1.7, 1.0);
  EXPECT_NEAR(eb2.temperature(1000, 0) / eb.temperature(1000, 0), 4.0, 1e-12);
  EXPECT_NEAR(eb.temperature(2000, 0) / eb.temperature(1000, 0), 0.25, 1e-12);
  // Mixture at fixed composition: still T ~ 1/N^2.
  EXPECT_NEAR(eb.temperature(1600, 400) / eb.temperature(800, 200), 0.25, 1e-12);
}

TEST(EnergyBalanceCoefficients, FloorInputMatchesQuadrature) {
  const auto eb = paper_balance();
  const double Nl = 700, Nh = 150, T = 37.0, V = eb.V, ew = eb.e_wall;
  double input = 0;
  for (const auto& species : {std::pair{Nl, eb.m.m_l}, std::pair{Nh, eb.m.m_h}}) {
    const double N = species.first, m = species.second;
    const double n0 = N * m * eb.g / (eb.geom.area * T);  // barometric density at the floor
    // Impacts per area and time n0 u f(u) du, each gaining m e_w (1 + e_w) V u to first order in V.
    input +=
        eb.geom.area * n0 *
        simpson([&](double u) { return u * maxwell1d(u, m, T) * m * ew * (1 + ew) * V * u; }, 0, 40 * std::sqrt(T / m));
  }
  EXPECT_NEAR(input, eb.coefficients(Nl, Nh).gamma, 1e-8 * input);
}

TEST(EnergyBalanceCoefficients, FloorAndWallLossMatchQuadrature) {
  const auto eb = paper_balance();
  const double Nl = 700, Nh = 150, T = 37.0, ew = eb.e_wall;
  const auto k = eb.coefficients(Nl, Nh);
  double floor_loss = 0, wall_loss = 0;
  for (const auto& species : {std::pair{Nl, eb.m.m_l}, std::pair{Nh, eb.m.m_h}}) {
    const double N = species.first, m = species.second;
    auto n = [&](double z) { return N * m * eb.g / (eb.geom.area * T) * std::exp(-m * eb.g * z / T); };
    const double loss_per_flux = simpson(
        [&](double u) { return u * maxwell1d(u, m, T) * (1 - ew * ew) * 0.5 * m * u * u; }, 0, 40 * std::sqrt(T / m));
    floor_loss += eb.geom.area * n(0) * loss_per_flux;
    // Vertical walls: perimeter P times the column density integral of n(z) over the height.
    wall_loss += eb.geom.perimeter * simpson(n, 0, 60 * T / (m * eb.g)) * loss_per_flux;
  }
  const double x = std::sqrt(T);
  EXPECT_NEAR(floor_loss, k.beta2 * x, 1e-8 * floor_loss);
  EXPECT_NEAR(wall_loss, k.alpha * x * x * x, 1e-8 * wall_loss);
}

TEST(EnergyBalanceCoefficients, CollisionLossMatchesQuadrature) {
  const auto eb = paper_balance();
  const double Nl = 700, Nh = 150, T = 37.0, e = eb.e, sigma = eb.geom.sigma;
  const double N[2] = {Nl, Nh}, m[2] = {eb.m.m_l, eb.m.m_h};
  double loss = 0;
  for (int i = 0; i < 2; ++i) {
    for (int j = i; j < 2; ++j) {
      const double mu = m[i] * m[j] / (m[i] + m[j]);
      auto n = [&](int s, double z) {
        return N[s] * m[s] * eb.g / (eb.geom.area * T) * std::exp(-m[s] * eb.g * z / T);
      };
      const double overlap = eb.geom.area * simpson([&](double z) { return n(i, z) * n(j, z); }, 0, 60 * T / eb.g);
      // Loss rate per pair density: sigma^2 Int d^3g f(g) Int_{g.n>0} d^2n (g.n) (1-e^2) mu/2 (g.n)^2,
      // the hemisphere integral of (g.n)^3 being pi g^3 / 2; f is the Maxwellian of the relative velocity.
      const double g3 = simpson(
          [&](double g) {
            return 4 * pi * g * g * std::pow(mu / (2 * pi * T), 1.5) * std::exp(-mu * g * g / (2 * T)) * g * g * g;
          },
          0, 40 * std::sqrt(T / mu));
      const double per_pair = sigma * sigma * (1 - e * e) * 0.5 * mu * 0.5 * pi * g3;
      loss += overlap * per_pair * (i == j ? 0.5 : 1.0);  // like pairs counted once
    }
  }
  EXPECT_NEAR(loss, eb.coefficients(Nl, Nh).beta1 * std::sqrt(T), 1e-8 * loss);
}

TEST(EnergyBalanceCoefficients, DerivativesMatchFiniteDifferences) {
  const auto eb = paper_balance();
  const double Nl = 700, Nh = 150, h = 1e-3;
  auto fd = [&](bool light) {
    auto p = eb.coefficients(Nl + (light ? h : 0), Nh + (light ? 0 : h));
    auto q = eb.coefficients(Nl - (light ? h : 0), Nh - (light ? 0 : h));
    return EnergyBalanceCoefficients{(p.alpha - q.alpha) / (2 * h), (p.beta1 - q.beta1) / (2 * h),
                                     (p.beta2 - q.beta2) / (2 * h), (p.gamma - q.gamma) / (2 * h)};
  };
  for (bool light : {true, false}) {
    const auto a = light ? eb.d_dNl(Nl, Nh) : eb.d_dNh(Nl, Nh);
    const auto b = fd(light);
    EXPECT_NEAR(a.alpha, b.alpha, 1e-8 * std::abs(b.alpha));
    EXPECT_NEAR(a.beta1, b.beta1, 1e-8 * std::abs(b.beta1));
    EXPECT_NEAR(a.beta2, b.beta2, 1e-8 * std::abs(b.beta2));
    EXPECT_NEAR(a.gamma, b.gamma, 1e-8 * std::abs(b.gamma));
  }
}
