#include "analysis/Clustering.hpp"

#include <algorithm>

namespace granclock::analysis {

std::string to_string(State s) {
  switch (s) {
    case State::ASY:
      return "ASY";
    case State::HOM:
      return "HOM";
    case State::OSC:
      return "OSC";
    case State::Undecided:
      return "undecided";
  }
  return "undecided";
}

ClusteringSummary analyse_clustering(const CountSeries& c, const ClusteringParams& p) {
  ClusteringSummary s;
  const int K = c.K;
  const double N0 = p.N0 > 0 ? p.N0 : (c.size() ? c.total(0) : 0.0);
  int current = -1;  // cluster compartment (0-based), -1: none seen yet
  bool first = true;
  std::size_t clustered = 0;
  double max_sum = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.t[i] < p.t_skip) continue;
    if (first) s.t_first = c.t[i];
    first = false;
    s.t_last = c.t[i];
    ++s.samples;
    int cluster = -1;
    double fmax = 0;
    for (int k = 0; k < K; ++k) {
      const double f = (c.Nl[i][k] + c.Nh[i][k]) / N0;
      fmax = std::max(fmax, f);
      if (f > p.f_c) cluster = k;  // f_c > 1/2 would make it unique; otherwise the last one wins
    }
    max_sum += fmax;
    if (cluster < 0) continue;
    ++clustered;
    if (current < 0) {
      s.sequence.push_back(cluster + 1);
    } else if (cluster != current) {
      s.switch_list.push_back({c.t[i], current + 1, cluster + 1});
      s.sequence.push_back(cluster + 1);
    }
    current = cluster;
  }
  s.switches = static_cast<int>(s.switch_list.size());
  if (s.samples == 0) return s;
  s.clustered_fraction = double(clustered) / s.samples;
  s.mean_max_fraction = max_sum / s.samples;

  for (const auto& sw : s.switch_list) {
    int d = sw.to - sw.from;
    if (p.cyclic) {
      d = ((d % K) + K) % K;  // 1..K-1
      if (2 * d > K) d -= K;  // the shorter way round: +1 forward, -1 backward (K = 2: always +1)
    }
    s.steps.push_back(d);
  }
  if (s.steps.size() >= 2) {
    int rev = 0;
    for (std::size_t i = 1; i < s.steps.size(); ++i) rev += (s.steps[i] > 0) != (s.steps[i - 1] > 0);
    s.reversal_fraction = double(rev) / double(s.steps.size() - 1);
  }
  for (std::size_t i = 1; i < s.switch_list.size(); ++i)
    s.dwell_times.push_back(s.switch_list[i].t - s.switch_list[i - 1].t);
  if (!s.dwell_times.empty()) {
    double sum = 0;
    for (double d : s.dwell_times) sum += d;
    s.mean_dwell = sum / double(s.dwell_times.size());
  }

  if (s.switches >= 2) {
    s.state = State::OSC;
  } else if (s.switches == 0 && clustered == std::size_t(s.samples)) {
    s.state = State::ASY;
  } else if (clustered == 0 && s.mean_max_fraction - 1.0 / K < p.hom_tol) {
    s.state = State::HOM;
  } else {
    s.state = State::Undecided;
  }
  return s;
}

}  // namespace granclock::analysis
