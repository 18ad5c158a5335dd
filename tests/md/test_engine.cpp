// The engine: invariants under long runs, determinism and what the seed changes, vector pair scans
// against the scalar scan, checkpoints, exact single-sphere trajectories (saw-tooth floor, time
// resolution of long runs), spheres above the grid, round-off overlaps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "MdTestUtil.hpp"
#include "md/PairScan.hpp"

namespace granclock::md {
namespace {

using testing::make_simulation;
using testing::periodic_config;

Config cell_config(int K, int n, std::uint64_t seed = 3) {
  Config c;
  c.cell.K = K;
  c.gas.N0 = n;
  c.run.seed = seed;
  c.drive.v_prime = 0.6;
  return c;
}

// A cell with one sphere placed by hand.
Simulation single_sphere(Config c, SphereInit s) {
  return Simulation(make_setup(c), {s});
}

TEST(Engine, InvariantsHoldInADensePeriodicBox) {
  Config c = periodic_config(300, 0.3);
  c.md.check_every = 97;
  Simulation sim = make_simulation(c);
  EXPECT_EQ(sim.check_invariants(), "");
  sim.run_until(20.0);  // throws on the first violation
  EXPECT_GT(sim.stats().checks, 100u);
  EXPECT_GT(sim.stats().pairs(), 10000u);
  EXPECT_EQ(sim.check_invariants(), "");
}

TEST(Engine, InvariantsHoldInADrivenCellWithGravityAndPartitions) {
  for (const bool graded : {true, false}) {
    Config c = cell_config(3, 400);
    c.md.check_every = 97;
    c.md.grid_height = 16;  // small grid: many spheres live in wrapped layers
    c.md.cell_grading = graded ? CellGrading::Density : CellGrading::Uniform;
    Simulation sim = make_simulation(c);
    sim.run_until(30.0);
    EXPECT_GT(sim.stats().checks, 100u) << graded;
    const auto& s = sim.stats();
    EXPECT_GT(s.boundary[static_cast<int>(BoundaryCategory::Floor)], 0u);
    EXPECT_GT(s.boundary[static_cast<int>(BoundaryCategory::LateralWall)], 0u);
    EXPECT_GT(s.boundary[static_cast<int>(BoundaryCategory::Partition)], 0u);
    // Solid partitions: every sphere is still in compartment 1.
    const BoxShape box = box_shape(c);
    for (std::uint32_t i = 0; i < sim.size(); ++i) EXPECT_EQ(compartment_of(sim.state(i).x, box), 0);
  }
}

std::vector<double> snapshot(const Simulation& sim) {
  std::vector<double> v;
  for (std::uint32_t i = 0; i < sim.size(); ++i) {
    const Kinematics k = sim.state(i);
    for (double q : {k.x, k.y, k.z, k.vx, k.vy, k.vz}) v.push_back(q);
  }
  return v;
}

TEST(Engine, SameConfigAndSeedGiveBitIdenticalTrajectories) {
  const Config c = cell_config(2, 500, 11);
  Simulation a = make_simulation(c), b = make_simulation(c);
  a.run_until(40.0);
  for (int k = 1; k <= 40; ++k) b.run_until(k * 1.0);  // observation schedule must not matter
  EXPECT_GT(a.stats().pairs(), 1000u);                 // the runs compared did collide
  const auto sa = snapshot(a), sb = snapshot(b);
  ASSERT_EQ(sa.size(), sb.size());
  EXPECT_EQ(std::memcmp(sa.data(), sb.data(), sa.size() * sizeof(double)), 0);
  for (std::uint32_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.original_index(i), b.original_index(i));
  EXPECT_EQ(a.stats().pairs(), b.stats().pairs());
  EXPECT_EQ(a.events_processed(), b.events_processed());
}

// The seed is the only source of randomness, and it reaches every random draw of the initial state
// (MdSystem.hpp: positions, which spheres are heavy, velocities; one Philox stream each): another
// seed moves every sphere, changes every velocity component and the set of heavy spheres, but not
// how many are heavy (exactly round(phi_h N0)) or their masses. (The engine is deterministic: the
// test above shows that the state then fixes the run.)
TEST(Engine, AnotherSeedRedrawsEveryRandomPartOfTheInitialState) {
  const Config c = cell_config(2, 500, 11);
  Config other = c;
  other.run.seed = 12;
  const std::vector<SphereInit> a = initial_state(c), b = initial_state(other);
  ASSERT_EQ(a.size(), b.size());
  std::size_t moved = 0, new_velocity = 0, swapped_species = 0, heavy_a = 0, heavy_b = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    moved += a[i].x != b[i].x && a[i].y != b[i].y && a[i].z != b[i].z ? 1 : 0;
    new_velocity += a[i].vx != b[i].vx && a[i].vy != b[i].vy && a[i].vz != b[i].vz ? 1 : 0;
    swapped_species += a[i].species != b[i].species ? 1 : 0;
    heavy_a += a[i].species == 1 ? 1 : 0;
    heavy_b += b[i].species == 1 ? 1 : 0;
    EXPECT_EQ(b[i].mass, b[i].species == 1 ? c.gas.m_heavy() : c.gas.m_light());
  }
  EXPECT_EQ(moved, a.size());
  EXPECT_EQ(new_velocity, a.size());
  EXPECT_EQ(heavy_a, static_cast<std::size_t>(c.gas.n_heavy()));
  EXPECT_EQ(heavy_b, heavy_a);
  // 100 of 500 heavy, chosen independently: about 2 * 0.2 * 0.8 * 500 = 160 spheres change species.
  EXPECT_GT(swapped_species, 100u);
  // The same seed again: the same state, bit for bit.
  const std::vector<SphereInit> again = initial_state(c);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const SphereInit &p = a[i], &q = again[i];
    ASSERT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z && p.vx == q.vx && p.vy == q.vy && p.vz == q.vz &&
                p.mass == q.mass && p.species == q.species)
        << "sphere " << i;
  }
}

