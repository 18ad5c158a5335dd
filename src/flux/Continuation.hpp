#pragma once
// Numerical continuation of equilibria and periodic orbits of a family of systems z' = f(z; p)
// (flux/Dynamics.hpp), and the bifurcations met on the way (docs/MODEL.md §5.6).
//
// Pseudo-arclength continuation: from a solution (x_k, p_k) with unit tangent t_k, predict
// (x, p) = (x_k, p_k) + ds t_k and correct by Newton on [G(x, p) = 0, t_k . ((x, p) - prediction) = 0],
// so that the branch is followed through folds (where p turns back). x is the equilibrium itself, or
// (z0, T) of an orbit with the shooting equations of flux/PeriodicOrbit.hpp (the section is the
// hyperplane through the previous orbit's z0, normal to its flow). Distances use x / x_scale, so that
// a step mixes the state and p in comparable units.
//
// Events between two accepted points, each located by bisection on the step to a tenth of a
// millionth of it:
//   - fold: the tangent's p component changes sign (a saddle-node of equilibria, or of cycles);
//   - stability change: the number of unstable eigenvalues (Re > 0) or multipliers (|mu| > 1) changes;
//     at equilibria a complex pair crossing is a Hopf point, a real one a branch point; on cycles a
//     multiplier at +1 a branch point of cycles, at -1 a period doubling, a complex pair a torus.
// A cycle branch also ends when its period exceeds period_max (a homoclinic or SNIC end: the caller
// tells them apart by the equilibria there) or its size falls below size_min (it shrinks to a Hopf point).
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "flux/PeriodicOrbit.hpp"

namespace granclock::flux {

using SystemFamily = std::function<AutonomousSystem(double p)>;

struct ContinuationOptions {
  double p_min = -1e300, p_max = 1e300;
  double x_scale = 1;  // typical size of the state (e.g. N0)
  double ds = 0.01;    // first step, in scaled units
  double ds_min = 1e-7, ds_max = 0.05;
  int max_points = 400;
  double tolerance = 1e-10;     // Newton: |G| / x_scale, or the correction in scaled units
  double period_max = 1e300;    // cycles: stop when T exceeds this
  double size_min = 0;          // cycles: stop when the orbit's size (x_scale units) falls below this
  int points_after_event = -1;  // stop this many points after the first event (-1: go on)
  FlowTolerance flow{};
};

struct BranchPoint {
  double p = 0;
  Vec x;                                       // the equilibrium, or z0 of the orbit
  double T = 0;                                // period (cycles)
  double size = 0;                             // cycles: max over components of the peak-to-peak
  std::vector<std::complex<double>> spectrum;  // eigenvalues, or non-trivial multipliers (|mu| desc)
  int unstable = 0;                            // eigenvalues with Re > 0, multipliers with |mu| > 1
  double dp_ds = 0;                            // p component of the tangent
};

struct BifurcationEvent {
  std::string kind;  // "fold", "Hopf", "branch point", "period doubling", "torus", "branch point of cycles"
  BranchPoint at;
  std::complex<double> critical;  // the eigenvalue / multiplier that crossed (for a fold, the one nearest)
  std::size_t index = 0;          // between points[index - 1] and points[index]
};

// Told of every accepted point (for progress lines; it does not change the continuation).
using ContinuationProgress = std::function<void(const BranchPoint&)>;

struct Branch {
  std::vector<BranchPoint> points;
  std::vector<BifurcationEvent> events;
  std::string end;  // why the branch stopped: "p_max", "p_min", "period_max", "size_min", "max_points", "step",
                    // "after_event"
};

// An equilibrium near z by Newton (throws std::runtime_error when it does not converge).
[[nodiscard]] Vec find_equilibrium(const AutonomousSystem& sys, const Vec& z, double tolerance = 1e-12,
                                   int max_iterations = 50);

// direction +1 starts towards larger p.
[[nodiscard]] Branch continue_equilibria(const SystemFamily& family, double p0, const Vec& z0, int direction,
                                         const ContinuationOptions& opt, const ContinuationProgress& progress = {});
[[nodiscard]] Branch continue_cycles(const SystemFamily& family, double p0, const PeriodicOrbit& orbit, int direction,
                                     const ContinuationOptions& opt, const ContinuationProgress& progress = {});

// Near a period-divergence end: which law fits T(p) over the last points, homoclinic T = a - b ln|p - p_c|
// or saddle-node on an invariant circle (SNIC) T = a + b / sqrt|p - p_c| (p_c fitted for each).
struct PeriodDivergence {
  double p_c_log = 0, rms_log = 0;
  double p_c_sqrt = 0, rms_sqrt = 0;
  [[nodiscard]] bool sqrt_fits_better() const { return rms_sqrt < rms_log; }
};
[[nodiscard]] PeriodDivergence fit_period_divergence(const std::vector<BranchPoint>& tail);

}  // namespace granclock::flux
