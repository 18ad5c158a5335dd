// Continuation of equilibria and cycles against bifurcations known exactly: Eggers' law on a ring of
// three (homogeneous instability at B = K^2, one-cluster saddle-node), the Hopf point and the fold of
// cycles of a subcritical Hopf normal form, and the period divergence of a SNIC.
#include "flux/Continuation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flux/FluxRun.hpp"
#include "flux/Stability.hpp"
#include "test_systems.hpp"

using namespace granclock;
using namespace granclock::flux;
using std::numbers::pi;

namespace {

SystemFamily eggers_family() {
  return [](double B) { return reduced_flux_system(testsys::eggers_config(B)); };
}

const BifurcationEvent* first_of(const Branch& br, const std::string& kind) {
  for (const auto& e : br.events)
    if (e.kind == kind) return &e;
  return nullptr;
}

}  // namespace

TEST(Continuation, EggersHomogeneousStateBranchesAtBEqualsKSquared) {
  const Config c = testsys::eggers_config(5);
  ContinuationOptions opt{.p_min = 0, .p_max = 12, .x_scale = double(c.gas.N0)};
  const auto br = continue_equilibria(eggers_family(), 5, homogeneous_reduced_state(c), +1, opt);
  EXPECT_EQ(br.end, "p_max");
  const auto* e = first_of(br, "branch point");
  ASSERT_NE(e, nullptr) << br.events.size() << " events";
  EXPECT_NEAR(e->at.p, eggers_homogeneous_critical_B(3), 1e-6);
  EXPECT_EQ(br.events.size(), 1U);  // nothing else on the way
}

TEST(Continuation, EggersOneClusterStateFoldsAtTheExactSaddleNode) {
  const double B0 = 8;
  const Config c = testsys::eggers_config(B0);
  const auto sys = reduced_flux_system(c);
  // The cluster: from all spheres in compartment 1, run to rest.
  const Vec cluster = find_equilibrium(sys, flow(sys, reduce_state(initial_state(c)), 2e4));
  ASSERT_GT(cluster(0), 0.8 * c.gas.N0);
  ContinuationOptions opt{.p_min = 5, .p_max = 12, .x_scale = double(c.gas.N0), .max_points = 200};
  const auto br = continue_equilibria(eggers_family(), B0, cluster, -1, opt);
  const auto* e = first_of(br, "fold");
  ASSERT_NE(e, nullptr);
  const auto sn = eggers_one_cluster_saddle_node(3);
  EXPECT_NEAR(e->at.p, sn.B, 1e-6);
  EXPECT_NEAR(e->at.x(0) / c.gas.N0, sn.n1, 1e-4);
  // Past the fold the branch is the saddle: one unstable direction.
  EXPECT_EQ(br.points.back().unstable, 1);
}

TEST(Continuation, HopfPointOfTheOrigin) {
  const SystemFamily fam = [](double mu) { return testsys::subcritical_hopf(mu, 1.0); };
  const auto br = continue_equilibria(fam, -0.5, Vec::Zero(2), +1, {.p_min = -1, .p_max = 0.5});
  const auto* e = first_of(br, "Hopf");
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(e->at.p, 0.0, 1e-7);
  EXPECT_NEAR(std::abs(e->critical.imag()), 1.0, 1e-6);
}

TEST(Continuation, FoldOfCyclesOfTheSubcriticalHopfAndItsUnstableCycleShrinksToTheHopfPoint) {
  const double mu0 = 0.5, omega = 1;
  const SystemFamily fam = [omega](double mu) { return testsys::subcritical_hopf(mu, omega); };
  Vec z(2);
  z << std::sqrt((1 + std::sqrt(1 + 4 * mu0)) / 2), 0;
  const auto o = find_periodic_orbit(fam(mu0), z, 2 * pi / omega * 1.1);
  ASSERT_TRUE(o.converged);
  EXPECT_TRUE(o.stable());
  ContinuationOptions opt{.p_min = -1, .p_max = 1, .ds = 0.02, .size_min = 0.05};
  const auto br = continue_cycles(fam, mu0, o, -1, opt);
  const auto* e = first_of(br, "fold");
  ASSERT_NE(e, nullptr) << "end " << br.end;
  EXPECT_NEAR(e->at.p, -0.25, 1e-6);
  EXPECT_NEAR(std::hypot(e->at.x(0), e->at.x(1)), std::sqrt(0.5), 1e-4);
  EXPECT_NEAR(e->at.T, 2 * pi / omega, 1e-7);
  EXPECT_EQ(br.end, "size_min");
  EXPECT_NEAR(br.points.back().p, 0.0, 2e-3);  // the small cycle meets the Hopf point
  EXPECT_EQ(br.points.back().unstable, 1);
}

TEST(Continuation, SnicPeriodDivergesAsTheInverseSquareRoot) {
  const SystemFamily fam = [](double nu) { return testsys::snic(nu); };
  Vec z(2);
  z << 1, 0;
  const auto o = find_periodic_orbit(fam(2.0), z, 3.5);
  ASSERT_TRUE(o.converged);
  EXPECT_NEAR(o.T, 2 * pi / std::sqrt(3.0), 1e-9);
  ContinuationOptions opt{.p_min = 0.5, .p_max = 3, .ds = 0.02, .period_max = 100};
  const auto br = continue_cycles(fam, 2.0, o, -1, opt);
  EXPECT_EQ(br.end, "period_max");
  for (const auto& b : br.points) EXPECT_NEAR(b.T, 2 * pi / std::sqrt(b.p * b.p - 1), 1e-6 * b.T) << "nu " << b.p;
  const std::vector<BranchPoint> tail(br.points.end() - std::min<std::ptrdiff_t>(8, br.points.size()), br.points.end());
  const auto fit = fit_period_divergence(tail);
  EXPECT_TRUE(fit.sqrt_fits_better()) << fit.rms_sqrt << " vs " << fit.rms_log;
  EXPECT_NEAR(fit.p_c_sqrt, 1.0, 1e-3);
}

TEST(Continuation, PeriodDivergenceFitPrefersTheLogarithmForAHomoclinicLaw) {
  std::vector<BranchPoint> tail;
  for (double d : {1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4}) {
    BranchPoint b;
    b.p = 0.3 + d;
    b.T = 40 - 7 * std::log(d);
    tail.push_back(b);
  }
  const auto fit = fit_period_divergence(tail);
  EXPECT_FALSE(fit.sqrt_fits_better());
  EXPECT_NEAR(fit.p_c_log, 0.3, 1e-5);
}