// The graded grid (cells coarsened where the gas is dilute) only changes which cells are scanned
// when: the collisions must be those of the uniform grid. The two runs differ in the last bits
// (transit times are computed from other positions), and chaos amplifies that (here ~1e-15 at
// collision 500, ~1e-12 at 900, ~1e-9 at 1050), so the comparison covers the first 800 collisions
// (t < 8, while the gas rises from its slab through fine and coarse layers).
TEST(Engine, GradedGridGivesTheCollisionsOfTheUniformGrid) {
  // A hot gas rising from its starting slab, re-planned often, through every coarsening the layer
  // plan has (md.max_cell_factor from 1, no coarsening, to 16, the coarsest), with a grid of fixed
  // height (spheres above it wrap) and one that follows the gas: the same first collisions as the
  // uniform grid, pairs and times.
  Config c = cell_config(1, 400, 5);
  c.drive.v_prime = 0.85;
  c.md.rebase_interval = 2.0;
  c.md.rebase_events = 0;  // syncs come at event counts, which differ with the grid: left out here
  struct Hit {
    std::uint32_t i, j;
    double t;
  };
  const auto first_collisions = [&](const Config& cfg, std::size_t* planes) {
    Simulation sim = make_simulation(cfg);  // a dense slab at the floor, empty above
    std::vector<Hit> h;
    sim.set_observer([&](const EventInfo& e) {
      if (e.kind != EventKind::Pair || h.size() >= 800) return;
      const std::uint32_t a = sim.original_index(e.i), b = sim.original_index(e.j);
      h.push_back({std::min(a, b), std::max(a, b), e.t});
    });
    sim.set_rebase_hook([&](const Simulation& s) { *planes = std::max(*planes, s.grid().planes()); });
    while (h.size() < 800) sim.run_until(sim.time() + 1.0);
    EXPECT_EQ(sim.check_invariants(), "");
    return h;
  };
  c.md.cell_grading = CellGrading::Uniform;
  c.md.grid_height = 128.0;
  std::size_t planes = 0;
  const std::vector<Hit> uniform = first_collisions(c, &planes);
  c.md.cell_grading = CellGrading::Density;
  for (int factor : {1, 2, 16}) {
    for (double height : {128.0, 0.0}) {
      c.md.max_cell_factor = factor;
      c.md.grid_height = height;
      planes = 0;
      const std::vector<Hit> graded = first_collisions(c, &planes);
      const std::string setting =
          "max_cell_factor " + std::to_string(factor) + ", grid_height " + std::to_string(height);
      if (factor == 16) {
        EXPECT_GE(planes, 4u) << setting << ": the plan should use cells of 4 sizes at least";
      }
      if (factor == 1) {
        EXPECT_EQ(planes, 1u) << setting;
      }
      for (std::size_t k = 0; k < uniform.size(); ++k) {
        ASSERT_EQ(uniform[k].i, graded[k].i) << setting << ", collision " << k;
        ASSERT_EQ(uniform[k].j, graded[k].j) << setting << ", collision " << k;
        ASSERT_NEAR(uniform[k].t, graded[k].t, 1e-9) << setting << ", collision " << k;
      }
    }
  }
}

