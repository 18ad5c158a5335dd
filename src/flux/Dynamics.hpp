#pragma once
// The flux model as a dynamical system, for the tools that study its attractors (periodic orbits,
// Floquet multipliers, Lyapunov exponents, continuation: flux/PeriodicOrbit.hpp, flux/Continuation.hpp).
//
// Those tools see an autonomous ODE dz/dt = f(z) with its Jacobian and nothing else, so that they
// can be tested on systems with known answers (the Hopf normal form, Eggers' law). The flux model
// conserves the number of spheres of each species, so its 2K counts live on a (2K - 2)-dimensional
// plane; on it the model is written in reduced coordinates
//     z = [N_l,1 .. N_l,K-1, N_h,1 .. N_h,K-1],   N_s,K = N_s (total) - sum_{k<K} N_s,k,
// which removes the two trivial Floquet multipliers (and Lyapunov exponents) that conservation
// would add: every multiplier reported on z is one the dynamics chooses.
#include <Eigen/Dense>
#include <functional>

#include "core/Config.hpp"
#include "flux/FluxModel.hpp"

namespace granclock::flux {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

struct AutonomousSystem {
  int dim = 0;
  std::function<void(const Vec& z, Vec& dzdt)> rhs;
  std::function<void(const Vec& z, Mat& J)> jacobian;  // J(i, j) = d f_i / d z_j

  [[nodiscard]] Vec f(const Vec& z) const {
    Vec d(dim);
    rhs(z, d);
    return d;
  }
  [[nodiscard]] Mat J(const Vec& z) const {
    Mat m(dim, dim);
    jacobian(z, m);
    return m;
  }
};

// A system given by its right-hand side only: the Jacobian by central differences (step h |z_j|,
// at least h): about 1e-10 relative, for models without an analytic one and for tests.
[[nodiscard]] AutonomousSystem with_numeric_jacobian(int dim, const std::function<void(const Vec&, Vec&)>& rhs,
                                                     double h = 1e-6);

// The flux model of cfg (its law, graph and totals) in reduced coordinates, with the analytic
// Jacobian of the law (dF_i/dN_j, the temperature's dependence included).
[[nodiscard]] AutonomousSystem reduced_flux_system(const Config& cfg);
[[nodiscard]] AutonomousSystem reduced_flux_system(const FluxLaw& law, const CompartmentGraph& graph, double n_light,
                                                   double n_heavy);

// Between the full state y = [N_l,1..K, N_h,1..K] and z, for the totals (n_light, n_heavy).
[[nodiscard]] Vec reduce_state(const State& y);
[[nodiscard]] State expand_state(const Vec& z, double n_light, double n_heavy);

// The homogeneous state N_s,k = N_s / K in reduced coordinates.
[[nodiscard]] Vec homogeneous_reduced_state(const Config& cfg);

// Integration to high accuracy (Runge-Kutta-Fehlberg 7(8), step control on atol + rtol |z|).
struct FlowTolerance {
  double atol = 1e-11;
  double rtol = 1e-12;
};

// z(T) from z(0) = z0 along the flow.
[[nodiscard]] Vec flow(const AutonomousSystem& sys, const Vec& z0, double T, const FlowTolerance& tol = {});

// z(T) and the state-transition matrix Phi(T) = dz(T)/dz(0) (the variational equations
// dPhi/dt = J(z) Phi, Phi(0) = Q0; Q0 = identity when empty).
struct FlowWithTangent {
  Vec z;
  Mat Phi;
};
[[nodiscard]] FlowWithTangent flow_with_tangent(const AutonomousSystem& sys, const Vec& z0, double T,
                                                const Mat& Q0 = Mat(), const FlowTolerance& tol = {});

// z(T), Phi(T) and the sensitivity s(T) = dz(T)/dp of a flow that depends on a parameter p:
// ds/dt = J s + df/dp, s(0) = 0 (df/dp given as a function of z). Integrated with the orbit, it is
// as accurate as the flow, where differences of two flows at p +- h are not (near a homoclinic or
// SNIC end, T(p) bends too sharply for any h).
struct FlowWithSensitivity {
  Vec z;
  Mat Phi;
  Vec dz_dp;
};
[[nodiscard]] FlowWithSensitivity flow_with_sensitivity(const AutonomousSystem& sys, const Vec& z0, double T,
                                                        const std::function<void(const Vec& z, Vec& dfdp)>& dfdp,
                                                        const FlowTolerance& tol = {});

// Samples z(t) at t = 0, dt, 2 dt, ..., T (dense output of Dormand-Prince 5 at the tolerance given).
[[nodiscard]] std::vector<Vec> sample_trajectory(const AutonomousSystem& sys, const Vec& z0, double T, double dt,
                                                 const FlowTolerance& tol = {});

}  // namespace granclock::flux
