#include "analysis/Clustering.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

namespace granclock::analysis {

std::string to_string(State s) {
  switch (s) {
    case State::ASY:
      return "ASY";
    case State::HOM:
      return "HOM";
    case State::OSC:
      return "OSC";
    case State::DOSC:
      return "d-OSC";
    case State::SLOW:
      return "SLOW";
    case State::Undecided:
      return "undecided";
  }
  return "undecided";
}

namespace {

using Occupancy = std::function<double(std::size_t sample, int compartment)>;

// Steps, reversal fraction and dwell times from the switches (MODEL.md §6).
void order_statistics(SeriesClustering& s, int K, bool cyclic) {
  for (const auto& sw : s.switch_list) {
    int d = sw.to - sw.from;
    if (cyclic) {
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
}

// One series over the analysed samples: a cluster forms where the fraction exceeds f_c and lives
// until it falls below f_dissolve; a switch is a cluster in another compartment than the last.
SeriesClustering analyse_series(const CountSeries& c, const ClusteringParams& p, double N, const Occupancy& n) {
  SeriesClustering s;
  s.N = N;
  const int K = c.K;
  int last = -1;  // compartment of the last cluster (0-based), -1: none seen yet
  bool open = false;
  std::size_t samples = 0, clustered = 0;
  double max_sum = 0, t_prev = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.t[i] < p.t_skip) continue;
    const bool first = samples++ == 0;
    int above = -1;
    double fmax = 0;
    for (int k = 0; k < K; ++k) {
      const double f = n(i, k) / N;
      fmax = std::max(fmax, f);
      if (f > p.f_c) above = k;  // f_c > 1/2 makes it unique; otherwise the last one wins
    }
    max_sum += fmax;
    t_prev = c.t[i];
    if (open && (above >= 0 && above != last)) open = false;  // another compartment took over
    if (open && n(i, last) / N < p.f_dissolve) {
      open = false;
      s.episodes.back().t_end = c.t[i];
    }
    if (!open && above >= 0) {
      if (!s.episodes.empty() && s.episodes.back().t_end < s.episodes.back().t_start) s.episodes.back().t_end = c.t[i];
      s.episodes.push_back({above + 1, c.t[i], -1.0, first, false});
      if (last < 0) {
        s.sequence.push_back(above + 1);
      } else if (above != last) {
        s.switch_list.push_back({c.t[i], last + 1, above + 1});
        s.sequence.push_back(above + 1);
      }
      open = true;
      last = above;
    }
    if (above >= 0) ++clustered;
  }
  if (open) {
    s.episodes.back().t_end = t_prev;
    s.episodes.back().open_end = true;
  }
  s.switches = static_cast<int>(s.switch_list.size());
  if (samples == 0) return s;
  s.clustered_fraction = double(clustered) / double(samples);
  s.mean_max_fraction = max_sum / double(samples);
  order_statistics(s, K, p.cyclic);
  return s;
}

std::string series_text(const char* name, const SeriesClustering& s) {
  std::string seq;
  for (const auto& e : s.episodes) seq += fmt::format("{}{}", seq.empty() ? "" : "-", e.compartment);
  if (s.episodes.empty()) return fmt::format("{}: no cluster (mean max fraction {:.2f})", name, s.mean_max_fraction);
  if (s.anchored()) return fmt::format("{}: anchored in {}", name, s.episodes.front().compartment);
  return fmt::format("{}: {} cluster(s) {}, {} switch(es)", name, s.episodes.size(), seq, s.switches);
}

// The state from the three series (MODEL.md §6), with the rule that decided it.
void decide_state(ClusteringSummary& s, const ClusteringParams& p) {
  std::vector<std::pair<const char*, const SeriesClustering*>> species;
  if (s.light) species.emplace_back("light", &*s.light);
  if (s.heavy) species.emplace_back("heavy", &*s.heavy);
  std::string why = series_text("all", s);
  for (const auto& [name, sp] : species) why += "; " + series_text(name, *sp);

  bool anchor = s.anchored(), moving_species = false, moves = s.switches >= 2, clusters = !s.episodes.empty();
  int most_changes = s.changes();
  for (const auto& [name, sp] : species) {
    anchor = anchor || sp->anchored();
    moving_species = moving_species || (!sp->anchored() && sp->changes() >= 2);
    moves = moves || sp->switches >= 2;
    clusters = clusters || !sp->episodes.empty();
    most_changes = std::max(most_changes, sp->changes());
  }
  s.lifetime_series = "all";
  if (s.episodes.empty()) {
    if (s.heavy && !s.heavy->episodes.empty()) {
      s.lifetime_series = "heavy";
    } else if (s.light && !s.light->episodes.empty()) {
      s.lifetime_series = "light";
    }
  }
  if (anchor && moving_species) {
    for (const auto& [name, sp] : species)
      if (!sp->anchored() && sp->changes() >= 2) s.lifetime_series = name;
    s.state = State::DOSC;
    s.rule = "d-OSC: a cluster stays all run while a species re-forms at least twice (" + why + ")";
  } else if (anchor) {
    s.state = State::ASY;
    s.rule = "ASY: a cluster stays all run and no species re-forms twice (" + why + ")";
  } else if (moves) {
    s.state = State::OSC;
    s.rule = "OSC: nothing stays all run and a cluster switches at least twice (" + why + ")";
  } else if (!clusters && s.mean_max_fraction - 1.0 / p.K < p.hom_tol) {
    s.state = State::HOM;
    s.rule = "HOM: no cluster of the gas or of either species (" + why + ")";
  } else if (clusters && most_changes <= 1) {
    s.state = State::SLOW;
    s.rule = "SLOW: at most one cluster change in the run, its lifetime is of the order of the run (" + why + ")";
  } else if (clusters) {
    s.state = State::Undecided;
    s.rule = "undecided: clusters re-form in place at least twice but never switch twice (" + why + ")";
  } else {
    s.state = State::Undecided;
    s.rule = fmt::format("undecided: no cluster, but the mean max fraction {:.3f} is not within {} of 1/K ({})",
                         s.mean_max_fraction, p.hom_tol, why);
  }
}

}  // namespace

const SeriesClustering& ClusteringSummary::lifetime_source() const {
  if (lifetime_series == "heavy" && heavy) return *heavy;
  if (lifetime_series == "light" && light) return *light;
  return *this;
}

ClusteringSummary analyse_clustering(const CountSeries& c, const ClusteringParams& p) {
  ClusteringSummary s;
  std::size_t first = 0;
  while (first < c.size() && c.t[first] < p.t_skip) ++first;
  const double N0 = p.N0 > 0 ? p.N0 : (c.size() ? c.total(0) : 0.0);
  static_cast<SeriesClustering&>(s) =
      analyse_series(c, p, N0, [&](std::size_t i, int k) { return c.Nl[i][k] + c.Nh[i][k]; });
  for (std::size_t i = first; i < c.size(); ++i) {
    if (s.samples++ == 0) s.t_first = c.t[i];
    s.t_last = c.t[i];
  }
  if (s.samples == 0) {
    s.rule = "undecided: no sample after run.t_skip";
    return s;
  }
  double Nl = 0, Nh = 0;  // each species' number is conserved: take it from the first analysed sample
  for (int k = 0; k < c.K; ++k) Nl += c.Nl[first][k], Nh += c.Nh[first][k];
  if (Nl > 0) s.light = analyse_series(c, p, Nl, [&](std::size_t i, int k) { return c.Nl[i][k]; });
  if (Nh > 0) s.heavy = analyse_series(c, p, Nh, [&](std::size_t i, int k) { return c.Nh[i][k]; });
  decide_state(s, p);
  return s;
}

}  // namespace granclock::analysis