// The vector pair scans must give the scalar scan's results, so the runs are the same bit for bit:
// a dense periodic box (many candidates per scan) and a driven cell. One test per vector kernel,
// each forced by SimulationSetup::scan_kernel (the engine silently narrows a kernel the CPU lacks,
// so a kernel the CPU lacks is a skip, not a pass): the AVX2 test forces the widest kernel,
// AVX-512, off, so an AVX2-only machine compares what it runs.
void expect_scalar_trajectory(ScanKernel kernel) {
  const std::pair<Config, double> cases[] = {{periodic_config(600, 0.35, 1.0, 3), 10.0},
                                             {cell_config(2, 500, 9), 120.0}};
  for (const auto& [c, t_end] : cases) {
    SimulationSetup scalar = make_setup(c);
    scalar.scan_kernel = ScanKernel::Scalar;
    Simulation a(scalar, initial_state(c));
    a.run_until(t_end);
    EXPECT_GT(a.stats().pairs(), 10000u);
    SimulationSetup vector = make_setup(c);
    vector.scan_kernel = kernel;
    Simulation b(vector, initial_state(c));
    b.run_until(t_end);
    EXPECT_EQ(a.stats().pairs(), b.stats().pairs());
    EXPECT_EQ(a.events_processed(), b.events_processed());
    const auto sa = snapshot(a), sb = snapshot(b);
    ASSERT_EQ(sa.size(), sb.size());
    EXPECT_EQ(std::memcmp(sa.data(), sb.data(), sa.size() * sizeof(double)), 0);
  }
}

TEST(Engine, Avx2PairScanGivesTheScalarTrajectoryBitForBit) {
  if (!cpu_has_avx2()) GTEST_SKIP() << "no AVX2 on this CPU: only the scalar scan runs";
  expect_scalar_trajectory(ScanKernel::Avx2);
}

TEST(Engine, Avx512PairScanGivesTheScalarTrajectoryBitForBit) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 (F and VL) on this CPU: the AVX2 test compares what it runs";
  expect_scalar_trajectory(ScanKernel::Avx512);
}

// Two runs are the same, bit for bit: positions, velocities, numbering, statistics.
void expect_same_run(const Simulation& a, const Simulation& r) {
  const auto sa = snapshot(a), sr = snapshot(r);
  ASSERT_EQ(sa.size(), sr.size());
  EXPECT_EQ(std::memcmp(sa.data(), sr.data(), sa.size() * sizeof(double)), 0);
  for (std::uint32_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.original_index(i), r.original_index(i));
  EXPECT_GT(a.stats().pairs(), 1000u);
  EXPECT_EQ(a.stats().pairs(), r.stats().pairs());
  EXPECT_EQ(a.stats().total(), r.stats().total());
  EXPECT_EQ(a.stats().rebases, r.stats().rebases);
  EXPECT_EQ(a.stats().syncs, r.stats().syncs);
  EXPECT_EQ(a.stats().virial, r.stats().virial);
  EXPECT_EQ(a.stats().pair_energy_loss, r.stats().pair_energy_loss);
  EXPECT_EQ(a.events_processed(), r.events_processed());
}

