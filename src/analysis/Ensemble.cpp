#include "analysis/Ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace granclock::analysis {

const std::vector<std::string>& state_names() {
  static const std::vector<std::string> names{"ASY", "HOM", "OSC", "d-OSC", "SLOW", "undecided"};
  return names;
}

double shown_lifetime(const EnsemblePoint& e) {
  const double v = std::isfinite(e.lifetime.mean) ? e.lifetime.mean : e.lifetime.ci.lo;
  return v > 0 && std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
}

std::string majority_state(const std::vector<std::string>& states) {
  std::map<std::string, int> votes;
  for (const auto& s : states) ++votes[s];
  for (const auto& [s, n] : votes)
    if (2 * n > static_cast<int>(states.size())) return s;
  return "undecided";
}

ReplicaResult replica_result(const ClusteringSummary& s) {
  ReplicaResult r;
  r.state = to_string(s.state);
  for (const auto& e : s.lifetime_source().episodes) (e.complete() ? r.complete : r.censored).push_back(e.duration());
  r.analysed = s.t_last - s.t_first;
  return r;
}

EnsemblePoint summarise_ensemble(const std::vector<ReplicaResult>& replicas) {
  EnsemblePoint e;
  e.replicas = static_cast<int>(replicas.size());
  std::vector<std::string> states;
  std::vector<double> complete, censored;
  for (const auto& r : replicas) {
    states.push_back(r.state);
    complete.insert(complete.end(), r.complete.begin(), r.complete.end());
    censored.insert(censored.end(), r.censored.begin(), r.censored.end());
    e.run_length += r.analysed;
  }
  if (e.replicas > 0) e.run_length /= e.replicas;
  for (const auto& name : state_names()) {
    StateShare s;
    s.state = name;
    s.runs = static_cast<int>(std::count(states.begin(), states.end(), name));
    s.fraction = e.replicas ? double(s.runs) / e.replicas : 0.0;
    s.ci = wilson_interval(s.runs, e.replicas);
    e.shares.push_back(s);
  }
  e.majority = majority_state(states);
  e.majority_runs = static_cast<int>(std::count(states.begin(), states.end(), e.majority));
  e.significant = e.replicas > 0 && e.majority != "undecided" && wilson_interval(e.majority_runs, e.replicas).lo > 0.5;
  e.lifetime = exponential_lifetime(complete, censored);
  const bool any_cluster = !complete.empty() || !censored.empty();
  e.lifetime_is_bound = any_cluster && e.lifetime.completed == 0;
  e.lifetime_beyond_run = any_cluster && e.lifetime.ci.lo > e.run_length;
  return e;
}

}  // namespace granclock::analysis
