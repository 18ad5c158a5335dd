#include "md/MdSystem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "md/Random.hpp"

namespace granclock::md {

namespace {
constexpr double kRadius = 1.0;  // MODEL.md §1: lengths in sphere radii
constexpr std::uint64_t kStreamPositions = 1, kStreamSpecies = 2, kStreamVelocities = 3;
// md.grid_height = 0: the grid covers at least this height, and the gas (SimulationSetup::grid_covers_gas).
constexpr double kMinCoveredHeight = 32.0;
}  // namespace

BoxShape box_shape(const Config& cfg) {
  BoxShape b;
  b.K = cfg.cell.K;
  if (cfg.md.geometry == MdGeometry::Periodic) {
    if (cfg.md.phi > 0.0) {
      const double L = std::cbrt(cfg.gas.N0 * (4.0 / 3.0) * std::numbers::pi / cfg.md.phi);
      b.X = b.Y = b.Z = L;
    } else {
      b.X = cfg.cell.K * cfg.cell.Lx;
      b.Y = cfg.cell.Ly;
      b.Z = cfg.md.Lz;
    }
    b.periodic_z = true;
  } else {
    b.X = cfg.cell.K * cfg.cell.Lx;
    b.Y = cfg.cell.Ly;
    // 0: the grid follows the gas (SimulationSetup::grid_covers_gas) from a low minimum up.
    b.Z = cfg.md.grid_height > 0.0 ? cfg.md.grid_height : kMinCoveredHeight;
  }
  b.compartment_length = b.X / b.K;
  return b;
}

namespace {

// Random sequential addition jams at a packing fraction of about 0.383 (Torquato, Uche & Stillinger
// 2006): no periodic box denser than this can be filled by initial_state().
constexpr double kMaxPlacementPhi = 0.38;

// A rule of the MD, in the shape of the key table's messages: the key, why, the range it allows, the value.
[[noreturn]] void refuse(std::string_view key, std::string_view why, const std::string& allowed, double got) {
  throw std::invalid_argument(
      fmt::format("config key '{}': {}; must be in {} for the MD (got {})", key, why, allowed, got));
}

double sphere_volume() {
  return (4.0 / 3.0) * std::numbers::pi * kRadius * kRadius * kRadius;
}

}  // namespace

void check_md_config(const Config& cfg) {
  const double sigma = 2.0 * kRadius;
  const bool periodic = cfg.md.geometry == MdGeometry::Periodic;
  const bool cube = periodic && cfg.md.phi > 0.0;  // the box follows from gas.N0 and md.phi
  if (!periodic) {
    if (cfg.md.grid_height > 0.0 && cfg.md.grid_height < 3.0 * sigma) {
      refuse("md.grid_height", "a grid needs three layers of one sphere diameter at least",
             fmt::format("0 (the gas's height) or [{}, 1e6]", 3.0 * sigma), cfg.md.grid_height);
    }
    if (cfg.cell.window_H <= sigma) {
      refuse("cell.window_H", fmt::format("a sphere of diameter {} passes only a taller window", sigma),
             fmt::format("({}, inf)", sigma), cfg.cell.window_H);
    }
    if (cfg.cell.window_width > 0.0 && cfg.cell.window_width <= sigma) {
      refuse("cell.window_width", fmt::format("a sphere of diameter {} passes only a wider window", sigma),
             fmt::format("0 (the whole wall) or ({}, cell.Ly = {}]", sigma, cfg.cell.Ly), cfg.cell.window_width);
    }
    for (const auto& [key, L] : {std::pair{"cell.Lx", cfg.cell.Lx}, std::pair{"cell.Ly", cfg.cell.Ly}}) {
      if (L <= sigma) {
        refuse(key, fmt::format("a sphere of diameter {} needs room to move between the walls", sigma),
               fmt::format("({}, inf)", sigma), L);
      }
    }
  }
  // The neighbour-search grid (md::CellGrid): along x, whole cells per compartment, so every
  // compartment boundary is a cell face; along a periodic axis at least three cells.
  const BoxShape b = box_shape(cfg);
  const double cell = std::max(sigma, cfg.md.cell_size);
  const bool periodic_x = periodic || cfg.cell.cyclic;
  // (In doubles: a huge box must not overflow an int here; the grid refuses its size itself.)
  const double cells_per_compartment = std::floor(std::floor(b.X / cell) / b.K);
  const int need = periodic_x ? (3 + b.K - 1) / b.K : 1;  // cells per compartment
  const bool y_short = periodic && std::floor(b.Y / cell) < 3, z_short = periodic && std::floor(b.Z / cell) < 3;
  if (cube && (cells_per_compartment < need || y_short || z_short)) {
    const double side = b.K * need * cell;  // the smallest cube the grid takes
    refuse("md.phi",
           fmt::format("the periodic cube of gas.N0 = {} spheres is then {:.6g} wide, narrower than the {:.6g} the "
                       "cell grid needs (cell.K = {} compartments of {} x md.cell_size = {})",
                       cfg.gas.N0, b.X, side, b.K, need, cell),
           fmt::format("(0, {:.6g}]", cfg.gas.N0 * sphere_volume() / (side * side * side)), cfg.md.phi);
  }
  if (cells_per_compartment < need) {
    refuse("cell.Lx",
           need == 1 ? fmt::format("a compartment must hold a neighbour-search cell of md.cell_size = {}", cell)
                     : fmt::format("a compartment must hold {} neighbour-search cells of md.cell_size = {} (a "
                                   "periodic x needs 3 cells, whole cells per compartment, cell.K = {})",
                                   need, cell, b.K),
           fmt::format("[{}, inf)", need * cell), cfg.cell.Lx);
  }
  if (y_short) {
    refuse("cell.Ly", fmt::format("the periodic box needs 3 neighbour-search cells of md.cell_size = {} along y", cell),
           fmt::format("[{}, inf)", 3 * cell), cfg.cell.Ly);
  }
  if (z_short) {
    refuse("md.Lz", fmt::format("the periodic box needs 3 neighbour-search cells of md.cell_size = {} along z", cell),
           fmt::format("[{}, inf)", 3 * cell), cfg.md.Lz);
  }
  if (periodic) {
    const double box_phi = cfg.gas.N0 * sphere_volume() / (b.X * b.Y * b.Z);
    if (cube && cfg.md.phi > kMaxPlacementPhi) {
      refuse("md.phi", "random sequential addition cannot place spheres this densely",
             fmt::format("(0, {}]", kMaxPlacementPhi), cfg.md.phi);
    }
    if (!cube && box_phi > kMaxPlacementPhi) {
      refuse("gas.N0",
             fmt::format("the periodic box of {} x {} x {} would have a packing fraction of {:.3g}, more than random "
                         "sequential addition reaches ({})",
                         b.X, b.Y, b.Z, box_phi, kMaxPlacementPhi),
             fmt::format("[1, {}]", std::floor(kMaxPlacementPhi * b.X * b.Y * b.Z / sphere_volume())), cfg.gas.N0);
    }
  }
}

CellShape cell_shape(const Config& cfg) {
  CellShape c;
  c.K = cfg.cell.K;
  c.cyclic = cfg.cell.cyclic;
  c.Lx = cfg.cell.Lx;
  c.Ly = cfg.cell.Ly;
  c.window_h = cfg.cell.window_h;
  c.window_H = cfg.cell.window_H;
  c.window_width = cfg.cell.window_width;
  return c;
}

SimulationSetup make_setup(const Config& cfg) {
  check_md_config(cfg);
  const BoxShape b = box_shape(cfg);
  SimulationSetup s;
  s.radius = kRadius;
  s.g = cfg.md.g;
  s.pair_rule = InelasticSpheres{cfg.gas.e, cfg.md.t_c};
  s.check_every = cfg.md.check_every;
  s.rebase_interval = cfg.md.rebase_interval;
  s.sync_events = static_cast<std::uint64_t>(cfg.md.rebase_events);
  s.grid_covers_gas = cfg.md.grid_height == 0.0;
  s.min_cell = cfg.md.cell_size;
  s.graded_grid = cfg.md.cell_grading == CellGrading::Density;
  s.max_cell_factor = static_cast<int>(cfg.md.max_cell_factor);
  s.extent = {b.X, b.Y, b.Z};
  s.compartments = b.K;
  if (cfg.md.geometry == MdGeometry::Periodic) {
    for (double L : s.extent)
      if (L < 6.0 * kRadius) throw std::invalid_argument("periodic box: every side must be at least 3 diameters");
    s.periodic = {true, true, true};
    return s;
  }
  s.periodic = {cfg.cell.cyclic, false, false};
  s.container =
      cell_walls(cell_shape(cfg), {cfg.gas.e_wall, cfg.md.floor == FloorKind::Sawtooth, cfg.drive.plate_speed()});
  return s;
}

namespace {

// Random sequential addition gave up: too dense a start for this box. A bad input (the key to
// change, its value and what would help), not a failure of the run.
std::invalid_argument placement_failure(const Config& cfg, int placed) {
  const int n = cfg.gas.N0;
  if (cfg.md.geometry == MdGeometry::Periodic) {
    const bool cube = cfg.md.phi > 0.0;
    return std::invalid_argument(fmt::format(
        "config key '{}': random sequential addition placed only {} of gas.N0 = {} non-overlapping spheres in the "
        "periodic box; must be lower (allowed: {}) (got {})",
        cube ? "md.phi" : "gas.N0", placed, n, cube ? fmt::format("(0, {})", cfg.md.phi) : fmt::format("[1, {})", n),
        cube ? cfg.md.phi : n));
  }
  return std::invalid_argument(fmt::format(
      "config key 'md.init_phi': random sequential addition placed only {} of gas.N0 = {} non-overlapping spheres in "
      "the starting slab on the {} x {} floor of compartment 1; must be lower (allowed: (0, {})), or gas.N0 smaller, "
      "or cell.Lx, cell.Ly larger (got {})",
      placed, n, cfg.cell.Lx, cfg.cell.Ly, cfg.md.init_phi, cfg.md.init_phi));
}

}  // namespace

namespace {

// Where the centres of the initial state go: the whole periodic box, or a slab of packing fraction
// md.init_phi on the floor of compartment 1.
struct PlacementRegion {
  double lo[3], hi[3];
};

PlacementRegion placement_region(const Config& cfg, const BoxShape& b) {
  const double r = kRadius, sigma = 2.0 * r;
  PlacementRegion g{};
  if (cfg.md.geometry == MdGeometry::Periodic) {
    g.hi[0] = b.X, g.hi[1] = b.Y, g.hi[2] = b.Z;
    return g;
  }
  g.lo[0] = r, g.hi[0] = b.compartment_length - r;
  g.lo[1] = r, g.hi[1] = b.Y - r;
  const double area = (g.hi[0] - g.lo[0] + sigma) * (g.hi[1] - g.lo[1] + sigma);
  const double height = cfg.gas.N0 * (4.0 / 3.0) * std::numbers::pi * r * r * r / (cfg.md.init_phi * area);
  g.lo[2] = r, g.hi[2] = r + std::max(height, sigma);
  return g;
}

// Random sequential addition: a hash grid of cells of one diameter over the region, so that a
// trial centre is compared with the spheres of its 27 cells only (minimum images when periodic).
class SequentialAddition {
 public:
  SequentialAddition(const PlacementRegion& g, const BoxShape& b, bool periodic) : g_(g), periodic_(periodic) {
    for (int d = 0; d < 3; ++d) {
      nc_[d] = std::max(1, static_cast<int>((g.hi[d] - g.lo[d]) / kSigma));
      cs_[d] = (g.hi[d] - g.lo[d]) / nc_[d];
    }
    L_[0] = b.X, L_[1] = b.Y, L_[2] = b.Z;
    cells_.resize(static_cast<std::size_t>(nc_[0]) * nc_[1] * nc_[2]);
  }

