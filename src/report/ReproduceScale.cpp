#include "report/ReproduceScale.hpp"

#include <fmt/format.h>

#include "core/ConfigKeys.hpp"

namespace granclock::report {

namespace {

// v' of the three MD states at phi_h = 0.2 (docs/RESULTS.md) in the paper's order of Fig. 1(a-c):
// ASY, HOM, OSC.
const std::vector<double> kStateVelocities{0.6, 0.8, 0.65};

std::string toml_list(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += fmt::format("{}{}", s.empty() ? "" : ", ", x);
  return "[" + s + "]";
}

}  // namespace

const std::vector<std::string>& scale_names() {
  static const std::vector<std::string> names{"quick", "paper", "test"};
  return names;
}

ReproduceScale reproduce_scale(const std::string& name) {
  ReproduceScale s;
  s.name = name;
  s.md_states.name = "md_states";
  s.md_states.description = "MD at phi_h = 0.2: ASY, HOM and OSC (Fig. 1a-c, Fig. 2)";
  s.md_states.v_prime = kStateVelocities;
  s.md_states.phi_h = {0.2};
  s.md_states.draws_first_replica = true;
  s.md_grid.name = "md_phase_diagram";
  s.md_grid.description = "MD phase diagram over v' and phi_h (Fig. 1d)";
  if (name == "quick") {
    s.summary =
        "Quick scale: the three states at phi_h = 0.2 as 3 replicas of 4e4 time units each, the phase diagram as "
        "3 replicas of 1.6e4 at 3 x 3 further points (phi_h = 0.1, 0.3, 0.6), instead of the paper's 1e5 and more; "
        "a v' step of 0.05 for the flux model. Cluster lifetimes of 1e4 and more show here as SLOW (one change) "
        "or ASY, and verdicts that need more switches come out not determined; `--scale paper` runs the full "
        "lengths.";
    s.md_states.t_end = 4e4;
    s.md_states.t_skip = 5e3;
    s.md_states.snapshot_every = 5;
    s.md_states.replicas = 3;
    s.md_grid.v_prime = {0.6, 0.65, 0.8};
    s.md_grid.phi_h = {0.1, 0.3, 0.6};  // phi_h = 0.2: the states sweep
    s.md_grid.t_end = 1.6e4;
    s.md_grid.t_skip = 4e3;
    s.md_grid.replicas = 3;
    // 7 min 46 s on 2 workers, 2026-12-20 22:05 UTC, with `granclock bench --case hs_periodic_n1600`
    // at 1.68e6 collisions/s just before (the project's 2-core VM; docs/RESULTS.md).
    s.reference_seconds = 466;
    s.reference_rate = 1.68e6;
  } else if (name == "paper") {
    s.summary =
        "Paper scale: MD runs of 1e5 time units (the first 1e4 skipped) on a 9 x 6 grid of v' and phi_h, 3 "
        "replicas per point, the grid refined in v' down to 0.025 wherever neighbouring points differ in state; "
        "24 replicas of each of the three states; a v' step of 0.025 for the flux model.";
    s.flux_v_per_unit = 40;
    s.md_states.t_end = 1e5;
    s.md_states.t_skip = 1e4;
    s.md_states.snapshot_every = 5;
    // The oscillating window first, the dense and slow v' = 0.5 late: a sweep stopped early holds the
    // most telling points.
    s.md_grid.v_prime = {0.6, 0.65, 0.7, 0.8, 0.55, 0.9, 0.5, 0.75, 1.0};
    s.md_grid.phi_h = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
    s.md_grid.t_end = 1e5;
    s.md_grid.t_skip = 1e4;
    s.md_grid.replicas = 3;
    // Resolves the OSC window (one column of the 0.05 grid before) to 0.025: 2-3 columns at every phi_h.
    // A round to 0.0125 would add >= 17 points (~3 core-hours) between neighbours whose 3-replica
    // majorities differ; `granclock sweep --refine drive.v_prime:0.0125` runs it where wanted.
    s.md_grid.refine_v_step = 0.025;
    // The oscillating point's replicas give the order statistics their step pairs: 24 replicas of 1e5
    // gave 117 (2026-12-21), above the 100 a reversal fraction needs to be known to +-0.1.
    s.md_states.replicas = 24;
    s.cycle_period_factor = 30;
    s.cycle_phi_from = 0.02;  // both ends of the cycles in phi_h (MODEL.md 5.9), about a minute
    s.cycle_phi_to = 0.7;
    s.hopping_K = {0, 0.25, 0.5, 1, 1.5, 2, 2.8, 4, 5};
    s.hopping_seeds = 10;
    s.hopping_t_end = 1e6;
  } else if (name == "test") {
    s.summary =
        "Test scale: a few seconds of everything (200 spheres, MD runs of 3000 time units, a coarse flux "
        "grid); it checks the machinery, not the physics.";
    s.flux_v_per_unit = 5;
    s.flux_t_end = 3e4;
    s.flux_t_skip = 5e3;
    s.noisy_seeds = 2;
    s.cycle_v_from = 0.88;  // a narrow range around Fig. 3's v' = 0.9: the machinery, in seconds
    s.cycle_v_to = 0.92;
    s.hopping_K = {0, 2.8};
    s.hopping_seeds = 1;
    s.hopping_t_end = 1e5;
    for (auto* m : {&s.md_states, &s.md_grid}) {
      m->N0 = 200;
      m->t_end = 3000;
      m->t_skip = 500;
    }
    s.md_states.snapshot_every = 10;
    s.md_grid.v_prime = {0.6, 0.8};
    s.md_grid.phi_h = {0.2, 0.6};
    s.md_grid.replicas = 2;         // exercises the ensembles (pies, shares)
    s.md_grid.refine_v_step = 0.1;  // and the refinement: 0.7 between 0.6 and 0.8 where they differ
  } else {
    throw ConfigError(fmt::format("--scale {}: unknown (known: quick, paper, test)", name));
  }
  return s;
}

std::string plan_text(const MdSweepSpec& spec) {
  std::string t = fmt::format("# {} (written by granclock reproduce)\n[sweep]\nmodel = \"md\"\ndescription = \"{}\"\n",
                              spec.name, spec.description);
  if (spec.replicas > 1) t += fmt::format("replicas = {}\n", spec.replicas);
  t += fmt::format("axes.drive.v_prime = {}\n", toml_list(spec.v_prime));
  if (spec.phi_h.size() > 1) t += fmt::format("axes.gas.phi_h = {}\n", toml_list(spec.phi_h));
  if (spec.phi_h.size() == 1 || spec.N0 > 0) {
    t += "\n[gas]\n";
    if (spec.phi_h.size() == 1) t += fmt::format("phi_h = {}\n", spec.phi_h.front());
    if (spec.N0 > 0) t += fmt::format("N0 = {}\n", spec.N0);
  }
  t += fmt::format("\n[run]\nt_end = {:.1f}\nt_skip = {:.1f}\ndt_sample = {:.1f}\n", spec.t_end, spec.t_skip,
                   spec.dt_sample);
  if (spec.seed != 0) t += fmt::format("seed = {}\n", spec.seed);
  if (spec.snapshot_every > 0) t += fmt::format("\n[md]\nsnapshot_every = {}\n", spec.snapshot_every);
  return t;
}

}  // namespace granclock::report
