#include "flux/FluxLaws.hpp"

#include <numbers>

namespace granclock::flux {

using std::numbers::pi;

PaperFluxLaw::PaperFluxLaw(const Config& cfg, double temperature_scale)
    : balance_(EnergyBalance::from(cfg)),
      b_over_omega_(cfg.cell.window_b() / cfg.cell.area()),
      h_(cfg.cell.window_h),
      H_(cfg.cell.window_H),
      temperature_scale_(temperature_scale) {}

double PaperFluxLaw::per_sphere(double m, double T) const {
  const double g = balance_.g;
  return b_over_omega_ * std::sqrt(T / (2 * pi * m)) * std::exp(-m * g * h_ / T) * (-std::expm1(-m * g * H_ / T));
}

double PaperFluxLaw::dlog_per_sphere_dT(double m, double T) const {
  const double g = balance_.g, a = m * g * h_, b = m * g * H_;
  // d/dT ln[ sqrt(T) e^{-a/T} (1 - e^{-b/T}) ] = 1/(2T) + a/T^2 - (b/T^2) / (e^{b/T} - 1)
  return 0.5 / T + a / (T * T) - (b / (T * T)) / std::expm1(b / T);
}

SpeciesPair PaperFluxLaw::flux(double Nl, double Nh) const {
  Nl = std::max(Nl, 0.0);
  Nh = std::max(Nh, 0.0);
  if (Nl + Nh <= 0.0) return {};  // an empty compartment has no temperature and no flux
  const double T = temperature(Nl, Nh);
  return {Nl * per_sphere(balance_.m.m_l, T), Nh * per_sphere(balance_.m.m_h, T)};
}

FluxJacobian PaperFluxLaw::jacobian(double Nl, double Nh) const {
  if (Nl + Nh <= 0.0) return {};
  const auto k = balance_.coefficients(Nl, Nh);
  const double x = solve_energy_cubic(k.alpha, k.beta1 + k.beta2, k.gamma);
  const double T = temperature_scale_ * x * x;
  // Implicit differentiation of f(x; N) = alpha x^3 + beta x - gamma = 0.
  const double fx = 3 * k.alpha * x * x + k.beta1 + k.beta2;
  auto dT = [&](const EnergyBalanceCoefficients& d) {
    const double dx = -(d.alpha * x * x * x + (d.beta1 + d.beta2) * x - d.gamma) / fx;
    return temperature_scale_ * 2 * x * dx;
  };
  const double dT_dNl = dT(balance_.d_dNl(Nl, Nh)), dT_dNh = dT(balance_.d_dNh(Nl, Nh));
  const double ml = balance_.m.m_l, mh = balance_.m.m_h;
  const double fl = per_sphere(ml, T), fh = per_sphere(mh, T);
  const double Fl_T = Nl * fl * dlog_per_sphere_dT(ml, T), Fh_T = Nh * fh * dlog_per_sphere_dT(mh, T);
  return {fl + Fl_T * dT_dNl, Fl_T * dT_dNh, Fh_T * dT_dNl, fh + Fh_T * dT_dNh};
}

EggersFluxLaw::EggersFluxLaw(const Config& cfg) : A_(cfg.flux.A), B_(cfg.flux.B), N0_(cfg.gas.N0) {}

SpeciesPair EggersFluxLaw::flux(double Nl, double Nh) const {
  Nl = std::max(Nl, 0.0);
  Nh = std::max(Nh, 0.0);
  const double N = Nl + Nh;
  if (N <= 0.0) return {};
  const double total = N0_ * F(N / N0_);
  return {total * Nl / N, total * Nh / N};
}

FluxJacobian EggersFluxLaw::jacobian(double Nl, double Nh) const {
  const double N = Nl + Nh;
  if (N <= 0.0) return {};
  // F_i = N0 F(n) s_i with s_i = N_i/N: dF_i/dN_j = F'(n) s_i + N0 F(n) (delta_ij - s_i)/N.
  const double n = N / N0_, Fn = N0_ * F(n), dFn = dF(n);
  const double sl = Nl / N, sh = Nh / N;
  return {dFn * sl + Fn * (1 - sl) / N, dFn * sl - Fn * sl / N, dFn * sh - Fn * sh / N, dFn * sh + Fn * (1 - sh) / N};
}

FluxLaw make_flux_law(const Config& cfg) {
  if (cfg.flux.law == FluxLawKind::Eggers) return EggersFluxLaw(cfg);
  return PaperFluxLaw(cfg);
}

}  // namespace granclock::flux
