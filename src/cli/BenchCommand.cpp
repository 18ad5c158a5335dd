// `granclock bench`: throughput of the MD engine on fixed, documented cases (docs/PERFORMANCE.md).
// Each case: build, equilibrate, then time a fixed number of pair collisions (median of --repeat
// runs). Prints collisions/s and events/s (every processed event: pairs, walls, floor, cell
// transits, invalidated predictions).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/Commands.hpp"
#include "core/ConfigKeys.hpp"
#include "md/MdSystem.hpp"

namespace granclock::cli {

namespace {

struct BenchCase {
  std::string name;
  std::string description;
  Config cfg;
  double warmup_time;        // simulated time before timing
  std::uint64_t collisions;  // pair collisions timed
};

Config periodic_hard_spheres(int n) {
  Config c;
  c.md.geometry = MdGeometry::Periodic;
  c.md.phi = 0.262;
  c.md.g = 0.0;
  c.md.t_c = 0.0;
  c.cell.K = 1;
  c.gas.N0 = n;
  c.gas.phi_h = 0.0;
  c.gas.e = 1.0;
  return c;
}

Config driven_bilayer(double v_prime) {
  Config c;  // docs/MODEL.md defaults: e = e_w = 0.9, m_h/m_l = 8, phi_h = 0.2, g = 1, saw-tooth floor
  c.cell.K = 1;
  c.cell.Lx = c.cell.Ly = 60;
  c.cell.cyclic = false;  // walls all round (a cyclic cell of one compartment would be periodic in x)
  c.gas.N0 = 1600;
  c.drive.v_prime = v_prime;
  return c;
}

Config compartment_cell(double v_prime, int n = 1600) {
  Config c;  // docs/MODEL.md defaults: the paper's cell, K = 3 ring of 60 x 60, windows h = 65, H = 6
  c.gas.N0 = n;
  c.drive.v_prime = v_prime;
  return c;
}

std::vector<BenchCase> bench_cases(bool quick) {
  const std::uint64_t f = quick ? 20 : 1;
  return {
      {"hs_periodic_n1600", "elastic hard spheres, periodic cube, phi = 0.262, N = 1600", periodic_hard_spheres(1600),
       5.0, 4'000'000 / f},
      {"hs_periodic_n32000", "elastic hard spheres, periodic cube, phi = 0.262, N = 32000",
       periodic_hard_spheres(32000), 2.0, 4'000'000 / f},
      {"bilayer_n1600_v0.85",
       "driven bidisperse layer: N = 1600, e = 0.9, m_h/m_l = 8, phi_h = 0.2, 60 x 60 "
       "compartment, walls, saw-tooth floor, v' = 0.85 (the paper's regime)",
       driven_bilayer(0.85), 200.0, 2'000'000 / f},
      {"bilayer_n1600_v0.25", "as above with v' = 0.25: a denser, cooler layer", driven_bilayer(0.25), 200.0,
       2'000'000 / f},
      {"cell3_n1600_v0.85",
       "the paper's cell: K = 3 ring of 60 x 60 compartments, windows h = 65, H = 6 open, N0 = 1600, "
       "phi_h = 0.2, v' = 0.85; timed after t = 4000, when the gas has spread through the windows",
       compartment_cell(0.85), 4000.0, 1'000'000 / f},
      {"cell3_asy_n1600_v0.6",
       "the paper's cell at v' = 0.6, phi_h = 0.2: the ASY state (the cluster in compartment 1, where the gas "
       "starts); timed after t = 3000, when the cluster has formed",
       compartment_cell(0.6), 3000.0, 2'000'000 / f},
      {"cell3_hom_n1600_v0.8",
       "the paper's cell at v' = 0.8, phi_h = 0.2: the HOM state (the gas spread over the three compartments); "
       "timed after t = 3000",
       compartment_cell(0.8), 3000.0, 500'000 / f},
      {"cell3_n100000_v0.85",
       "the paper's cell with N0 = 100000 (a column about 580 radii tall at the start), v' = 0.85, the rest "
       "as (c); timed from t = 5, while the column settles",
       compartment_cell(0.85, 100000), 5.0, 2'000'000 / f},
  };
}

struct Measurement {
  double collisions_per_s, events_per_s;
  double transit_share;  // cell transits / all events timed (docs/PERFORMANCE.md: the events the physics does not need)
};

// Times bc after its warm-up until its collision budget is spent, or max_wall seconds have passed.
Measurement measure(const BenchCase& bc, bool quick, double max_wall = HUGE_VAL) {
  md::Simulation sim(md::make_setup(bc.cfg), md::initial_state(bc.cfg));
  sim.run_until(quick ? 0.1 * bc.warmup_time : bc.warmup_time);
  sim.reset_stats();
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  // Advance in short slices until the collision budget is spent (slices do not perturb dynamics).
  const double T = 2.0 * sim.kinetic_energy() / (3.0 * static_cast<double>(sim.size()));
  const double slice = 0.05 / std::sqrt(std::max(T, 1e-12)) * 20.0;
  while (sim.stats().pairs() < bc.collisions && elapsed() < max_wall) sim.run_until(sim.time() + slice);
  const double wall = elapsed();
  const auto& st = sim.stats();
  const auto total = static_cast<double>(st.total());
  return {static_cast<double>(st.pairs()) / wall, total / wall,
          static_cast<double>(st.events[static_cast<int>(md::EventKind::CellTransit)]) / total};
}

}  // namespace

double calibrate_hs_periodic_rate(double seconds) {
  return measure(bench_cases(false).front(), false, seconds).collisions_per_s;  // hs_periodic_n1600
}

void register_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "MD engine throughput on fixed cases (collisions/s, events/s)");
  auto json = std::make_shared<bool>(false);
  auto quick = std::make_shared<bool>(false);
  auto repeat = std::make_shared<int>(3);
  auto only = std::make_shared<std::vector<std::string>>();
  auto overrides = std::make_shared<std::vector<std::string>>();
  cmd->add_flag("--json", *json, "print one JSON object {cases: [{name, n, collisions_per_s, events_per_s}]}");
  cmd->add_flag("--quick", *quick, "time 20x fewer collisions (a smoke test, not a measurement)");
  cmd->add_option("--repeat", *repeat, "runs per case; the median is reported")->check(CLI::Range(1, 100));
  cmd->add_option("--case", *only, "run only these cases (repeatable)");
  cmd->add_option("--set,-s", *overrides,
                  "override a key in every case, e.g. md.max_cell_factor=4 (repeatable; speed knobs: the cases "
                  "stay the documented ones otherwise)");
  cmd->callback([json, quick, repeat, only, overrides] {
    nlohmann::json out{{"cases", nlohmann::json::array()}};
    auto cases = bench_cases(*quick);
    for (auto& bc : cases) {
      for (const auto& o : *overrides) apply_override(bc.cfg, o);
      validate(bc.cfg);
    }
    for (const auto& name : *only) {
      if (std::none_of(cases.begin(), cases.end(), [&](const BenchCase& bc) { return bc.name == name; })) {
        std::string known;
        for (const auto& bc : cases) known += (known.empty() ? "" : ", ") + bc.name;
        throw ConfigError(fmt::format("bench --case: unknown case '{}' (known: {})", name, known));
      }
    }
    for (const auto& bc : cases) {
      if (!only->empty() && std::find(only->begin(), only->end(), bc.name) == only->end()) continue;
      std::vector<Measurement> runs;
      runs.reserve(static_cast<std::size_t>(*repeat));
      for (int r = 0; r < *repeat; ++r) runs.push_back(measure(bc, *quick));
      auto median = [&](auto field) {
        std::vector<double> v;
        v.reserve(runs.size());
        for (const auto& m : runs) v.push_back(m.*field);
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
      };
      const double cps = median(&Measurement::collisions_per_s), eps = median(&Measurement::events_per_s);
      const double share = median(&Measurement::transit_share);
      out["cases"].push_back({{"name", bc.name},
                              {"n", bc.cfg.gas.N0},
                              {"collisions_per_s", cps},
                              {"events_per_s", eps},
                              {"transit_share", share},
                              {"description", bc.description},
                              {"collisions_timed", bc.collisions},
                              {"repeats", *repeat}});
      if (!*json) {
        fmt::print(
            "{:<22} N = {:>6}  {:>10.4g} collisions/s  {:>10.4g} events/s  {:>5.1f} % cell transits  (median of {})\n",
            bc.name, bc.cfg.gas.N0, cps, eps, 100.0 * share, *repeat);
      }
    }
    if (*json) fmt::print("{}\n", out.dump(2));
  });
}

}  // namespace granclock::cli