// Checkpoints: a run continued from the state at a re-basing is the uninterrupted run, bit for bit
// (positions, velocities, numbering, statistics), in a driven cell and in a periodic box.
TEST(Engine, ContinuingFromAReBasingStateIsBitIdentical) {
  Config periodic = periodic_config(400, 0.25, 0.95, 7);
  Config cell = cell_config(2, 500, 5);
  for (Config c : {cell, periodic}) {
    c.md.rebase_interval = 2.0;
    Simulation a = make_simulation(c);
    a.run_until(13.0);
    Simulation b = make_simulation(c);
    std::optional<EngineState> saved;
    b.set_rebase_hook([&](const Simulation& s) {
      if (s.stats().rebases == 3) saved = s.state();
    });
    b.run_until(7.0);
    ASSERT_TRUE(saved.has_value());
    EXPECT_EQ(saved->epoch, 6.0);
    Simulation r(make_setup(c), *saved);
    r.run_until(13.0);
    expect_same_run(a, r);
    // The state exists at re-basings only: 13 is not one, 14 is (the clock stops after it).
    EXPECT_THROW((void)a.state(), std::logic_error);
    a.run_until(14.0);
    EXPECT_NO_THROW((void)a.state());
  }
}

// The same from a sync (a re-basing at an event count, md.rebase_events): the state holds its
// local time, and the continued run re-bases at the same events as the one that went on.
TEST(Engine, ContinuingFromASyncStateIsBitIdentical) {
  Config c = cell_config(2, 500, 5);
  c.md.rebase_interval = 4.0;
  c.md.rebase_events = 500;
  Simulation a = make_simulation(c);
  a.run_until(13.0);
  Simulation b = make_simulation(c);
  std::optional<EngineState> saved;
  b.set_rebase_hook([&](const Simulation& s) {
    if (s.stats().syncs == 5 && !saved) saved = s.state();
  });
  b.run_until(13.0);
  ASSERT_TRUE(saved.has_value()) << b.stats().syncs << " syncs in " << b.events_processed() << " events";
  EXPECT_GT(saved->now, 0.0) << "a sync keeps the time origin";
  Simulation r(make_setup(c), *saved);
  r.run_until(13.0);
  EXPECT_GT(a.stats().syncs, 10u);
  expect_same_run(a, r);
}

TEST(Engine, SingleSphereOnSawtoothFloorFollowsTheAnalyticSequence) {
  Config c = cell_config(1, 1);
  c.gas.e_wall = 0.9;
  c.drive.v_prime = 0.5;  // V = 1
  const double g = 1.0, r = 1.0, z0 = 11.0, V = c.drive.plate_speed(), ew = c.gas.e_wall;
  Simulation sim = single_sphere(c, {30, 30, z0, 0, 0, 0, 1.0, 0});
  std::vector<double> bounce_t, leave_u;
  sim.set_observer([&](const EventInfo& e) {
    if (e.kind == EventKind::Boundary && e.category == BoundaryCategory::Floor) {
      bounce_t.push_back(e.t);
      leave_u.push_back(sim.state(0).vz);
    }
  });
  sim.run_until(2000.0);
  // Analytic: t1 = sqrt(2 (z0 - r) / g); u_k' = e_w g dt + (1 + e_w) V; next bounce 2 u'/g later.
  double t = std::sqrt(2.0 * (z0 - r) / g), u_in = -g * t;
  ASSERT_GT(bounce_t.size(), 40u);
  for (std::size_t k = 0; k < bounce_t.size(); ++k) {
    const double u_out = -ew * u_in + (1.0 + ew) * V;
    ASSERT_NEAR(bounce_t[k], t, 1e-11 * (1.0 + t)) << "bounce " << k;
    ASSERT_NEAR(leave_u[k], u_out, 1e-11 * u_out) << "bounce " << k;
    const double apex = r + u_out * u_out / (2.0 * g);  // above the 128-high grid: wraps
    if (k + 1 == bounce_t.size()) {
      EXPECT_NEAR(apex, r + 19.0 * 19.0 / 2.0, 1.0);  // fixed point (1+e)V/(1-e) = 19
    }
    t += 2.0 * u_out / g;
    u_in = -u_out;
  }
}

