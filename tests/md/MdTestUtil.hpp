#pragma once
// Helpers shared by the MD tests: configurations of the validation boxes.
#include "core/Config.hpp"
#include "md/MdSystem.hpp"

namespace granclock::md::testing {

// Elastic (or inelastic) hard spheres in a periodic cube of packing fraction phi, g = 0.
inline Config periodic_config(int n, double phi, double e = 1.0, std::uint64_t seed = 1) {
  Config c;
  c.md.geometry = MdGeometry::Periodic;
  c.md.phi = phi;
  c.md.g = 0.0;
  c.md.T0 = 1.0;
  c.md.t_c = 0.0;
  c.cell.K = 1;
  c.gas.N0 = n;
  c.gas.phi_h = 0.0;
  c.gas.e = e;
  c.run.seed = seed;
  return c;
}

inline Simulation make_simulation(const Config& c) {
  return {make_setup(c), initial_state(c)};
}

}  // namespace granclock::md::testing
