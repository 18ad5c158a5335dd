#pragma once
// The report's section "A flux model measured in the MD" (docs/MODEL.md §5.11): the flux law
// whose fluxes are the MD's own, measured once in probe compartments of fixed content
// (flux.law = "measured"); its phase diagram beside the MD's; and, point by point at the MD's
// points, its agreement with the MD's majorities, with the paper's law scored the same way.
#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/Config.hpp"
#include "flux/FluxSurface.hpp"
#include "report/Claims.hpp"
#include "report/Document.hpp"
#include "report/Figures.hpp"

namespace granclock::report {

// A model's agreement with the MD over the MD's decided points (majority not "undecided").
struct ModelScore {
  std::string model;
  int agree = 0, decided = 0;
  int osc_agree = 0, osc_decided = 0;  // at the MD's oscillating points (OSC and d-OSC)
  std::vector<std::string> misses;     // "v' = .., phi_h = ..: MD X, model Y"
};
// Points are matched by (v', phi_h) to 1e-9; an MD point the model lacks counts as a miss.
[[nodiscard]] ModelScore score_against_md(const std::string& model, const std::vector<StatePoint>& md,
                                          const std::vector<StatePoint>& model_points);

struct MeasuredFluxFit {
  double v_prime = 0;
  std::array<flux::LogRateFit, 2> fit;  // light, heavy
};

struct MeasuredFluxData {  // NOLINT(bugprone-exception-escape): a plain aggregate
  bool computed = false;
  std::string unavailable;  // why the section has no results (e.g. the table does not cover the cell)
  std::string table_source;
  std::size_t probes = 0;
  double probe_t_measure = 0;  // of the table's first row
  std::vector<MeasuredFluxFit> fits;
  std::vector<flux::FluxSurfaceRow> figure_rows;  // the probes at figure_v_prime (the surface figure)
  double figure_v_prime = 0;
  // At the MD's points, each run as long as the MD's: t_end, t_skip, dt_sample of the MD grid.
  double t_end = 0, t_skip = 0;
  int noisy_seeds = 0;
  double noise_K = 1.0;        // the MD's measured K (docs/MODEL.md §5.8)
  std::vector<StatePoint> md;  // the MD's points compared
  std::vector<StatePoint> measured, measured_noisy, paper;
  std::vector<LifetimePoint> noisy_lifetimes;  // the noisy seeds' pooled cluster lifetime, per MD point
  // A finer grid for the phase-diagram figure, with the homogeneous state's stability.
  std::vector<StatePoint> scan, scan_stability;
  double scan_v_step = 0;
};

// Runs the measured law (deterministic, and noisy with noise_K over `seeds` seeds: their majority)
// and the paper's law at each MD point with the MD grid's run length, and the measured law over a
// grid of v' (step v_step, within the table) x the MD's phi_h, on `workers` threads. `progress`, if
// given, is called from the threads after each point with the points done and the total (both parts).
[[nodiscard]] MeasuredFluxData gather_measured_flux(
    const Config& base, const std::vector<StatePoint>& md_points, double t_end, double t_skip, double dt_sample,
    int seeds, double v_step, unsigned workers,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

// The cluster lifetime against driving, the MD's against the noisy measured model's, point by
// point (both: the censored exponential estimate over all runs' episodes, docs/MODEL.md §6.4).
struct LifetimeAgreement {
  int compared = 0;                // points the MD and the model both have (no cluster in either counts too)
  int overlap = 0;                 // ... whose 95 % intervals overlap, or where neither has a cluster
  int md_longer = 0;               // ... where the MD's interval lies wholly above the model's
  int md_shorter = 0;              // ... wholly below
  int one_cluster = 0;             // ... where one of them has clusters and the other none
  std::vector<std::string> apart;  // "v' = .., φ_h = ..: MD .., model .."
};
[[nodiscard]] LifetimeAgreement compare_lifetimes(const std::vector<LifetimePoint>& md,
                                                  const std::vector<LifetimePoint>& model);

// md_lifetimes: the MD's points as ensembles (for the lifetime against driving).
void measured_flux_section(Document& doc, const std::filesystem::path& dir, const MeasuredFluxData& m,
                           const std::vector<LifetimePoint>& md_lifetimes);

}  // namespace granclock::report