// The engine examines only the boundaries filed under a sphere's own cell layers. A lone sphere
// touring a three-compartment cell (walls, floor, both faces of both partitions) must meet them
// exactly when a brute-force search over every boundary says, in the same order.
TEST(Engine, LoneSphereMeetsEveryBoundaryWhenABruteForceSearchSays) {
  Config c = cell_config(3, 1);
  c.gas.e_wall = 1.0;
  c.md.floor = FloorKind::Fixed;
  const SimulationSetup setup = make_setup(c);
  Kinematics k{55.3, 7.1, 3.2, 0.0, 4.3, -2.9, 1.7, 0.0};  // in compartment 1, near the partition at x = 60
  Simulation sim(setup, {{k.x, k.y, k.z, k.vx, k.vy, k.vz, 1.0, 0}});
  std::vector<double> engine_hits;
  std::vector<BoundaryCategory> categories;
  sim.set_observer([&](const EventInfo& e) {
    if (e.kind != EventKind::Boundary) return;
    engine_hits.push_back(e.t);
    categories.push_back(e.category);
  });
  sim.run_until(400.0);
  ASSERT_GT(engine_hits.size(), 100u);
  // Brute force: from each contact, the earliest contact with any boundary.
  const Container& box = setup.container;
  double t = 0.0;
  for (std::size_t n = 0; n < engine_hits.size(); ++n) {
    double best = kNever;
    std::uint16_t id = 0;
    for (std::size_t b = 0; b < box.size(); ++b) {
      const double dt = box.contact_time(static_cast<std::uint16_t>(b), k, setup.radius, setup.g);
      if (dt < best) best = dt, id = static_cast<std::uint16_t>(b);
    }
    ASSERT_LT(best, kNever);
    free_flight(k, best, setup.g);
    box.collide(id, k);
    t += best;
    ASSERT_NEAR(engine_hits[n], t, 1e-9 * (1.0 + t)) << "contact " << n;
    ASSERT_EQ(categories[n], box.category(id)) << "contact " << n;
  }
  std::set<BoundaryCategory> seen(categories.begin(), categories.end());
  EXPECT_TRUE(seen.count(BoundaryCategory::Floor) && seen.count(BoundaryCategory::LateralWall) &&
              seen.count(BoundaryCategory::Partition));
}

TEST(Engine, LongRunsKeepTheirTimeResolution) {
  // Elastic fixed floor: the sphere bounces with period 2 sqrt(2 h / g) forever. After 1e5 time
  // units (2.5e4 bounces and ~1500 re-basings) the bounce times are still exact to 1e-9.
  Config c = cell_config(1, 1);
  c.md.floor = FloorKind::Fixed;
  c.gas.e_wall = 1.0;
  const double h = 2.0, P = 2.0 * std::sqrt(2.0 * h);
  Simulation sim = single_sphere(c, {30, 30, 1.0 + h, 0, 0, 0, 1.0, 0});
  double worst = 0;
  std::uint64_t k = 0;
  sim.set_observer([&](const EventInfo& e) {
    if (e.kind != EventKind::Boundary) return;
    const double expect = std::sqrt(2.0 * h) + static_cast<double>(k) * P;
    worst = std::max(worst, std::abs(e.t - expect));
    ++k;
  });
  sim.run_until(1e5);
  EXPECT_GT(k, 24000u);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(sim.stats().rebases, 1000u);
  EXPECT_DOUBLE_EQ(sim.time(), 1e5);
  EXPECT_NEAR(sim.state(0).z - 1.0 + 0.5 * sim.state(0).vz * sim.state(0).vz, h, 1e-9);  // energy
}

