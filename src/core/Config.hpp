#pragma once
// The resolved configuration of one run: plain structs, filled and validated once at the edge
// (core/ConfigKeys + io/ConfigFile) and then passed by const reference to the physics.
// Defaults are those of docs/MODEL.md; units are those of docs/MODEL.md §1 (r = m_l = g = 1).
#include <cstdint>
#include <string>

#include "core/MdConfig.hpp"

namespace granclock {

struct CellConfig {
  int K = 3;                  // number of compartments
  bool cyclic = true;         // ring of compartments (x periodic) or a line with end walls
  double Lx = 60.0;           // compartment length along x [r]
  double Ly = 60.0;           // compartment width along y [r] (= wall width b)
  double window_h = 65.0;     // lower edge of the window slot [r]
  double window_H = 6.0;      // height of the window slot [r]
  double window_width = 0.0;  // horizontal extent of the window [r]; 0 means the full wall, Ly

  [[nodiscard]] double window_b() const { return window_width > 0.0 ? window_width : Ly; }
  [[nodiscard]] double area() const { return Lx * Ly; }
  [[nodiscard]] double perimeter() const { return 2.0 * (Lx + Ly); }
};

struct GasConfig {
  int N0 = 1600;            // total number of spheres
  double phi_h = 0.2;       // heavy fraction N_h0 / N0
  double mass_ratio = 8.0;  // m_h / m_l (m_l = 1)
  double e = 0.9;           // sphere-sphere restitution
  double e_wall = 0.9;      // restitution of every wall and of the floor

  [[nodiscard]] int n_heavy() const;
  [[nodiscard]] int n_light() const { return N0 - n_heavy(); }
  [[nodiscard]] double m_light() const { return 1.0; }
  [[nodiscard]] double m_heavy() const { return mass_ratio; }
};

struct DriveConfig {
  double v_prime = 0.85;  // normalised plate speed v / sqrt(4 g r); plate speed V = 2 v'
  [[nodiscard]] double plate_speed() const { return 2.0 * v_prime; }
};

struct RunConfig {
  double t_end = 200000.0;  // simulated time [sqrt(r/g)]
  double dt_sample = 50.0;  // interval between rows of counts.csv
  std::uint64_t seed = 1;   // master seed of every random stream
  double t_skip = 20000.0;  // transient excluded from the state analysis
};

enum class FluxLawKind { Paper, Eggers, Measured };
enum class IntegratorKind { RK4, Adaptive };

struct FluxConfig {
  FluxLawKind law = FluxLawKind::Paper;
  double A = 1.0;            // Eggers law amplitude (flux per unit time at n = 1)
  double B = 10.0;           // Eggers law exponent coefficient
  std::string surface_file;  // flux.law = measured: the probe table; "" = the one granclock ships
  IntegratorKind integrator = IntegratorKind::RK4;
  double dt = 0.5;                 // RK4 / Euler-Maruyama step; initial step of the adaptive one
  double rtol = 1e-9;              // adaptive integrator: relative tolerance
  double atol = 1e-9;              // adaptive integrator: absolute tolerance (particles)
  double noise_K = 0.0;            // noise amplitude K_i on every directed flux (0: deterministic)
  double initial_asymmetry = 1.0;  // light particles moved from compartment 1 to 2 at t = 0
};

struct AnalysisConfig {
  double f_c = 0.6;          // a cluster forms above this fraction (of all particles, or of a species)
  double f_dissolve = 0.45;  // ... and dissolves below this one (hysteresis, < f_c)
  double hom_tol = 0.1;      // HOM: time-mean of max_sigma f_sigma within hom_tol of 1/K
};

struct Config {
  CellConfig cell;
  GasConfig gas;
  DriveConfig drive;
  RunConfig run;
  FluxConfig flux;
  AnalysisConfig analysis;
  MdConfig md;
};

[[nodiscard]] std::string to_string(FluxLawKind k);
[[nodiscard]] std::string to_string(IntegratorKind k);

}  // namespace granclock