  [[nodiscard]] bool fits(const double p[3], const std::vector<SphereInit>& placed) const {
    int c[3];
    for (int d = 0; d < 3; ++d) c[d] = coord(d, p[d]);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz)
          if (!fits_in_cell({c[0] + dx, c[1] + dy, c[2] + dz}, p, placed)) return false;
      }
    }
    return true;
  }

  void add(int i, const double p[3]) { cells_[index({coord(0, p[0]), coord(1, p[1]), coord(2, p[2])})].push_back(i); }

 private:
  static constexpr double kSigma = 2.0 * kRadius;
  [[nodiscard]] int coord(int d, double q) const {
    return std::clamp(static_cast<int>((q - g_.lo[d]) / cs_[d]), 0, nc_[d] - 1);
  }
  [[nodiscard]] std::size_t index(const std::array<int, 3>& q) const {
    return (static_cast<std::size_t>(q[2]) * nc_[1] + q[1]) * nc_[0] + q[0];
  }
  // No sphere of cell q (wrapped when periodic; outside a bounded region: none) overlaps p.
  [[nodiscard]] bool fits_in_cell(std::array<int, 3> q, const double p[3],
                                  const std::vector<SphereInit>& placed) const {
    for (int d = 0; d < 3; ++d) {
      if (periodic_) {
        q[d] = (q[d] + nc_[d]) % nc_[d];
      } else if (q[d] < 0 || q[d] >= nc_[d]) {
        return true;
      }
    }
    for (int j : cells_[index(q)]) {
      double dr[3] = {placed[j].x - p[0], placed[j].y - p[1], placed[j].z - p[2]};
      if (periodic_)
        for (int d = 0; d < 3; ++d) dr[d] -= L_[d] * std::round(dr[d] / L_[d]);
      if (dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2] < kSigma * kSigma) return false;
    }
    return true;
  }

  PlacementRegion g_;
  bool periodic_;
  int nc_[3];
  double cs_[3], L_[3];
  std::vector<std::vector<int>> cells_;
};

