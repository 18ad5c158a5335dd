#include "flux/EnergyBalance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace granclock::flux {

using std::numbers::pi;

EnergyBalance EnergyBalance::from(const Config& c) {
  return EnergyBalance{{c.cell.area(), c.cell.perimeter(), 2.0},
                       {c.gas.m_light(), c.gas.m_heavy()},
                       c.gas.e,
                       c.gas.e_wall,
                       1.0,
                       c.drive.plate_speed()};
}

EnergyBalanceCoefficients EnergyBalance::coefficients(double Nl, double Nh) const {
  const double ml = m.m_l, mh = m.m_h, mu = ml * mh / (ml + mh);
  const double s2 = geom.sigma * geom.sigma;
  const double ew2 = 1.0 - e_wall * e_wall;
  EnergyBalanceCoefficients k{};
  k.gamma = 0.5 * e_wall * (1.0 + e_wall) * g * V * (ml * Nl + mh * Nh);
  k.beta1 = (1.0 - e * e) * s2 * g / geom.area *
            (std::sqrt(pi) * (Nl * Nl * std::sqrt(ml) + Nh * Nh * std::sqrt(mh)) +
             2.0 * std::sqrt(2.0 * pi) * Nl * Nh * std::sqrt(mu));
  k.beta2 = ew2 * g * (Nl * std::sqrt(ml / (2 * pi)) + Nh * std::sqrt(mh / (2 * pi)));
  k.alpha = ew2 * (geom.perimeter / geom.area) * (Nl / std::sqrt(2 * pi * ml) + Nh / std::sqrt(2 * pi * mh));
  return k;
}

EnergyBalanceCoefficients EnergyBalance::d_dNl(double Nl, double Nh) const {
  const double ml = m.m_l, mh = m.m_h, mu = ml * mh / (ml + mh);
  const double s2 = geom.sigma * geom.sigma;
  const double ew2 = 1.0 - e_wall * e_wall;
  EnergyBalanceCoefficients d{};
  d.gamma = 0.5 * e_wall * (1.0 + e_wall) * g * V * ml;
  d.beta1 = (1.0 - e * e) * s2 * g / geom.area *
            (std::sqrt(pi) * 2.0 * Nl * std::sqrt(ml) + 2.0 * std::sqrt(2.0 * pi) * Nh * std::sqrt(mu));
  d.beta2 = ew2 * g * std::sqrt(ml / (2 * pi));
  d.alpha = ew2 * (geom.perimeter / geom.area) / std::sqrt(2 * pi * ml);
  return d;
}

EnergyBalanceCoefficients EnergyBalance::d_dNh(double Nl, double Nh) const {
  // The coefficients are symmetric under (Nl, m_l) <-> (Nh, m_h).
  EnergyBalance swapped = *this;
  std::swap(swapped.m.m_l, swapped.m.m_h);
  return swapped.d_dNl(Nh, Nl);
}

double EnergyBalance::temperature(double Nl, double Nh) const {
  const auto k = coefficients(Nl, Nh);
  const double x = solve_energy_cubic(k.alpha, k.beta1 + k.beta2, k.gamma);
  return x * x;
}

double solve_energy_cubic(double alpha, double beta, double gamma) {
  if (gamma <= 0.0) return 0.0;
  const double upper_lin = gamma / beta;  // f(gamma/beta) = alpha (gamma/beta)^3 >= 0
  if (alpha <= 0.0) return upper_lin;
  const double upper_cub = std::cbrt(gamma / alpha);  // f = beta cbrt(gamma/alpha) > 0
  double x;
  const double p = beta / alpha, q = -gamma / alpha;
  const double disc = q * q / 4.0 + p * p * p / 27.0;
  if (std::isfinite(disc)) {
    // x = w - p/(3w) = (w^3 - (p/3w)^3) / (w^2 + p/3 + (p/3w)^2) = (-q) / (...): no cancellation.
    const double w = std::cbrt(-q / 2.0 + std::sqrt(disc));
    const double v = p / (3.0 * w);
    x = -q / (w * w + w * v + v * v);
  } else {
    x = std::min(upper_lin, upper_cub);
  }
  // Newton on a convex increasing f converges monotonically from any point above the root.
  x = std::min({x, upper_lin, upper_cub});
  for (int it = 0; it < 4; ++it) {
    const double f = (alpha * x * x + beta) * x - gamma;
    const double fp = 3.0 * alpha * x * x + beta;
    const double dx = f / fp;
    x -= dx;
    if (std::abs(dx) <= 1e-16 * x) break;
  }
  return x;
}

}  // namespace granclock::flux
