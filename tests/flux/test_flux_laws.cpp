// Flux laws: paper Eq. (2) values, analytic Jacobians (including dT/dN) against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flux/FluxLaws.hpp"

using namespace granclock;
using namespace granclock::flux;

namespace {

template <class Law>
void expect_jacobian_matches_fd(const Law& law, double Nl, double Nh) {
  const double h = 1e-6 * (Nl + Nh);  // truncation O(h^2) and round-off O(eps/h) both ~1e-10
  const auto J = law.jacobian(Nl, Nh);
  const auto pl = law.flux(Nl + h, Nh), ml = law.flux(Nl - h, Nh);
  const auto ph = law.flux(Nl, Nh + h), mh = law.flux(Nl, Nh - h);
  const double scale = std::abs(J.ll) + std::abs(J.lh) + std::abs(J.hl) + std::abs(J.hh);
  EXPECT_NEAR(J.ll, (pl.l - ml.l) / (2 * h), 1e-6 * scale);
  EXPECT_NEAR(J.lh, (ph.l - mh.l) / (2 * h), 1e-6 * scale);
  EXPECT_NEAR(J.hl, (pl.h - ml.h) / (2 * h), 1e-6 * scale);
  EXPECT_NEAR(J.hh, (ph.h - mh.h) / (2 * h), 1e-6 * scale);
}

}  // namespace

TEST(PaperFluxLaw, MatchesEquationTwo) {
  Config c;
  const PaperFluxLaw law(c);
  const double Nl = 600, Nh = 120, T = law.temperature(Nl, Nh);
  const auto F = law.flux(Nl, Nh);
  auto eq2 = [&](double N, double m) {
    return c.cell.Ly * N / c.cell.area() * std::sqrt(T / (2 * std::numbers::pi * m)) * std::exp(-m * 65.0 / T) *
           (1 - std::exp(-m * 6.0 / T));
  };
  EXPECT_NEAR(F.l, eq2(Nl, 1.0), 1e-12 * F.l);
  EXPECT_NEAR(F.h, eq2(Nh, 8.0), 1e-12 * F.h);
}

TEST(PaperFluxLaw, EmptyCompartmentHasNoFlux) {
  const PaperFluxLaw law(Config{});
  const auto F = law.flux(0, 0);
  EXPECT_EQ(F.l, 0.0);
  EXPECT_EQ(F.h, 0.0);
  EXPECT_EQ(law.flux(-1e-14, 0).l, 0.0);  // round-off below zero is empty too
}

TEST(PaperFluxLaw, JacobianIncludesTemperatureDependence) {
  Config c;
  for (double v : {0.5, 0.85, 1.3}) {
    c.drive.v_prime = v;
    const PaperFluxLaw law(c);
    expect_jacobian_matches_fd(law, 426.7, 106.7);
    expect_jacobian_matches_fd(law, 1200, 30);
    expect_jacobian_matches_fd(law, 5, 200);
  }
}

TEST(PaperFluxLaw, TemperatureScaleMultipliesTheTemperatureOnly) {
  const Config c;
  const PaperFluxLaw paper(c), hot(c, 1.5);
  const double Nl = 426.7, Nh = 106.7;
  EXPECT_DOUBLE_EQ(hot.temperature(Nl, Nh), 1.5 * paper.temperature(Nl, Nh));
  // The flux is Eq. (2) at the scaled temperature, and the Jacobian follows (dT/dN scaled too).
  const auto F = hot.flux(Nl, Nh);
  EXPECT_DOUBLE_EQ(F.l, Nl * paper.per_sphere(paper.balance().m.m_l, 1.5 * paper.temperature(Nl, Nh)));
  EXPECT_GT(F.l, paper.flux(Nl, Nh).l);  // hotter: more spheres reach the window
  expect_jacobian_matches_fd(hot, Nl, Nh);
  expect_jacobian_matches_fd(hot, 1200, 30);
  expect_jacobian_matches_fd(hot, 5, 200);
}

TEST(EggersFluxLaw, IsEggersFormAndJacobianMatches) {
  const EggersFluxLaw law(2.0, 7.0, 1000);
  const double n = 0.4;
  const auto F = law.flux(300, 100);
  EXPECT_NEAR(F.l + F.h, 1000 * 2.0 * n * n * std::exp(-7.0 * n * n), 1e-12);
  EXPECT_NEAR(F.l / F.h, 3.0, 1e-12);
  expect_jacobian_matches_fd(law, 300, 100);
  expect_jacobian_matches_fd(law, 600, 0.5);
}
