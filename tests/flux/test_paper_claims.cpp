// The paper's flux-model claims (Fig. 3): deterministic oscillation in a fixed cyclic order whose
// direction is set by the initial asymmetry; with noise K = 2.8 the order becomes irregular.
#include <gtest/gtest.h>

#include "analysis/Clustering.hpp"
#include "flux/FluxRun.hpp"
#include "io/Summary.hpp"

using namespace granclock;

namespace {

analysis::ClusteringSummary run(double asymmetry, double noise, std::uint64_t seed = 1, double t_end = 200000) {
  Config c;  // phi_h = 0.2, v' = 0.85: inside the deterministic oscillating window [0.75, 0.925]
  c.flux.initial_asymmetry = asymmetry;
  c.flux.noise_K = noise;
  c.run.seed = seed;
  c.run.t_end = t_end;
  return analysis::analyse_clustering(flux::run_flux_model(c).counts, clustering_params(c));
}

}  // namespace

TEST(PaperClaims, DeterministicModelOscillatesInOneCyclicDirection) {
  for (double a : {1.0, -1.0}) {
    const auto s = run(a, 0.0);
    EXPECT_EQ(analysis::to_string(s.state), "OSC");
    EXPECT_GE(s.switches, 3);
    ASSERT_TRUE(s.reversal_fraction.has_value());
    EXPECT_EQ(*s.reversal_fraction, 0.0);
    // Sphere moved to compartment 2: the cluster travels 1 -> 2 -> 3 (+1); to compartment 3: -1.
    for (int step : s.steps) EXPECT_EQ(step, a > 0 ? +1 : -1);
  }
}

TEST(PaperClaims, NoiseMakesTheOrderIrregular) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto s = run(1.0, 2.8, seed, 400000);
    EXPECT_EQ(analysis::to_string(s.state), "OSC");
    ASSERT_GE(s.switches, 20) << "seed " << seed;
    // A random order reverses half the time; with >= 20 steps, 0.2..0.8 is beyond 3 sigma.
    ASSERT_TRUE(s.reversal_fraction.has_value());
    EXPECT_GT(*s.reversal_fraction, 0.2) << "seed " << seed;
    EXPECT_LT(*s.reversal_fraction, 0.8) << "seed " << seed;
  }
}

TEST(PaperClaims, OscillationThresholdFallsWithHeavyFraction) {
  // Lowest v' (on a 0.025 grid) at which the deterministic model oscillates, for phi_h = 0.1..0.3.
  auto threshold = [](double phi) {
    for (int step = 0; step < 32; ++step) {  // v' = 0.5, 0.525, ..., 1.275
      const double v = 0.5 + 0.025 * step;
      Config c;
      c.gas.phi_h = phi;
      c.drive.v_prime = v;
      const auto s = analysis::analyse_clustering(flux::run_flux_model(c).counts, clustering_params(c));
      if (s.state == analysis::State::OSC) return v;
    }
    return 99.0;
  };
  const double t1 = threshold(0.1), t2 = threshold(0.2), t3 = threshold(0.3);
  std::printf("OSC threshold v': phi_h=0.1: %.3f, 0.2: %.3f, 0.3: %.3f\n", t1, t2, t3);
  EXPECT_LT(t2, t1);
  EXPECT_LT(t3, t2);
  EXPECT_LT(t1, 1.3);
}

TEST(PaperClaims, NoOscillationAtLargeHeavyFraction) {
  for (double phi : {0.5, 0.6}) {
    for (int step = 0; step <= 24; ++step) {  // v' = 0.3, 0.35, ..., 1.5
      const double v = 0.3 + 0.05 * step;
      Config c;
      c.gas.phi_h = phi;
      c.drive.v_prime = v;
      const auto s = analysis::analyse_clustering(flux::run_flux_model(c).counts, clustering_params(c));
      EXPECT_NE(s.state, analysis::State::OSC) << "phi_h " << phi << " v' " << v;
    }
  }
}
