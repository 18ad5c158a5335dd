// The flux model in reduced coordinates: same dynamics as FluxModel, analytic Jacobian, tangent flow.
#include "flux/Dynamics.hpp"

#include <gtest/gtest.h>

#include "core/ConfigKeys.hpp"

using namespace granclock;
using namespace granclock::flux;

namespace {

Config paper_config(double v_prime, double phi_h) {
  Config cfg;
  cfg.drive.v_prime = v_prime;
  cfg.gas.phi_h = phi_h;
  return cfg;
}

// A clustered, asymmetric state: every compartment differs, none is empty.
State uneven_state(const Config& cfg) {
  const double nl = cfg.gas.n_light(), nh = cfg.gas.n_heavy();
  return {0.6 * nl, 0.3 * nl, 0.1 * nl, 0.7 * nh, 0.2 * nh, 0.1 * nh};
}

}  // namespace

TEST(Dynamics, ReduceAndExpandAreInverseAndKeepTheTotals) {
  const Config cfg = paper_config(0.8, 0.2);
  const State y = uneven_state(cfg);
  const State back = expand_state(reduce_state(y), cfg.gas.n_light(), cfg.gas.n_heavy());
  ASSERT_EQ(back.size(), y.size());
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(back[i], y[i], 1e-12 * cfg.gas.N0);
}

TEST(Dynamics, ReducedRightHandSideIsTheFluxModelsOnTheKeptCompartments) {
  const Config cfg = paper_config(0.8, 0.2);
  const State y = uneven_state(cfg);
  State dy;
  FluxModel<PaperFluxLaw>(PaperFluxLaw(cfg), CompartmentGraph(3, true)).rhs(y, dy);
  const Vec dz = reduced_flux_system(cfg).f(reduce_state(y));
  EXPECT_DOUBLE_EQ(dz(0), dy[0]);
  EXPECT_DOUBLE_EQ(dz(1), dy[1]);
  EXPECT_DOUBLE_EQ(dz(2), dy[3]);
  EXPECT_DOUBLE_EQ(dz(3), dy[4]);
}

TEST(Dynamics, AnalyticJacobianMatchesCentralDifferencesForBothLaws) {
  for (const auto law : {FluxLawKind::Paper, FluxLawKind::Eggers}) {
    Config cfg = paper_config(0.7, 0.3);
    cfg.flux.law = law;
    const auto sys = reduced_flux_system(cfg);
    const auto numeric = with_numeric_jacobian(sys.dim, sys.rhs, 1e-5);
    const Vec z = reduce_state(uneven_state(cfg));
    const Mat Ja = sys.J(z), Jn = numeric.J(z);
    // Central differences of step h: error ~ h^2 |f'''| ~ 1e-9 of the entries' scale.
    EXPECT_LT((Ja - Jn).norm(), 1e-6 * Ja.norm()) << "law " << static_cast<int>(law) << "\n" << Ja << "\n" << Jn;
  }
}

TEST(Dynamics, TangentFlowIsTheDerivativeOfTheFlow) {
  const Config cfg = paper_config(0.8, 0.2);
  const auto sys = reduced_flux_system(cfg);
  const Vec z0 = reduce_state(uneven_state(cfg));
  const double T = 300;
  const auto ft = flow_with_tangent(sys, z0, T);
  EXPECT_LT((ft.z - flow(sys, z0, T)).norm(), 1e-8 * z0.norm());
  for (int j = 0; j < sys.dim; ++j) {
    Vec zp = z0, zm = z0;
    const double h = 1e-4 * std::abs(z0(j));  // small against that compartment, large against the flow error
    zp(j) += h;
    zm(j) -= h;
    const Vec column = (flow(sys, zp, T) - flow(sys, zm, T)) / (2 * h);
    EXPECT_LT((column - ft.Phi.col(j)).norm(), 1e-5 * std::max(1.0, ft.Phi.col(j).norm())) << "column " << j;
  }
}

TEST(Dynamics, FlowConservesEachSpeciesExactlyInFullCoordinates) {
  Config cfg = paper_config(0.8, 0.2);
  const auto sys = reduced_flux_system(cfg);
  const State y = expand_state(flow(sys, reduce_state(uneven_state(cfg)), 2000), cfg.gas.n_light(), cfg.gas.n_heavy());
  EXPECT_NEAR(y[0] + y[1] + y[2], cfg.gas.n_light(), 1e-9 * cfg.gas.N0);
  EXPECT_NEAR(y[3] + y[4] + y[5], cfg.gas.n_heavy(), 1e-9 * cfg.gas.N0);
  for (double v : y) EXPECT_GT(v, 0);
}
