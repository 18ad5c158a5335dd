#pragma once
// The output layout of a run directory, declared as data in one place. Writers and readers take
// file names and column names from here; the README's table of them is checked against it.
#include <array>
#include <string>
#include <vector>

namespace granclock::layout {

struct OutputFile {
  const char* name;
  const char* content;
};

inline constexpr OutputFile kConfig{"config.toml", "resolved configuration: every key, defaults included"};
inline constexpr OutputFile kCounts{"counts.csv", "N_l, N_h and T per compartment, every run.dt_sample"};
inline constexpr OutputFile kSummary{"summary.json", "state, switches, clustering order, dwell times, run statistics"};
inline constexpr OutputFile kPlotScript{"counts.gp", "gnuplot script that draws counts.png / counts.svg"};
inline constexpr OutputFile kPlotPng{"counts.png", "paper Fig. 3 style: light (top) and heavy (bottom) counts vs time"};
inline constexpr OutputFile kPlotSvg{"counts.svg", "the same figure as SVG"};
// MD only.
inline constexpr OutputFile kCheckpoint{"checkpoint.bin",
                                        "MD state at the last checkpoint, while the run goes (granclock md --resume)"};
inline constexpr OutputFile kSnapshots{"snapshots",
                                       "MD: snapshot_<k>.xyz (extended XYZ) every md.snapshot_every samples"};

// An MD snapshot (snapshots/snapshot_<k>.xyz): extended XYZ, one frame per file, read by ASE
// (ase.io.read(f, format="extxyz")) and OVITO. Line 1: the number of spheres. Line 2:
//   Lattice="X 0 0 0 Y 0 0 0 Z" Properties=<snapshot_properties()> Time=<t> pbc="<a b c>"
// with the engine's box (sim.grid().extent: X = K Lx, Y = Ly, Z = the grid height of the cell or the
// periodic length; spheres may be above a cell's Z) and T/F per axis from sim.grid().periodic.
// Then one line per sphere, in the order of the initial state (id = its index there), columns as
// in kSnapshotColumns. Every real is written with %.17g, so it reads back bit for bit.
// Species labels: element symbols that ASE accepts and OVITO shows as type names, chosen only as
// a mnemonic (light / lead): "Li" = species 0 (light), "Pb" = species 1 (heavy). They say nothing
// of the mass: the `mass` column holds the sphere's mass (sim.mass, in units of m_l: 1 for light,
// gas.mass_ratio for heavy), and `radius` the sphere radius of the run (sim.setup().radius, the
// same for all spheres; 1 in the units of MODEL.md). ASE keeps
// `mass`, `velo`, `radius` and `id` as atoms.arrays["mass"] etc. (get_masses() gives the element
// masses of Li and Pb, get_velocities() zeros); OVITO maps them to Mass, Velocity, Radius and
// Particle Identifier.
struct SnapshotProperty {
  const char* name;  // the extended XYZ property name
  char type;         // S string, R real, I integer
  int columns;
};
inline constexpr std::array<SnapshotProperty, 6> kSnapshotColumns{{
    {"species", 'S', 1},  // kSpeciesLabels[species]
    {"pos", 'R', 3},      // x, y, z
    {"velo", 'R', 3},     // vx, vy, vz
    {"radius", 'R', 1},   // sim.setup().radius
    {"mass", 'R', 1},     // sim.mass(i)
    {"id", 'I', 1},       // index in the initial state
}};
// "species:S:1:pos:R:3:velo:R:3:radius:R:1:mass:R:1:id:I:1"
inline const std::string& snapshot_properties() {
  static const std::string p = [] {
    std::string s;
    for (const auto& c : kSnapshotColumns) {  // appends only (operator+ chains trip GCC 12's -Wrestrict)
      if (!s.empty()) s += ':';
      s.append(c.name).append(1, ':').append(1, c.type).append(1, ':').append(std::to_string(c.columns));
    }
    return s;
  }();
  return p;
}
// The label of species s (0 = light, 1 = heavy) in the species column.
inline constexpr std::array<const char*, 2> kSpeciesLabels{"Li", "Pb"};
inline std::string snapshot_name(long long sample) {
  return "snapshot_" + std::to_string(sample) + ".xyz";
}

// MD: every window crossing, appended as it happens (t, the sphere's id in the initial state, its
// species name, 1-based compartments, y and z of the centre on the partition plane; %.17g).
inline constexpr OutputFile kCrossings{"crossings.csv", "MD: every window crossing (t, id, species, from, to, y, z)"};
inline const std::vector<std::string>& crossing_columns() {
  static const std::vector<std::string> c{"t", "id", "species", "from", "to", "y", "z"};
  return c;
}
// MD: time-averaged profiles per compartment (1-based), species and z bin [z_lo, z_hi) of width
// md.profile_dz, from the samples at t >= run.t_skip: number density n (per unit volume: count /
// (samples Lx Ly dz)), granular temperature T = sum m v^2 / (3 count) (nan where empty), and the
// count summed over the samples.
inline constexpr OutputFile kProfiles{"profiles.csv", "MD: n_i(z), T_i(z) per compartment and species"};
inline const std::vector<std::string>& profile_columns() {
  static const std::vector<std::string> c{"compartment", "species", "z_lo", "z_hi", "n", "T", "count"};
  return c;
}
// Every file a run directory may hold, in the order of the README's table (test_output_layout
// checks that table against this list).
inline const std::vector<OutputFile>& run_files() {
  static const std::vector<OutputFile> files{kConfig,  kCounts,     kSummary,   kPlotScript, kPlotPng,
                                             kPlotSvg, kCheckpoint, kCrossings, kProfiles,   kSnapshots};
  return files;
}

// Species as named in crossings.csv and profiles.csv.
inline const char* species_name(int species) {
  return species == 0 ? "light" : "heavy";
}

// counts.csv header: t, Nl_1..Nl_K, Nh_1..Nh_K, T_1..T_K (1-based compartments).
inline std::vector<std::string> counts_columns(int K) {
  std::vector<std::string> c{"t"};
  for (const char* prefix : {"Nl_", "Nh_", "T_"})
    for (int k = 1; k <= K; ++k) c.push_back(prefix + std::to_string(k));
  return c;
}

}  // namespace granclock::layout
