#pragma once
// Parameters of the event-driven MD engine only ([md] section). Shared cell/gas/drive/run keys
// live in Config.hpp. Owned by the MD engine; registered in core/MdConfigKeys.cpp.
#include <cstdint>

namespace granclock {

// What the MD box is: the compartment cell of docs/MODEL.md §2 (floor, walls, gravity), or a fully
// periodic box used to validate the engine against equilibrium kinetic theory.
enum class MdGeometry { Cell, Periodic };
// The floor of the cell: the driven saw-tooth plate of docs/MODEL.md §3, or a fixed wall with e_wall.
enum class FloorKind { Sawtooth, Fixed };
// The neighbour-search grid of the cell: cells coarsened where the gas is dilute (layer plan from
// the density profile at every re-basing), or one cell size everywhere. Speed only.
enum class CellGrading { Density, Uniform };

struct MdConfig {
  double t_c = 1e-5;  // TC model: a collision within t_c of a sphere's last one is elastic
  double T0 = 1.0;    // initial granular temperature (Maxwellian velocities)
  MdGeometry geometry = MdGeometry::Cell;
  FloorKind floor = FloorKind::Sawtooth;
  double g = 1.0;            // gravity (docs/MODEL.md §1 sets g = 1; 0 for validations)
  double Lz = 60.0;          // periodic box: extent along z
  double phi = 0.0;          // periodic box: > 0 makes it a cube of this packing fraction
  double init_phi = 0.2;     // cell: packing fraction of the slab the spheres start in
  double grid_height = 0.0;  // cell: height covered by the cell grid before it wraps in z; 0 = the gas's
  double cell_size = 2.0;    // smallest side of a grid cell; at least sigma = 2 (the interaction range)
  CellGrading cell_grading = CellGrading::Density;
  std::int64_t max_cell_factor = 16;     // graded grid: coarsest cells, in base cells (a power of two)
  std::int64_t check_every = 0;          // check all invariants every this many events (0: never)
  double rebase_interval = 64.0;         // re-base the time origin this often (time resolution)
  std::int64_t rebase_events = 1 << 18;  // and re-base (without moving the origin) every this many events
  double progress_interval = 2.0;        // wall-clock seconds between progress lines (0: none)
  std::int64_t snapshot_every = 0;       // granclock md: all spheres every this many samples (0: never)
  std::int64_t checkpoint_every = 100;   // granclock md: checkpoint every this many re-basings (0: never)
  double profile_dz = 0.5;               // granclock md: bin width of the profiles n_i(z), T_i(z)
};

}  // namespace granclock
