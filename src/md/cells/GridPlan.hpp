#pragma once
// The layer plan of the cell grid (CellGrid.hpp): how many base layers thick each z layer is (its
// cells as many base cells wide), chosen from the density profile of the spheres.
//
// Why: a driven granular gas is dense at the floor and dilute above. Cells of one interaction
// range are right where collisions are frequent (each collision re-scans the neighbourhood, whose
// volume grows as a^3), but far too small where the mean free path is many diameters: there a
// sphere crosses ~1.5 / a cell faces per unit path, each crossing an event. Per unit path length
// the cost of a cell side a at number density n is, with lambda the Enskog mean free path,
//
//   F(a) = 1.5 rho / a + 13.5 n a^2 + 54 n a^3 / lambda
//
// (face crossings at rho candidates' worth of fixed cost, each scanning the 9 entering cells; two
// full 27-cell predictions per collision), in units of one candidate examined. rho = the fixed
// cost of a transit over that of a candidate, and the other constants below, were tuned for this
// engine by paired timing runs (docs/PERFORMANCE.md). The plan only changes speed: any plan gives the same physics
// (the grid is exact for every plan).
#include <vector>

namespace granclock::md {

struct GridPlanShape {
  double area = 1.0;  // floor area (Lx Ly)
  // The floor is cut into this many equal compartments along x; a layer's density is that of its
  // densest compartment (a cluster in one compartment is where the events are, and its cells must
  // suit it, not the mean over the cell).
  int compartments = 1;
  double base_height = 2;  // thickness of a base layer
  int base_layers = 1;     // base layers covered (the grid height)
  double sigma = 2.0;      // sphere diameter
  double rho = 200.0;      // fixed cost of a cell transit in units of one candidate examined
  // Coarsest cells: this many base cells wide (a power of two). Factors are powers of two, and two
  // adjacent layers differ by at most a factor of two: a neighbourhood across planes then names at
  // most a few cells per axis (CellGrid's reach tables), and the grading is gradual.
  int max_factor = 16;
  // Coarser cells are taken where the model makes them cheaper by this factor at least: a change
  // of plane costs the layers next to it (their neighbourhoods take the slower cross-plane path).
  double coarsen_below = 0.8;
};

// Cost per unit path (units of one candidate) of cells k base layers wide at number density n.
[[nodiscard]] double cell_cost(int k, double n, const GridPlanShape& s);
// The power of two in [1, max_factor] that minimises cell_cost at number density n (a coarser one
// only where it costs less than coarsen_below times the finer one).
[[nodiscard]] int best_factor(double n, const GridPlanShape& s);
// Layer factors from the sphere heights (their sum covers s.base_layers): from the floor up, each
// layer as thick as the best factor for the densest base layer inside it allows, at most twice and
// at least half the layer below.
// compartment: each sphere's compartment (0-based, < s.compartments); empty = all in the first.
[[nodiscard]] std::vector<int> plan_layers(const std::vector<double>& heights, const GridPlanShape& s,
                                           const std::vector<int>& compartment = {});

}  // namespace granclock::md
