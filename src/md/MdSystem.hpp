#pragma once
// From a Config to an engine: the box (compartment cell or periodic validation box), its walls,
// the initial state (MODEL.md §3: all spheres in compartment 1, exact heavy count, Maxwellian), and
// the compartment counts and temperatures of MODEL.md §4.
#include <cstdint>
#include <vector>

#include "core/Config.hpp"
#include "md/Simulation.hpp"
#include "md/geometry/CellWalls.hpp"

namespace granclock::md {

// Box lengths of the run: x spans K compartments (cell) or K slabs (periodic box).
struct BoxShape {
  double X = 0, Y = 0, Z = 0;  // Z: periodic length, or the grid height of the cell
  bool periodic_z = false;
  double compartment_length = 0;  // x extent of one compartment / slab
  int K = 1;
};
[[nodiscard]] BoxShape box_shape(const Config& cfg);

// The rules of a configuration that only the MD has (spheres of radius r = 1 must fit through the
// windows and between the walls, the cell grid must fit the box, a periodic box must not be denser
// than random sequential addition can fill); throws std::invalid_argument naming the key, its value
// and the allowed range.
void check_md_config(const Config& cfg);

// The cell's walls as the config sets them (geometry/CellWalls.hpp).
[[nodiscard]] CellShape cell_shape(const Config& cfg);

// The engine's setup: grid, gravity, rules, and the walls of cell_walls(cell_shape(cfg)).
[[nodiscard]] SimulationSetup make_setup(const Config& cfg);

// Random non-overlapping positions (random sequential addition), exactly round(phi_h N0) heavy
// spheres chosen at random, Maxwellian velocities at T0. Periodic box: whole box, zero momentum.
// Cell: a slab at the floor of compartment 1 of packing fraction md.init_phi. Philox, run.seed.
// Throws std::invalid_argument naming md.init_phi (or md.phi, gas.N0) when the spheres cannot be placed.
[[nodiscard]] std::vector<SphereInit> initial_state(const Config& cfg);

// Per compartment: light and heavy counts and granular temperature (NaN when empty).
struct CompartmentSample {
  std::vector<double> Nl, Nh, T;
};
[[nodiscard]] CompartmentSample sample_compartments(const Simulation& sim, const BoxShape& box);
[[nodiscard]] int compartment_of(double x, const BoxShape& box);

}  // namespace granclock::md
