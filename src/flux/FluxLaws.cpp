#include "flux/FluxLaws.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>

#include "core/ConfigKeys.hpp"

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

namespace {

// The table's cell must be the run's: the fluxes depend on every one of these keys.
void check_same_cell(const FluxSurfaceTable& table, const Config& cfg) {
  for (const auto& [key, value] : table.cell) {
    const std::string mine = format_value(find_key(key)->get(cfg));
    if (mine != value)
      throw ConfigError(
          fmt::format("config key '{}': flux.law = \"measured\" uses flux surfaces measured with {} = {} "
                      "(got {}; allowed: {}, or measure a table with 'granclock flux-surface' and "
                      "name it in flux.surface_file)",
                      key, key, value, mine, value));
  }
}

}  // namespace

MeasuredFluxLaw::MeasuredFluxLaw(const Config& cfg) {
  const FluxSurfaceTable& table = flux_surface_for(cfg);
  check_same_cell(table, cfg);
  const std::vector<double> v = table.v_primes();
  const double vp = cfg.drive.v_prime;
  constexpr double kSame = 1e-9;
  if (v.empty())
    throw ConfigError(
        fmt::format("config key 'flux.surface_file': flux.law = \"measured\" needs a table of probes, and "
                    "'{}' holds none (measure one with 'granclock flux-surface')",
                    cfg.flux.surface_file.empty() ? "the built-in table" : cfg.flux.surface_file));
  if (vp < v.front() - kSame || vp > v.back() + kSame)
    throw ConfigError(
        fmt::format("config key 'drive.v_prime': flux.law = \"measured\" has flux surfaces for v' in "
                    "[{}, {}] (got {}; allowed: [{}, {}])",
                    v.front(), v.back(), vp, v.front(), v.back()));
  std::size_t hi = 0;
  while (hi + 1 < v.size() && v[hi] < vp - kSame) ++hi;
  const std::size_t lo = (std::abs(v[hi] - vp) <= kSame || hi == 0) ? hi : hi - 1;
  w_ = lo == hi ? 0.0 : (vp - v[lo]) / (v[hi] - v[lo]);
  for (int b = 0; b < 2; ++b) {
    const double at = v[b == 0 ? lo : hi];
    std::vector<FluxSurfaceRow> rows;
    int max_l = 0, max_h = 0, max_n = 0;
    for (const auto& r : table.rows) {
      if (std::abs(r.v_prime - at) > kSame) continue;
      rows.push_back(r);
      max_l = std::max(max_l, r.n_light);
      max_h = std::max(max_h, r.n_heavy);
      max_n = std::max(max_n, r.n_light + r.n_heavy);
    }
    if (cfg.gas.N0 > max_n || cfg.gas.n_light() > max_l || cfg.gas.n_heavy() > max_h)
      throw ConfigError(fmt::format(
          "config key 'gas.N0': flux.law = \"measured\" has flux surfaces at v' = {} for compartments of up to {} "
          "spheres, {} light and {} heavy (got gas.N0 = {} with {} light and {} heavy; allowed: [1, {}] within those "
          "species counts)",
          at, max_n, max_l, max_h, cfg.gas.N0, cfg.gas.n_light(), cfg.gas.n_heavy(), max_n));
    for (int s = 0; s < 2; ++s) fit_[b][s] = fit_log_rate(rows, s, kDegree);
  }
}

double MeasuredFluxLaw::log_rate(int s, double Nl, double Nh) const {
  const double a = fit_[0][s].log_rate(Nl, Nh);
  return w_ == 0.0 ? a : (1 - w_) * a + w_ * fit_[1][s].log_rate(Nl, Nh);
}

std::pair<double, double> MeasuredFluxLaw::gradient(int s, double Nl, double Nh) const {
  const auto a = fit_[0][s].gradient(Nl, Nh);
  if (w_ == 0.0) return a;
  const auto b = fit_[1][s].gradient(Nl, Nh);
  return {(1 - w_) * a.first + w_ * b.first, (1 - w_) * a.second + w_ * b.second};
}

SpeciesPair MeasuredFluxLaw::flux(double Nl, double Nh) const {
  Nl = std::max(Nl, 0.0);
  Nh = std::max(Nh, 0.0);
  return {Nl * std::exp(log_rate(0, Nl, Nh)), Nh * std::exp(log_rate(1, Nl, Nh))};
}

FluxJacobian MeasuredFluxLaw::jacobian(double Nl, double Nh) const {
  Nl = std::max(Nl, 0.0);
  Nh = std::max(Nh, 0.0);
  // F_s = N_s rho_s: dF_s/dN_s = rho_s (1 + N_s dln rho_s/dN_s), dF_s/dN_o = F_s dln rho_s/dN_o.
  const double rl = std::exp(log_rate(0, Nl, Nh)), rh = std::exp(log_rate(1, Nl, Nh));
  const auto [gll, glh] = gradient(0, Nl, Nh);
  const auto [ghl, ghh] = gradient(1, Nl, Nh);
  return {rl * (1 + Nl * gll), Nl * rl * glh, Nh * rh * ghl, rh * (1 + Nh * ghh)};
}

FluxLaw make_flux_law(const Config& cfg) {
  if (cfg.flux.law == FluxLawKind::Eggers) return EggersFluxLaw(cfg);
  if (cfg.flux.law == FluxLawKind::Measured) return MeasuredFluxLaw(cfg);
  return PaperFluxLaw(cfg);
}

}  // namespace granclock::flux