// Exactly round(phi_h N0) heavy spheres, chosen by a Fisher-Yates shuffle.
void assign_species(const Config& cfg, std::vector<SphereInit>& out) {
  const int n = static_cast<int>(out.size());
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[i] = i;
  PhiloxStream pick(cfg.run.seed, kStreamSpecies);
  for (int i = n - 1; i > 0; --i) {
    const auto j = static_cast<int>(pick.next_u64() % static_cast<std::uint64_t>(i + 1));
    std::swap(order[i], order[j]);
  }
  const int nh = cfg.gas.n_heavy();
  for (int k = 0; k < n; ++k) {
    auto& s = out[order[k]];
    s.species = k < nh ? 1 : 0;
    s.mass = k < nh ? cfg.gas.m_heavy() : cfg.gas.m_light();
  }
}

// Maxwellian velocities at T0; in a periodic box with zero total momentum and exactly
// T0 = sum m v^2 / (3 N).
void maxwellian_velocities(const Config& cfg, std::vector<SphereInit>& out) {
  PhiloxStream vel(cfg.run.seed, kStreamVelocities);
  for (auto& s : out) {
    const double w = std::sqrt(cfg.md.T0 / s.mass);
    s.vx = w * vel.normal();
    s.vy = w * vel.normal();
    s.vz = w * vel.normal();
  }
  if (cfg.md.geometry != MdGeometry::Periodic) return;
  const auto n = static_cast<double>(out.size());
  double P[3] = {0, 0, 0}, M = 0;
  for (const auto& s : out) {
    P[0] += s.mass * s.vx, P[1] += s.mass * s.vy, P[2] += s.mass * s.vz;
    M += s.mass;
  }
  double twoE = 0;
  for (auto& s : out) {
    s.vx -= P[0] / M, s.vy -= P[1] / M, s.vz -= P[2] / M;
    twoE += s.mass * (s.vx * s.vx + s.vy * s.vy + s.vz * s.vz);
  }
  const double f = out.size() > 1 ? std::sqrt(3.0 * n * cfg.md.T0 / twoE) : 1.0;
  for (auto& s : out) s.vx *= f, s.vy *= f, s.vz *= f;
}

}  // namespace

