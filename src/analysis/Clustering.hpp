#pragma once
// States and clustering order from compartment counts (docs/MODEL.md §6), shared by MD and flux model.
#include <optional>
#include <string>
#include <vector>

#include "analysis/Counts.hpp"

namespace granclock::analysis {

enum class State { ASY, HOM, OSC, Undecided };
[[nodiscard]] std::string to_string(State s);

struct ClusteringParams {
  int K = 3;
  bool cyclic = true;
  double N0 = 0;         // total number of spheres; <= 0: taken from the first sample
  double f_c = 0.6;      // cluster threshold on f_s = N_s / N0
  double hom_tol = 0.1;  // HOM: mean over time of max_s f_s within hom_tol of 1/K
  double t_skip = 0;     // samples with t < t_skip are ignored
};

struct Switch {
  double t;      // first sample at which the new cluster compartment is seen
  int from, to;  // 1-based compartments
};

struct ClusteringSummary {
  State state = State::Undecided;
  int switches = 0;
  std::vector<int> sequence;  // successive cluster compartments, 1-based
  std::vector<int> steps;     // cyclic cell: +1 / -1 (mod K) per switch; others: signed jump
  std::vector<Switch> switch_list;
  std::optional<double> reversal_fraction;  // among consecutive steps, fraction that reverse
  std::optional<double> mean_dwell;         // mean time between successive switches
  std::vector<double> dwell_times;
  double clustered_fraction = 0;  // fraction of analysed samples with a cluster compartment
  double mean_max_fraction = 0;   // time-mean of max_s f_s
  int samples = 0;                // samples analysed
  double t_first = 0, t_last = 0;
};

[[nodiscard]] ClusteringSummary analyse_clustering(const CountSeries& counts, const ClusteringParams& p);

}  // namespace granclock::analysis
