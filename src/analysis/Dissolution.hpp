#pragma once
// How a cluster empties (the paper: light spheres leave a cluster before the heavy ones): for each
// switch of the cluster compartment, when the light and the heavy count of the old cluster fell
// to half of what it held at its fullest, and which species made up the first half of the outflow.
// Shared by MD and flux model (summary.json "dissolutions").
#include <vector>

#include "analysis/Clustering.hpp"
#include "analysis/Counts.hpp"

namespace granclock::analysis {

struct Dissolution {
  int compartment = 0;            // 1-based: the cluster compartment that empties
  double t_switch = 0;            // the switch that ends it
  double t_full = 0;              // the sample at which it held the most spheres (since it became the cluster)
  double light0 = 0, heavy0 = 0;  // its counts then
  double t_light_half = 0, t_heavy_half = 0;  // first samples with at most half of light0 / heavy0 (NaN: never)
  // When half of all its spheres had gone (first such sample; NaN: never): how many light and heavy
  // ones had left since t_full (heavy_gone < 0: heavy spheres were still arriving).
  double t_half = 0, light_gone = 0, heavy_gone = 0;
};

// One entry per switch in s.switch_list (the series from which s was computed).
[[nodiscard]] std::vector<Dissolution> cluster_dissolutions(const CountSeries& counts, const ClusteringSummary& s);

}  // namespace granclock::analysis
