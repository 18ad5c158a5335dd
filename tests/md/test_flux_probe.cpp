// The flux probe (md/FluxProbe.hpp): a ring of one compartment keeps its content while spheres
// cross its window, and in equilibrium the crossing rate is the exact effusion rate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "md/FluxProbe.hpp"
#include "md/MdSystem.hpp"
#include "md/Simulation.hpp"

namespace granclock::md {
namespace {

// A driven, dense probe: content fixed, crossings counted, every invariant kept.
TEST(FluxProbe, RingOfOneKeepsItsContentAndCountsCrossings) {
  Config cfg;
  cfg.drive.v_prime = 1.0;
  const FluxProbeSpec spec{300, 60, 0, 600};
  Config c = flux_probe_config(cfg, spec);
  c.md.check_every = 20000;
  Simulation sim(make_setup(c), initial_state(c));
  std::uint64_t crossings = 0;
  sim.set_crossing_observer([&](const Crossing& x) {
    EXPECT_EQ(x.from, 0);
    EXPECT_EQ(x.to, 0);
    EXPECT_GE(x.z, c.cell.window_h);  // the centre passes the slot only
    EXPECT_LE(x.z, c.cell.window_h + c.cell.window_H);
    ++crossings;
  });
  sim.run_until(600);
  EXPECT_EQ(sim.check_invariants(), "");
  EXPECT_EQ(sim.compartment_count(0, 0), 300U);
  EXPECT_EQ(sim.compartment_count(0, 1), 60U);
  EXPECT_GT(crossings, 20U);
}

// A periodic validation box wraps along x too, but has no partition: a wrap is no crossing.
TEST(FluxProbe, PeriodicBoxWrapsAreNoCrossings) {
  Config cfg;
  cfg.md.geometry = MdGeometry::Periodic;
  cfg.md.phi = 0.1;
  cfg.md.g = 0;
  cfg.gas.N0 = 200;
  cfg.gas.e = 1.0;
  cfg.cell.K = 1;
  Simulation sim(make_setup(cfg), initial_state(cfg));
  int crossings = 0;
  sim.set_crossing_observer([&](const Crossing&) { ++crossings; });
  sim.run_until(50);
  EXPECT_GT(sim.stats().events[static_cast<int>(EventKind::CellTransit)], 1000U);
  EXPECT_EQ(crossings, 0);
}

// Elastic spheres under gravity on a fixed floor reach equilibrium: a uniform temperature T and,
// where the gas is dilute, the barometric density n(z) = n_0 (m g / T) exp(-m g (z - r) / T) over
// the area the centres can reach, (Lx - 2r)(Ly - 2r) (the partition's solid part and the lateral
// walls keep centres r away). A centre crosses the partition's plane only where it clears both
// rims, h + r < z < h + H - r, and r inside the lateral walls; the one-way flux through that strip
// is n sqrt(T / (2 pi m)) per unit area (exact in equilibrium). Per window:
//   F = N / (Lx - 2r) sqrt(T / (2 pi m)) [exp(-m g h / T) - exp(-m g (h + H - 2r) / T)].
TEST(FluxProbe, EquilibriumCrossingRateIsTheEffusionRate) {
  Config cfg;
  cfg.gas.e = 1.0;
  cfg.gas.e_wall = 1.0;
  cfg.md.floor = FloorKind::Fixed;
  cfg.md.T0 = 60.0;
  // A wide floor keeps the gas dilute (packing fraction 0.0015 at the floor): the barometric law
  // holds to about 4 phi = 0.6 %, below the error of the counts.
  cfg.cell.Lx = cfg.cell.Ly = 120.0;
  const int n = 200;
  const double m = 1.0, g = 1.0, h = cfg.cell.window_h, H = cfg.cell.window_H, rad = 1.0;
  // Four seeds pooled. The error of each count is from its 16 blocks (batch means): a sphere keeps
  // its energy over many crossings (few collisions per unit time in so dilute a gas), so the counts
  // are over-dispersed, 1-2 times Poisson's variance.
  double counted = 0, expected = 0, variance = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    cfg.run.seed = seed;
    const FluxProbeResult r = probe_window_flux(cfg, {n, 0, 2000, 16000, 16});
    ASSERT_TRUE(r.complete);
    const double T = r.temperature[0];
    const double F = n / (cfg.cell.Lx - 2 * rad) * std::sqrt(T / (2 * std::numbers::pi * m)) *
                     (std::exp(-m * g * h / T) - std::exp(-m * g * (h + H - 2 * rad) / T));
    counted += static_cast<double>(r.crossings[0]);
    expected += F * 2.0 * r.t_measured;  // two directions
    const double mean = static_cast<double>(r.crossings[0]) / 16.0;
    double ss = 0;
    for (const auto& b : r.block_crossings)
      ss += (static_cast<double>(b[0]) - mean) * (static_cast<double>(b[0]) - mean);
    variance += 16.0 * ss / 15.0;
  }
  EXPECT_GT(expected, 5000.0) << "too few crossings for the test to mean anything";
  EXPECT_NEAR(counted, expected, 4 * std::sqrt(variance)) << "sigma = " << std::sqrt(variance);
}

}  // namespace
}  // namespace granclock::md
