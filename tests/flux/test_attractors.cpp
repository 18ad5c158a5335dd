// The paper's flux model's attractors: two mirror-image cycles, none where the model settles, and
// the upper end of the stable cycle checked against plain integration on either side of it.
#include "flux/Attractors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/Clustering.hpp"
#include "core/ConfigKeys.hpp"
#include "flux/FluxRun.hpp"
#include "flux/Stability.hpp"
#include "io/Summary.hpp"
#include "test_systems.hpp"

using namespace granclock;
using namespace granclock::flux;

namespace {

// The state the deterministic model reaches from its start, by integration (not by the cycle tools).
std::string integrated_state(Config cfg, double v_prime) {
  cfg.drive.v_prime = v_prime;
  cfg.run.t_end = 4e5;
  cfg.run.t_skip = 2e5;
  cfg.run.dt_sample = 50;
  cfg.flux.integrator = IntegratorKind::Adaptive;
  const auto res = run_flux_model(cfg);
  return to_string(analysis::analyse_clustering(res.counts, clustering_params(cfg)).state);
}

}  // namespace

TEST(FluxAttractors, TwoCyclesOfOppositeDirectionAtTheDefaultPoint) {
  const Config cfg;  // phi_h = 0.2, v' = 0.85: OSC
  const auto a = find_flux_cycles(cfg);
  ASSERT_EQ(a.cycles.size(), 2U);
  EXPECT_NE(a.cycles[0].direction, a.cycles[1].direction);
  EXPECT_NEAR(a.cycles[0].orbit.T, a.cycles[1].orbit.T, 1e-7 * a.cycles[0].orbit.T);
  for (const auto& c : a.cycles) {
    EXPECT_TRUE(c.orbit.stable());
    EXPECT_GT(c.amplitude, 0.5);  // a cluster that moves: compartment 1 from nearly empty to most of the gas
    ASSERT_EQ(c.path.size(), 400U);
  }
}

TEST(FluxAttractors, NoCycleWhereTheModelSettles) {
  Config cfg;
  cfg.drive.v_prime = 0.6;  // ASY in the flux model
  const auto a = find_flux_cycles(cfg);
  EXPECT_TRUE(a.cycles.empty());
  EXPECT_EQ(a.notes.size(), 2U);
}

TEST(FluxAttractors, FamilyRejectsAKeyThatIsNotReal) {
  const Config cfg;
  EXPECT_THROW((void)flux_family(cfg, "cell.K"), ConfigError);
  EXPECT_THROW((void)flux_family(cfg, "no.such_key"), ConfigError);
  // phi_h moves spheres between the species continuously.
  const auto fam = flux_family(cfg, "gas.phi_h");
  const State y = expand_state(homogeneous_reduced_state(cfg), cfg.gas.n_light(), cfg.gas.n_heavy());
  EXPECT_EQ(fam(0.2).dim, 4);
  EXPECT_NE(fam(0.2).f(reduce_state(y)).norm(), fam(0.2001).f(reduce_state(y)).norm());
}

TEST(FluxAttractors, StableCycleEndsInAFoldOfCyclesThatIntegrationConfirms) {
  const Config cfg;
  const auto a = find_flux_cycles(cfg);
  ASSERT_FALSE(a.cycles.empty());
  const auto b = continue_flux_cycle(cfg, "drive.v_prime", 0.8, 1.2, a.cycles.front());
  EXPECT_EQ(b.upper.kind, "fold of cycles") << b.upper.evidence;
  const double p = b.upper.p;
  // Below the fold the model, integrated from its start, still oscillates; above it, it spreads.
  EXPECT_EQ(integrated_state(cfg, p - 0.005), "OSC");
  EXPECT_EQ(integrated_state(cfg, p + 0.005), "HOM");
}

TEST(FluxAttractors, EggersClusterStateFoundFromTheStartFoldsAtTheExactSaddleNode) {
  // continue_cluster_state scans down from B = 12, where the start settles on a cluster, and
  // follows it down through the saddle-node.
  const auto cb = continue_cluster_state(testsys::eggers_config(8), "flux.B", 5, 12, -1);
  EXPECT_DOUBLE_EQ(cb.p_found, 12.0) << cb.note;
  const auto sn = eggers_one_cluster_saddle_node(3);
  ASSERT_FALSE(std::isnan(cb.p_fold)) << cb.note;
  EXPECT_NEAR(cb.p_fold, sn.B, 1e-6);
  ASSERT_EQ(cb.fold_state.size(), 6U);
  const double N0 = testsys::eggers_config(8).gas.N0;
  double top = 0;
  for (int k = 0; k < 3; ++k) top = std::max(top, cb.fold_state[static_cast<std::size_t>(k)] / N0);
  EXPECT_NEAR(top, sn.n1, 1e-4);
  EXPECT_EQ(cb.branch.points.back().unstable, 1);  // past the fold: the saddle
  // Below the fold the start settles on no cluster: none is found scanning up from there.
  const auto none = continue_cluster_state(testsys::eggers_config(8), "flux.B", 1, 6, +1);
  EXPECT_TRUE(std::isnan(none.p_found)) << none.note;
}
