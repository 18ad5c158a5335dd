#pragma once
// Small systems with exact or published answers, for the tests of the dynamical-systems tools.
#include <cmath>

#include "core/Config.hpp"
#include "flux/Dynamics.hpp"

namespace granclock::testsys {

using flux::AutonomousSystem;
using flux::Mat;
using flux::Vec;

// Eggers' law F(n) = A n^2 exp(-B n^2) (A = 1) on K compartments, one species, no initial asymmetry:
// its bifurcations are known exactly (flux/Stability.hpp).
inline Config eggers_config(double B, int K = 3, bool cyclic = true) {
  Config c;
  c.flux.law = FluxLawKind::Eggers;
  c.flux.A = 1.0;
  c.flux.B = B;
  c.cell.K = K;
  c.cell.cyclic = cyclic;
  c.gas.phi_h = 0.0;
  c.flux.initial_asymmetry = 0;
  return c;
}

// Supercritical Hopf normal form in the (x, y) plane and a decoupled axis w' = -lambda w: for mu > 0
// a cycle of radius sqrt(mu) and period 2 pi / omega with multipliers exp(-2 mu T), exp(-lambda T).
inline AutonomousSystem hopf_normal_form(double mu, double omega, double lambda) {
  AutonomousSystem s;
  s.dim = 3;
  s.rhs = [=](const Vec& z, Vec& d) {
    const double r2 = z(0) * z(0) + z(1) * z(1);
    d.resize(3);
    d << mu * z(0) - omega * z(1) - z(0) * r2, omega * z(0) + mu * z(1) - z(1) * r2, -lambda * z(2);
  };
  s.jacobian = [=](const Vec& z, Mat& J) {
    const double x = z(0), y = z(1), r2 = x * x + y * y;
    J.resize(3, 3);
    J << mu - r2 - 2 * x * x, -omega - 2 * x * y, 0, omega - 2 * x * y, mu - r2 - 2 * y * y, 0, 0, 0, -lambda;
  };
  return s;
}

// Lorenz (1963).
inline AutonomousSystem lorenz(double sigma, double rho, double beta) {
  AutonomousSystem s;
  s.dim = 3;
  s.rhs = [=](const Vec& z, Vec& d) {
    d.resize(3);
    d << sigma * (z(1) - z(0)), z(0) * (rho - z(2)) - z(1), z(0) * z(1) - beta * z(2);
  };
  s.jacobian = [=](const Vec& z, Mat& J) {
    J.resize(3, 3);
    J << -sigma, sigma, 0, rho - z(2), -1, -z(0), z(1), z(0), -beta;
  };
  return s;
}

// Subcritical Hopf with quintic saturation, r' = r (mu + r^2 - r^4), theta' = omega: cycles at
// r^2 = (1 +- sqrt(1 + 4 mu)) / 2, which meet in a fold of cycles at mu = -1/4, r^2 = 1/2; the
// equilibrium at 0 has a Hopf point at mu = 0.
inline AutonomousSystem subcritical_hopf(double mu, double omega) {
  return flux::with_numeric_jacobian(2, [=](const Vec& z, Vec& d) {
    const double r2 = z(0) * z(0) + z(1) * z(1), g = mu + r2 - r2 * r2;
    d.resize(2);
    d << g * z(0) - omega * z(1), omega * z(0) + g * z(1);
  });
}

// A saddle-node on an invariant circle: r' = r (1 - r^2), theta' = nu - sin(theta). For nu > 1 a
// cycle on r = 1 of period 2 pi / sqrt(nu^2 - 1); at nu = 1 a saddle-node pair of equilibria is born
// on the circle (a SNIC): the period diverges as 1 / sqrt(nu - 1).
inline AutonomousSystem snic(double nu) {
  return flux::with_numeric_jacobian(2, [=](const Vec& z, Vec& d) {
    const double r = std::hypot(z(0), z(1)), rdot_over_r = 1 - r * r, thdot = nu - z(1) / r;
    d.resize(2);
    d << rdot_over_r * z(0) - thdot * z(1), rdot_over_r * z(1) + thdot * z(0);
  });
}

}  // namespace granclock::testsys