std::vector<SphereInit> initial_state(const Config& cfg) {
  const BoxShape b = box_shape(cfg);
  const int n = cfg.gas.N0;
  const PlacementRegion g = placement_region(cfg, b);
  SequentialAddition grid(g, b, cfg.md.geometry == MdGeometry::Periodic);
  std::vector<SphereInit> out(static_cast<std::size_t>(n));
  PhiloxStream pos(cfg.run.seed, kStreamPositions);
  const std::uint64_t max_tries = 2000ULL * static_cast<std::uint64_t>(n) + 100000ULL;
  std::uint64_t tries = 0;
  for (int i = 0; i < n; ++i) {
    double p[3];
    do {
      if (++tries > max_tries) throw placement_failure(cfg, i);
      for (int d = 0; d < 3; ++d) p[d] = g.lo[d] + (g.hi[d] - g.lo[d]) * pos.uniform();
    } while (!grid.fits(p, out));
    out[i].x = p[0], out[i].y = p[1], out[i].z = p[2];
    grid.add(i, p);
  }
  assign_species(cfg, out);
  maxwellian_velocities(cfg, out);
  return out;
}

int compartment_of(double x, const BoxShape& box) {
  return std::clamp(static_cast<int>(std::floor(x / box.compartment_length)), 0, box.K - 1);
}

CompartmentSample sample_compartments(const Simulation& sim, const BoxShape& box) {
  // Counts from the engine's incremental tally (a sphere belongs to the compartment of its cell,
  // i.e. of its centre); temperatures need every velocity at this time.
  CompartmentSample c;
  c.Nl.assign(box.K, 0.0);
  c.Nh.assign(box.K, 0.0);
  for (int s = 0; s < box.K; ++s) {
    c.Nl[s] = sim.compartment_count(s, 0);
    c.Nh[s] = sim.compartment_count(s, 1);
  }
  std::vector<double> twoE(box.K, 0.0);
  for (std::uint32_t i = 0; i < sim.size(); ++i) {
    const Kinematics k = sim.state(i);
    twoE[sim.compartment(i)] += sim.mass(i) * (k.vx * k.vx + k.vy * k.vy + k.vz * k.vz);
  }
  c.T.resize(box.K);
  for (int s = 0; s < box.K; ++s) {
    const double n = c.Nl[s] + c.Nh[s];
    c.T[s] = n > 0 ? twoE[s] / (3.0 * n) : std::numeric_limits<double>::quiet_NaN();
  }
  return c;
}

}  // namespace granclock::md
