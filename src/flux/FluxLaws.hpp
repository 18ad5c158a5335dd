#pragma once
// Flux laws: the number of spheres of each species that leave a compartment per unit time through
// ONE window, as a function of the compartment's content (N_l, N_h). Each law is a small value
// type with the same three members (an evaluator in HOOMD's sense):
//   SpeciesPair flux(double Nl, double Nh) const;
//   FluxJacobian jacobian(double Nl, double Nh) const;   // dF_i/dN_j, analytic
//   double temperature(double Nl, double Nh) const;      // NaN where the law has none
// To add a law: write such a type, add it to FluxLaw below and to the flux.law key.
#include <array>
#include <cmath>
#include <limits>
#include <variant>

#include "core/Config.hpp"
#include "flux/EnergyBalance.hpp"
#include "flux/FluxSurface.hpp"

namespace granclock::flux {

struct SpeciesPair {
  double l = 0, h = 0;
};

struct FluxJacobian {  // d[row]/d[col]: ll = dF_l/dN_l, lh = dF_l/dN_h, ...
  double ll = 0, lh = 0, hl = 0, hh = 0;
};

// Paper Eq. (2) with the temperature of Eq. (3):
// F_i = (b N_i / Omega) sqrt(T / (2 pi m_i)) exp(-m_i g h / T) (1 - exp(-m_i g H / T)).
class PaperFluxLaw {
 public:
  // temperature_scale multiplies the temperature of Eq. (3): 1 is the paper's model; another value
  // is the model with a temperature measured elsewhere (e.g. the MD's T / Eq. (3) ratio).
  explicit PaperFluxLaw(const Config& cfg, double temperature_scale = 1.0);
  [[nodiscard]] SpeciesPair flux(double Nl, double Nh) const;
  [[nodiscard]] FluxJacobian jacobian(double Nl, double Nh) const;
  [[nodiscard]] double temperature(double Nl, double Nh) const {
    return temperature_scale_ * balance_.temperature(Nl, Nh);
  }
  [[nodiscard]] const EnergyBalance& balance() const { return balance_; }
  // Eq. (2) per sphere of mass m at a given temperature T (e.g. one measured in the MD).
  [[nodiscard]] double per_sphere(double m, double T) const;

 private:
  [[nodiscard]] double dlog_per_sphere_dT(double m, double T) const;  // d ln(per_sphere) / dT
  EnergyBalance balance_;
  double b_over_omega_, h_, H_;
  double temperature_scale_;
};

// Eggers (1999): F(n) = A n^2 exp(-B n^2) per window, n = N / N0 the fraction of all spheres in
// the compartment, F in fractions of N0 per unit time. Species leave in proportion to their share
// (F_i = N0 F(n) N_i / N), so for a single species it is exactly Eggers' law.
class EggersFluxLaw {
 public:
  explicit EggersFluxLaw(const Config& cfg);
  EggersFluxLaw(double A, double B, double N0) : A_(A), B_(B), N0_(N0) {}
  [[nodiscard]] SpeciesPair flux(double Nl, double Nh) const;
  [[nodiscard]] FluxJacobian jacobian(double Nl, double Nh) const;
  [[nodiscard]] double temperature(double, double) const { return std::numeric_limits<double>::quiet_NaN(); }
  [[nodiscard]] double F(double n) const { return A_ * n * n * std::exp(-B_ * n * n); }
  [[nodiscard]] double dF(double n) const { return 2 * A_ * n * std::exp(-B_ * n * n) * (1 - B_ * n * n); }

 private:
  double A_, B_, N0_;
};

// flux.law = "measured" (MODEL.md §5.11): F_s = N_s exp(P_s(N_l, N_h)), P_s the Poisson fit (LogRateFit) of the
// MD's probe table (FluxSurface.hpp) at each measured v', linear in v' between two of them. Refuses
// (ConfigError) a configuration the table does not cover: other cell keys, v' outside the measured
// range, more spheres of a species than the probes held.
class MeasuredFluxLaw {
 public:
  // Degree 5: the light fluxes' deviance/dof is 2.4-4 (4-6.5 at degree 4; the noise floor is 1-2).
  static constexpr int kDegree = 5;
  explicit MeasuredFluxLaw(const Config& cfg);
  [[nodiscard]] SpeciesPair flux(double Nl, double Nh) const;
  [[nodiscard]] FluxJacobian jacobian(double Nl, double Nh) const;
  [[nodiscard]] double temperature(double, double) const { return std::numeric_limits<double>::quiet_NaN(); }
  // The fits of the measured v' at or below (0) and above (1) the run's, and the weight of the second.
  [[nodiscard]] const LogRateFit& fit(int bracket, int species) const { return fit_[bracket][species]; }
  [[nodiscard]] double upper_weight() const { return w_; }

 private:
  [[nodiscard]] double log_rate(int species, double Nl, double Nh) const;
  [[nodiscard]] std::pair<double, double> gradient(int species, double Nl, double Nh) const;
  std::array<std::array<LogRateFit, 2>, 2> fit_;  // [bracket][species]
  double w_ = 0;
};

using FluxLaw = std::variant<PaperFluxLaw, EggersFluxLaw, MeasuredFluxLaw>;
[[nodiscard]] FluxLaw make_flux_law(const Config& cfg);

}  // namespace granclock::flux
