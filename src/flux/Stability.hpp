#pragma once
// Linear stability of the homogeneous state N_{i,s} = N_i0 / K and the linear-noise
// (Ornstein-Uhlenbeck) covariance around it; exact bifurcation points of Eggers' law.
#include <complex>
#include <string>
#include <vector>

#include "core/Config.hpp"
#include "flux/FluxModel.hpp"

namespace granclock::flux {

struct StabilityMode {
  int j;                            // Laplacian mode index (1..K-1; 0 is conservation)
  double laplacian_eigenvalue;      // lambda_j
  std::complex<double> eigenvalue;  // of the system Jacobian J = -(L (x) G)
};

struct StabilityReport {
  double Nl, Nh;                     // homogeneous content of one compartment
  double T;                          // its temperature (NaN for laws without one)
  FluxJacobian G;                    // dF_i/dN_j at the homogeneous state (includes dT/dN)
  std::vector<StabilityMode> modes;  // two per Laplacian mode j >= 1
  double growth_rate;                // max Re over the modes
  bool oscillatory;                  // the fastest-growing mode has Im != 0
  double onset_period;               // 2 pi / |Im| of that mode (0 if real)
  std::string prediction;            // "stable", "clustering" or "oscillation"
};

[[nodiscard]] StabilityReport homogeneous_stability(const Config& cfg);

// Jacobian of the full right-hand side (2K x 2K, row-major) by central differences.
[[nodiscard]] std::vector<double> numeric_jacobian(const Config& cfg, const State& y, double rel_step = 1e-6);

// Stationary covariance of (N_l,s, N_h,s) for s = 1..K-1 (the last compartment is fixed by
// conservation) under the linear-noise approximation at the homogeneous state: J C + C J^T + D = 0.
// Returned row-major, dimension 2(K-1), ordered [l_1..l_{K-1}, h_1..h_{K-1}]. Requires a stable state.
[[nodiscard]] std::vector<double> linear_noise_covariance(const Config& cfg);

// Eggers' law on K compartments: the homogeneous state loses stability at F'(1/K) = 0, B = K^2.
[[nodiscard]] inline double eggers_homogeneous_critical_B(int K) {
  return double(K) * K;
}
// Saddle-node where the one-cluster state (n1, n2 = (1-n1)/(K-1) elsewhere) appears on a ring:
// F(n1) = F(n2) and F'(n1) + F'(n2)/(K-1) = 0, i.e. the minimum over n1 of
// B(n1) = 2 ln(n1/n2) / (n1^2 - n2^2). Independent of A.
struct SaddleNode {
  double B, n1, n2;
};
[[nodiscard]] SaddleNode eggers_one_cluster_saddle_node(int K);

// Dense linear solve (Gaussian elimination, partial pivoting), row-major n x n. Throws if singular.
[[nodiscard]] std::vector<double> solve_linear(std::vector<double> A, std::vector<double> b);

}  // namespace granclock::flux
