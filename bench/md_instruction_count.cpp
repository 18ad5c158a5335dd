// A driver for instruction counts of the engine under callgrind (load-independent, unlike wall
// time). It warms a `granclock bench` case up, then runs `measured()` until N pair collisions:
//
//   valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*measured*'
//            ./granclock_instruction_count b 0.85 [N]    (driven layer at v', case b)
//   the same with `a 1600 [N]`                            (periodic elastic spheres, case a)
//   a fourth argument `uniform`: one cell size everywhere (md.cell_grading = uniform)
//
// Instructions per collision = callgrind's total / the printed number of pairs.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "md/MdSystem.hpp"
#include "md/Simulation.hpp"

namespace {

__attribute__((noinline)) void measured(granclock::md::Simulation& sim, std::uint64_t pairs) {
  while (sim.stats().pairs() < pairs) sim.run_until(sim.time() + 0.5);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace granclock;
  if (argc < 3 || (std::strcmp(argv[1], "a") != 0 && std::strcmp(argv[1], "b") != 0)) {
    std::fprintf(stderr, "usage: %s a N_SPHERES [PAIRS] | b V_PRIME [PAIRS]\n", argv[0]);
    return 2;
  }
  Config c;
  const bool periodic = std::strcmp(argv[1], "a") == 0;
  if (periodic) {  // as granclock bench's hs_periodic cases
    c.md.geometry = MdGeometry::Periodic;
    c.md.phi = 0.262;
    c.md.g = 0.0;
    c.md.t_c = 0.0;
    c.cell.K = 1;
    c.gas.N0 = std::atoi(argv[2]);
    c.gas.phi_h = 0.0;
    c.gas.e = 1.0;
  } else {  // as the bilayer cases
    c.cell.K = 1;
    c.cell.Lx = c.cell.Ly = 60;
    c.cell.cyclic = false;  // as the bench: walls all round
    c.gas.N0 = 1600;
    c.drive.v_prime = std::atof(argv[2]);
  }
  if (argc > 4 && std::strcmp(argv[4], "uniform") == 0) c.md.cell_grading = CellGrading::Uniform;
  const std::uint64_t pairs = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 20000;
  md::Simulation sim(md::make_setup(c), md::initial_state(c));
  sim.run_until(periodic ? 2.0 : 100.0);
  sim.reset_stats();
  const auto t0 = std::chrono::steady_clock::now();
  measured(sim, pairs);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("pairs %llu events %llu (%.3g collisions/s of wall time)\n",
              static_cast<unsigned long long>(sim.stats().pairs()),
              static_cast<unsigned long long>(sim.stats().total()), static_cast<double>(sim.stats().pairs()) / seconds);
  const auto& ev = sim.stats().events;
  std::printf("by kind: boundary %llu transit %llu stale %llu\n",
              static_cast<unsigned long long>(ev[static_cast<int>(md::EventKind::Boundary)]),
              static_cast<unsigned long long>(ev[static_cast<int>(md::EventKind::CellTransit)]),
              static_cast<unsigned long long>(ev[static_cast<int>(md::EventKind::Stale)]));
  if (std::getenv("SHOW_GRID")) {
    for (int l = 0; l < sim.grid().cells(2); ++l) std::printf("%d", sim.grid().layer_factor(l));
    std::printf("\n");
  }
  return 0;
}
