#pragma once
// Granular temperature of a compartment from the energy balance of docs/MODEL.md §5.3 (paper Eq. 3):
// with x = sqrt(T), alpha x^3 + (beta1 + beta2) x - gamma = 0. See docs/FLUX_MODEL.md for the
// derivation of each coefficient.
#include "core/Config.hpp"

namespace granclock::flux {

struct CompartmentGeometry {
  double area;       // Omega = Lx Ly
  double perimeter;  // P = 2 (Lx + Ly): vertical walls that dissipate
  double sigma;      // sphere diameter (2 r)
};

struct Species {
  double m_l, m_h;
};

struct EnergyBalanceCoefficients {
  double alpha;  // vertical-wall loss / x^3
  double beta1;  // sphere-sphere loss / x
  double beta2;  // floor-impact loss / x
  double gamma;  // saw-tooth floor input
};

struct EnergyBalance {
  CompartmentGeometry geom;
  Species m;
  double e;       // sphere-sphere restitution
  double e_wall;  // wall and floor restitution
  double g;       // gravity
  double V;       // plate speed (2 v')

  static EnergyBalance from(const Config& cfg);
  [[nodiscard]] EnergyBalanceCoefficients coefficients(double Nl, double Nh) const;
  // d(coefficient)/dN_l and d/dN_h (the coefficients are polynomials in N).
  [[nodiscard]] EnergyBalanceCoefficients d_dNl(double Nl, double Nh) const;
  [[nodiscard]] EnergyBalanceCoefficients d_dNh(double Nl, double Nh) const;
  // T (not sqrt T). Requires Nl + Nh > 0.
  [[nodiscard]] double temperature(double Nl, double Nh) const;
};

// The unique positive root of alpha x^3 + beta x - gamma = 0 (alpha >= 0, beta > 0, gamma > 0),
// by Cardano in a cancellation-free form, polished by Newton (monotone from above).
[[nodiscard]] double solve_energy_cubic(double alpha, double beta, double gamma);

}  // namespace granclock::flux
