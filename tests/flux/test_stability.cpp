// Linear stability and bifurcations: the system Jacobian's structure, Eggers' exact bifurcation
// points (homogeneous instability at F'(1/K) = 0 and the one-cluster saddle-node), and the
// linear-noise (Ornstein-Uhlenbeck) variance of the noisy model.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/Clustering.hpp"
#include "flux/FluxRun.hpp"
#include "flux/Stability.hpp"
#include "io/Summary.hpp"
#include "test_systems.hpp"

using namespace granclock;
using namespace granclock::flux;

TEST(Stability, SystemJacobianIsMinusLaplacianTimesFluxJacobian) {
  Config c;  // paper law at its defaults
  const auto r = homogeneous_stability(c);
  const int K = c.cell.K;
  State y(2 * K);
  for (int k = 0; k < K; ++k) {
    y[k] = r.Nl;
    y[K + k] = r.Nh;
  }
  const auto J = numeric_jacobian(c, y);
  const double G[2][2] = {{r.G.ll, r.G.lh}, {r.G.hl, r.G.hh}};
  const double scale = std::abs(r.G.ll) + std::abs(r.G.lh);
  for (int a = 0; a < 2 * K; ++a) {
    for (int b = 0; b < 2 * K; ++b) {
      const int sa = a / K, ka = a % K, sb = b / K, kb = b % K;
      const double L = ka == kb ? 2.0 : -1.0;  // K = 3 ring: everyone is a neighbour
      EXPECT_NEAR(J[a * 2 * K + b], -L * G[sa][sb], 1e-6 * scale) << a << "," << b;
    }
  }
}

TEST(EggersBifurcation, HomogeneousStateLosesStabilityWhereFPrimeVanishes) {
  for (int K : {2, 3, 5}) {
    for (bool cyclic : {true, false}) {
      const double Bc = eggers_homogeneous_critical_B(K);
      const EggersFluxLaw law(1, Bc, 1);
      EXPECT_NEAR(law.dF(1.0 / K), 0.0, 1e-15);
      EXPECT_EQ(homogeneous_stability(testsys::eggers_config(Bc * (1 - 1e-6), K, cyclic)).prediction, "stable");
      EXPECT_EQ(homogeneous_stability(testsys::eggers_config(Bc * (1 + 1e-6), K, cyclic)).prediction, "clustering");
      EXPECT_NEAR(homogeneous_stability(testsys::eggers_config(Bc, K, cyclic)).growth_rate, 0.0, 1e-12);
    }
  }
}

TEST(EggersBifurcation, SaddleNodeSatisfiesItsDefiningEquations) {
  const auto sn = eggers_one_cluster_saddle_node(3);
  const EggersFluxLaw law(1, sn.B, 1);
  EXPECT_NEAR(law.F(sn.n1), law.F(sn.n2), 1e-12);
  EXPECT_NEAR(law.dF(sn.n1) + law.dF(sn.n2) / 2, 0.0, 1e-6);
  EXPECT_GT(sn.n1, 1.0 / 3);
  EXPECT_LT(sn.B, 9.0);  // subcritical: the cluster exists before HOM loses stability
}

TEST(EggersBifurcation, RunsJustBelowAndAboveTheSaddleNode) {
  const auto sn = eggers_one_cluster_saddle_node(3);
  for (double rel : {-0.01, 0.01}) {
    Config c = testsys::eggers_config(sn.B * (1 + rel));
    c.run.t_end = 4000;
    c.run.dt_sample = 1;
    c.run.t_skip = 3000;
    c.flux.dt = 0.05;
    const auto r = run_flux_model(c);
    const auto s = analysis::analyse_clustering(r.counts, clustering_params(c));
    // Below: the cluster has no fixed point to land on and dissolves; above: it survives.
    EXPECT_EQ(analysis::to_string(s.state), rel < 0 ? "HOM" : "ASY") << "B = " << c.flux.B;
    if (rel > 0) {
      // Landed near the stable one-cluster branch, beyond the saddle-node's n1.
      const double n1 = r.counts.Nl.back()[0] / c.gas.N0;
      EXPECT_GT(n1, sn.n1);
    }
  }
}

TEST(LinearNoise, StationaryVarianceMatchesOrnsteinUhlenbeck) {
  Config c = testsys::eggers_config(2.0);  // strongly stable homogeneous state: relaxation rate ~ 1.2
  c.flux.noise_K = 2.8;
  c.flux.dt = 0.002;  // Euler-Maruyama bias on the variance ~ lambda dt / 2 ~ 0.1 %
  c.run.t_end = 20000;
  c.run.dt_sample = 0.5;
  c.run.t_skip = 0;
  // Start at the homogeneous state.
  c.flux.initial_asymmetry = 0;
  const auto cov = linear_noise_covariance(c);
  const double predicted = cov[0];
  ASSERT_GT(predicted, 0);
  // Simulate from the homogeneous state: all in compartment 1 would need a long transient.
  const auto r = [&] {
    Config hc = c;
    hc.run.t_end = c.run.t_end + 100;
    return run_flux_model(hc);
  }();
  const double mean = c.gas.N0 / 3.0;
  // Batch means of (N_1 - N0/K)^2 after the transient (t > 100): error from the spread of batches.
  const int batches = 40;
  std::vector<double> bm(batches, 0.0);
  std::vector<int> bn(batches, 0);
  std::size_t start = 0;
  while (r.counts.t[start] < 100) ++start;
  const std::size_t n = r.counts.size() - start;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = r.counts.Nl[start + i][0] - mean;
    const auto b = static_cast<int>(i * batches / n);
    bm[b] += d * d;
    ++bn[b];
  }
  double m = 0, m2 = 0;
  for (int b = 0; b < batches; ++b) {
    bm[b] /= bn[b];
    m += bm[b];
    m2 += bm[b] * bm[b];
  }
  m /= batches;
  const double err = std::sqrt((m2 / batches - m * m) / (batches - 1));
  RecordProperty("variance_sim", std::to_string(m));
  RecordProperty("variance_pred", std::to_string(predicted));
  std::printf("OU variance: simulated %.2f +- %.2f, linear-noise prediction %.2f\n", m, err, predicted);
  EXPECT_NEAR(m, predicted, 4 * err + 0.005 * predicted);
  EXPECT_LT(err, 0.05 * predicted);  // the test has the power to see a 20 % discrepancy
}

TEST(EggersBifurcation, SaddleNodeValueForThreeCompartments) {
  // Independent evaluation: scan B(n1) on a fine grid (documented in docs/FLUX_MODEL.md).
  double best = 1e300, at = 0;
  for (int i = 1; i < 200000; ++i) {
    const double n1 = 1.0 / 3 + (2.0 / 3) * i / 200000.0, n2 = (1 - n1) / 2;
    const double B = 2 * std::log(n1 / n2) / (n1 * n1 - n2 * n2);
    if (B < best) {
      best = B;
      at = n1;
    }
  }
  const auto sn = eggers_one_cluster_saddle_node(3);
  EXPECT_NEAR(sn.B, best, 1e-8);
  EXPECT_NEAR(sn.n1, at, 1e-4);
  EXPECT_NEAR(sn.B, 6.5527, 1e-4);
}
