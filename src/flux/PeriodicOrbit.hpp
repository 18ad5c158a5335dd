#pragma once
// Periodic orbits of an autonomous system (flux/Dynamics.hpp): found by Newton shooting, with their
// Floquet multipliers, and the Lyapunov spectrum of a trajectory (docs/MODEL.md §5.6).
//
// Shooting solves phi_T(z) = z for (z, T). The flow direction makes that system singular, so each
// Newton correction is held orthogonal to the flow at the current iterate (a moving Poincaré section):
//     [ M - I   f(phi_T(z)) ] [dz]   [ z - phi_T(z) ]
//     [ f(z)^T       0      ] [dT] = [      0       ],      M = d phi_T / dz (the monodromy matrix).
// At the solution the eigenvalues of M are the Floquet multipliers. One of them is 1 exactly (a shift
// along the orbit); the others decide stability: the orbit attracts when every one has |mu| < 1.
#include <complex>
#include <optional>
#include <vector>

#include "flux/Dynamics.hpp"

namespace granclock::flux {

struct OrbitGuess {
  Vec z;
  double T = 0;
};

// From z_start, runs t_transient and then looks, over t_search sampled every dt, for the first
// return through the hyperplane normal to the flow at the first sample, in the same direction and
// within a tenth of the trajectory's size. Empty when the trajectory settles (an equilibrium) or
// never returns.
[[nodiscard]] std::optional<OrbitGuess> guess_periodic_orbit(const AutonomousSystem& sys, const Vec& z_start,
                                                             double t_transient, double t_search, double dt);

struct ShootingOptions {
  double tolerance = 1e-10;  // |phi_T(z) - z| / |z| at convergence
  int max_iterations = 40;
  FlowTolerance flow{};
};

struct PeriodicOrbit {
  Vec z0;  // a point on the orbit
  double T = 0;
  bool converged = false;
  int iterations = 0;
  double residual = 0;                            // |phi_T(z0) - z0| / |z0|
  std::complex<double> trivial_multiplier{1, 0};  // the one nearest 1: its distance from 1 is the accuracy
  std::vector<std::complex<double>> multipliers;  // the others, |mu| descending
  [[nodiscard]] bool stable() const { return !multipliers.empty() && std::abs(multipliers.front()) < 1; }
  [[nodiscard]] double largest_multiplier() const { return multipliers.empty() ? 0 : std::abs(multipliers.front()); }
};

[[nodiscard]] PeriodicOrbit find_periodic_orbit(const AutonomousSystem& sys, const Vec& z_guess, double T_guess,
                                                const ShootingOptions& opt = {});

// The eigenvalues of a monodromy matrix, split into the trivial one (nearest 1) and the rest.
void split_multipliers(const Mat& M, PeriodicOrbit& orbit);

// States along the orbit at `samples` equal steps of time, starting at z0 (for its figure and size).
[[nodiscard]] std::vector<Vec> orbit_path(const AutonomousSystem& sys, const PeriodicOrbit& orbit, int samples = 400);

// Benettin's method: the tangent space carried along a trajectory and re-orthonormalised (QR) every
// t_renorm; exponent i is the time average of ln R_ii. The run after t_transient is cut into `blocks`
// equal blocks (after one more, dropped, in which the frame settles); the estimate is the mean over
// blocks and its error their standard error. On a
// periodic orbit the exponents are 0 (along the flow) and ln|mu_i| / T; a positive largest exponent
// means chaos.
struct LyapunovOptions {
  double t_transient = 0;
  double t_total = 0;  // after the transient
  double t_renorm = 0;
  int blocks = 20;
  FlowTolerance flow{1e-9, 1e-10};
};
struct LyapunovSpectrum {
  std::vector<double> exponents;  // in QR's column order: descending once converged
  std::vector<double> errors;     // standard errors over blocks
  double time = 0;                // averaging time
  int blocks = 0;
};
[[nodiscard]] LyapunovSpectrum lyapunov_spectrum(const AutonomousSystem& sys, const Vec& z_start,
                                                 const LyapunovOptions& opt);

}  // namespace granclock::flux
