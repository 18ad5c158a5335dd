#pragma once
// A point of a phase diagram as a measurement over its replicas (docs/MODEL.md §6.4): the share of
// runs in each state with its 95 % interval, a majority only where it is significant, and the
// cluster lifetime from the episodes of every replica, censored where a run cut them.
#include <string>
#include <vector>

#include "analysis/Clustering.hpp"
#include "analysis/Statistics.hpp"

namespace granclock::analysis {

// Every state a run can be given (to_string(State)), in the order figures and tables list them.
[[nodiscard]] const std::vector<std::string>& state_names();

struct ReplicaResult {
  std::string state;                       // to_string(State)
  std::vector<double> complete, censored;  // the run's cluster lifetimes (ClusteringSummary::lifetime_source)
  double analysed = 0;                     // the analysed duration of the run (t_last - t_first)
};

// A run's result from its cluster analysis: what summary.json keeps of it (io/Summary reads it back),
// for runs that never write one (the flux model's seeds at a point).
[[nodiscard]] ReplicaResult replica_result(const ClusteringSummary& s);

struct StateShare {
  std::string state;
  int runs = 0;
  double fraction = 0;
  Interval ci;  // Wilson, 95 %
};

struct EnsemblePoint {
  int replicas = 0;
  std::vector<StateShare> shares;  // one per state_names(), in that order
  std::string majority;            // the state more than half the replicas have, else "undecided"
  int majority_runs = 0;
  bool significant = false;   // the majority's share has its 95 % interval above 1/2
  LifetimeEstimate lifetime;  // exponential MLE over all replicas' episodes
  double run_length = 0;      // the mean analysed duration of a replica
  // No cluster ended (there were clusters): the lifetime is only its lower bound.
  bool lifetime_is_bound = false;
  // The lifetime's 95 % lower bound exceeds the run length: "ASY" here only says that no change
  // was seen. A late cluster cut by the run's end leaves a bound shorter than a run: not beyond.
  bool lifetime_beyond_run = false;
};

// The lifetime a figure colours a point by: the estimate, or its lower bound where no cluster
// ended; NaN where neither is positive (no cluster, or clusters of no duration).
[[nodiscard]] double shown_lifetime(const EnsemblePoint& e);

// No cluster ended, and the lower bound is shorter than a run (a late cluster cut by the run's end):
// where a lifetime figure circles the point instead of marking it as beyond the run.
[[nodiscard]] inline bool lifetime_bound_within_run(const EnsemblePoint& e) {
  return e.lifetime_is_bound && !e.lifetime_beyond_run;
}

// The state more than half of `states` have, else "undecided".
[[nodiscard]] std::string majority_state(const std::vector<std::string>& states);

[[nodiscard]] EnsemblePoint summarise_ensemble(const std::vector<ReplicaResult>& replicas);

}  // namespace granclock::analysis
