// Keys of the [md] section (see MdConfig.hpp). Kept beside the MD engine's parameters.
#include "core/ConfigKeys.hpp"
#include "core/KeyBuilders.hpp"

namespace granclock {

std::vector<KeySpec> md_config_keys() {
  using namespace keys;
  using C = Config;
  std::vector<KeySpec> k;
  k.push_back(real("md.t_c", &C::md, &MdConfig::t_c, "sqrt(r/g)",
                   "TC model: a collision within t_c of either sphere's previous one is elastic", non_negative()));
  k.push_back(real("md.T0", &C::md, &MdConfig::T0, "m_l g r", "initial granular temperature", positive()));
  k.push_back(choice("md.geometry", &C::md, &MdConfig::geometry,
                     "MD box: the compartment cell (floor, walls, gravity) or a fully periodic box (validation)",
                     {"cell", "periodic"}, {MdGeometry::Cell, MdGeometry::Periodic}));
  k.push_back(choice("md.floor", &C::md, &MdConfig::floor,
                     "cell floor: driven saw-tooth plate (u' = -e_w u + (1+e_w) V) or a fixed wall",
                     {"sawtooth", "fixed"}, {FloorKind::Sawtooth, FloorKind::Fixed}));
  k.push_back(real("md.g", &C::md, &MdConfig::g, "g", "gravitational acceleration along -z", non_negative()));
  k.push_back(real("md.Lz", &C::md, &MdConfig::Lz, "r", "periodic box: extent along z", closed(6.0, kInf)));
  k.push_back(real("md.phi", &C::md, &MdConfig::phi, "",
                   "periodic box: packing fraction of a cube (overrides cell.Lx, cell.Ly, md.Lz); 0 = off",
                   {0.0, 0.6, false, true}));
  k.push_back(real("md.init_phi", &C::md, &MdConfig::init_phi, "",
                   "cell: packing fraction of the slab at the floor of compartment 1 where spheres start",
                   {0.0, 0.35, true, false}));
  k.push_back(real("md.grid_height", &C::md, &MdConfig::grid_height, "r",
                   "cell: height covered by the cell grid (higher spheres share wrapped cells); 0 = up to the "
                   "highest sphere, re-planned at every re-basing as the gas moves; else at least 6",
                   closed(0.0, 1e6)));
  k.push_back(real("md.cell_size", &C::md, &MdConfig::cell_size, "r",
                   "smallest side of a neighbour-search cell (>= sigma = 2); larger cells mean fewer cell "
                   "transits and more neighbours per prediction (a speed knob only)",
                   closed(2.0, 1e3)));
  k.push_back(choice("md.cell_grading", &C::md, &MdConfig::cell_grading,
                     "cell: neighbour-search cells coarsened where the gas is dilute (planned from the density "
                     "profile at every re-basing) or md.cell_size everywhere (a speed knob only)",
                     {"density", "uniform"}, {CellGrading::Density, CellGrading::Uniform}));
  k.push_back(integer("md.max_cell_factor", &C::md, &MdConfig::max_cell_factor, "cells",
                      "graded grid: the coarsest neighbour-search cells are this many base cells wide and thick "
                      "(the largest power of two not above it is used; 1 = no coarsening; a speed knob only)",
                      closed(1, 16)));
  k.push_back(integer("md.check_every", &C::md, &MdConfig::check_every, "events",
                      "check every invariant (overlaps, walls, cells, queue) every this many events; 0 = never",
                      closed(0, 9e18)));
  k.push_back(real("md.rebase_interval", &C::md, &MdConfig::rebase_interval, "sqrt(r/g)",
                   "shift the time origin this often so long runs keep their time resolution", closed(1e-3, 1e6)));
  k.push_back(integer("md.rebase_events", &C::md, &MdConfig::rebase_events, "events",
                      "also re-base (every sphere synchronised, every event predicted afresh; the time origin "
                      "stays) every this many events: a stop (Ctrl-C, SIGTERM) takes effect at the next one, "
                      "within about a second however slowly simulated time runs; 0 = only every "
                      "md.rebase_interval",
                      closed(0, 9e18)));
  k.push_back(real("md.progress_interval", &C::md, &MdConfig::progress_interval, "s",
                   "wall-clock seconds between progress lines of 'granclock md' and 'granclock flux'; 0 = none",
                   non_negative()));
  k.push_back(
      integer("md.snapshot_every", &C::md, &MdConfig::snapshot_every, "samples",
              "'granclock md' writes DIR/snapshots/snapshot_<k>.xyz (extended XYZ: species, position, velocity, "
              "radius, mass, id of every sphere at sample k) every this many samples (run.dt_sample); 0 = never",
              closed(0, 1e12)));
  k.push_back(integer("md.checkpoint_every", &C::md, &MdConfig::checkpoint_every, "re-basings",
                      "'granclock md' writes DIR/checkpoint.bin every this many md.rebase_interval; a run "
                      "killed later continues from it, bit for bit, with 'granclock md --resume --out DIR'; 0 = never",
                      closed(0, 1e12)));
  k.push_back(real("md.profile_dz", &C::md, &MdConfig::profile_dz, "r",
                   "'granclock md': bin width in z of profiles.csv (time-averaged n_i(z), T_i(z) per compartment "
                   "and species, sampled every run.dt_sample after run.t_skip)",
                   closed(1e-3, 1e3)));
  return k;
}

}  // namespace granclock
