#pragma once
// A small MD run whose snapshot needs every one of the 17 digits (a heavy mass of 8/3, a time of
// 16/3): the writer and every reader of snapshots are tested on it.
#include "core/Config.hpp"
#include "md/MdSystem.hpp"

namespace granclock::test {

inline md::Simulation small_snapshot_run() {
  Config cfg;
  cfg.cell.K = 2;
  cfg.gas.N0 = 200;
  cfg.gas.mass_ratio = 8.0 / 3.0;
  cfg.run.seed = 7;
  md::Simulation sim(md::make_setup(cfg), md::initial_state(cfg));
  sim.run_until(16.0 / 3.0);
  return sim;
}

}  // namespace granclock::test
