#pragma once
// States and clustering order from compartment counts (docs/MODEL.md §6), shared by MD and flux
// model: the cluster of all spheres and that of each species, each with its episodes.
#include <optional>
#include <string>
#include <vector>

#include "analysis/Counts.hpp"

namespace granclock::analysis {

// DOSC is the paper's d-OSC (one species, or a part of the gas, oscillates over an anchored
// cluster); SLOW a run whose cluster changed once, so its lifetime is of the order of the run.
enum class State { ASY, HOM, OSC, DOSC, SLOW, Undecided };
[[nodiscard]] std::string to_string(State s);

struct ClusteringParams {
  int K = 3;
  bool cyclic = true;
  double N0 = 0;             // total number of spheres; <= 0: taken from the first sample
  double f_c = 0.6;          // a cluster forms when a compartment's fraction exceeds f_c
  double f_dissolve = 0.45;  // ... and dissolves when it falls below f_dissolve (< f_c: hysteresis)
  double hom_tol = 0.1;      // HOM: mean over time of max_s f_s within hom_tol of 1/K
  double t_skip = 0;         // samples with t < t_skip are ignored
};

struct Switch {
  double t;      // first sample at which the new cluster compartment is seen
  int from, to;  // 1-based compartments
};

// A cluster's life in one compartment: from the first sample above f_c to the first below
// f_dissolve (or the first at which another compartment exceeds f_c). An episode open at either
// end of the analysed run is censored there: its true duration is longer.
struct Episode {
  int compartment = 0;  // 1-based
  double t_start = 0, t_end = 0;
  bool open_start = false, open_end = false;
  [[nodiscard]] double duration() const { return t_end - t_start; }
  [[nodiscard]] bool complete() const { return !open_start && !open_end; }
};

// The cluster analysis of one series: all spheres, or one species against its own number.
struct SeriesClustering {
  double N = 0;  // spheres in the series
  int switches = 0;
  std::vector<int> sequence;  // successive cluster compartments, 1-based
  std::vector<int> steps;     // cyclic cell: +1 / -1 (mod K) per switch; others: signed jump
  std::vector<Switch> switch_list;
  std::vector<Episode> episodes;
  std::optional<double> reversal_fraction;  // among consecutive steps, fraction that reverse
  std::optional<double> mean_dwell;         // mean time between successive switches
  std::vector<double> dwell_times;
  double clustered_fraction = 0;  // fraction of analysed samples with a cluster compartment
  double mean_max_fraction = 0;   // time-mean of max_s f_s
  // One cluster, in one compartment, over the whole analysed run.
  [[nodiscard]] bool anchored() const {
    return episodes.size() == 1 && episodes.front().open_start && episodes.front().open_end;
  }
  // Cluster changes: formations after the first (a re-formation, here or elsewhere).
  [[nodiscard]] int changes() const { return episodes.empty() ? 0 : static_cast<int>(episodes.size()) - 1; }
};

struct ClusteringSummary : SeriesClustering {
  State state = State::Undecided;
  std::string rule;                              // which rule of MODEL.md §6 gave the state, with the numbers it used
  std::optional<SeriesClustering> light, heavy;  // absent for a species the gas does not have
  // Whose clusters give the run's cluster lifetimes (MODEL.md §6.2): for d-OSC the species that
  // oscillates; otherwise the first of the gas, the heavy and the light spheres that clusters.
  std::string lifetime_series = "all";
  [[nodiscard]] const SeriesClustering& lifetime_source() const;
  int samples = 0;  // samples analysed
  double t_first = 0, t_last = 0;
};

[[nodiscard]] ClusteringSummary analyse_clustering(const CountSeries& counts, const ClusteringParams& p);

}  // namespace granclock::analysis