TEST(Engine, SpheresFarAboveTheGridStillCollide) {
  Config c = cell_config(1, 2);
  c.gas.e = 1.0;
  c.md.grid_height = 10;
  Simulation sim(make_setup(c), {{20, 30, 1000, 1, 0, 0, 1.0, 0}, {30, 30, 1000, -1, 0, 0, 1.0, 0}});
  std::vector<double> pair_t;
  sim.set_observer([&](const EventInfo& e) {
    if (e.kind == EventKind::Pair) pair_t.push_back(e.t);
  });
  sim.run_until(6.0);
  ASSERT_EQ(pair_t.size(), 1u);
  EXPECT_NEAR(pair_t[0], 4.0, 1e-12);  // gap 10 - 2 closed at relative speed 2
  EXPECT_NEAR(sim.state(0).vx, -1.0, 1e-12);
  EXPECT_NEAR(sim.state(1).vx, 1.0, 1e-12);
}

// md.grid_height = 0: the grid covers the highest sphere (in steps of 16 base layers), follows it
// at re-basings, and stops at 16384 base layers (a sphere flung higher shares wrapped cells).
TEST(Engine, GridFollowsTheGasUpToACap) {
  Config c = cell_config(1, 2);
  c.gas.e = 1.0;
  c.md.grid_height = 0.0;
  c.md.rebase_interval = 1.0;
  {
    Simulation sim(make_setup(c), {{20, 30, 500, 1, 0, 0, 1.0, 0}, {30, 30, 500, -1, 0, 0, 1.0, 0}});
    EXPECT_GE(sim.grid().extent(2), 502.0);
    EXPECT_LE(sim.grid().extent(2), 534.0);
    sim.run_until(20.0);  // they collide high up (t = 4), in cells of their own, and fall 200
    EXPECT_EQ(sim.stats().pairs(), 1u);
    EXPECT_LT(sim.grid().extent(2), 500.0) << "re-planned as the spheres fell";
    EXPECT_EQ(sim.check_invariants(), "");
  }
  {
    Simulation sim(make_setup(c), {{20, 30, 1e7, 1, 0, 0, 1.0, 0}, {30, 30, 1e7, -1, 0, 0, 1.0, 0}});
    EXPECT_DOUBLE_EQ(sim.grid().extent(2), 16384.0 * 2.0);
    sim.run_until(6.0);
    EXPECT_EQ(sim.stats().pairs(), 1u);
  }
}

TEST(Engine, RoundOffOverlapsCollideIfApproachingAndAreLeftAloneIfReceding) {
  Config c = periodic_config(2, 0.0);
  c.md.phi = 0.0;
  c.cell.Lx = c.cell.Ly = c.md.Lz = 20;
  const double d = 2.0 * (1.0 - 1e-13);
  {
    Simulation sim(make_setup(c), {{5, 5, 5, 1, 0, 0, 1.0, 0}, {5 + d, 5, 5, -1, 0, 0, 1.0, 0}});
    sim.run_until(0.5);
    EXPECT_EQ(sim.stats().pairs(), 1u);
    EXPECT_LT(sim.state(0).vx, 0.0);
  }
  {
    Simulation sim(make_setup(c), {{5, 5, 5, -1, 0, 0, 1.0, 0}, {5 + d, 5, 5, 1, 0, 0, 1.0, 0}});
    sim.run_until(0.5);
    EXPECT_EQ(sim.stats().pairs(), 0u);
    EXPECT_LT(sim.state(0).vx, 0.0);
  }
}

TEST(Engine, RunUntilStopsExactlyAndNeverGoesBack) {
  Simulation sim = make_simulation(periodic_config(100, 0.1));
  sim.run_until(1.25);
  EXPECT_EQ(sim.time(), 1.25);
  sim.run_until(1.0);  // in the past: the clock stays
  EXPECT_EQ(sim.time(), 1.25);
}

}  // namespace
}  // namespace granclock::md
