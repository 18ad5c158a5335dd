#pragma once
// Collection: every complete run's summary.json into DIR/phase_diagram.csv (one row per run); per
// point, the share of its replicas in each state (95 % Wilson intervals), the majority where there
// is one and whether it is significant, and the mean cluster lifetime over all replicas, into
// DIR/phase_diagram_states.csv; the phase diagram (paper Fig. 1(d): a pie per point) as
// DIR/phase_diagram.gp / .png / .svg, and the lifetimes as DIR/phase_diagram_lifetime.*.
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/Ensemble.hpp"
#include "sweep/Plan.hpp"
#include "sweep/RunStore.hpp"

namespace granclock::sweep {

inline constexpr const char* kTableFile = "phase_diagram.csv";
inline constexpr const char* kStatesFile = "phase_diagram_states.csv";
inline constexpr const char* kWedgesFile = "phase_diagram_wedges.csv";
inline constexpr const char* kPlotScript = "phase_diagram.gp";
inline constexpr const char* kLifetimeScript = "phase_diagram_lifetime.gp";

struct CollectResult {
  int rows = 0;     // complete runs collected
  int failed = 0;   // runs whose latest attempt failed (not collected)
  int pending = 0;  // runs not complete yet (not collected)
  std::filesystem::path table, states;
  bool plotted = false;
  std::string plot_note;  // why there is no figure, when there is none
};

using analysis::majority_state;  // the state more than half the replicas have, else "undecided"

// Writes the table and the states file; draws the figure when plot is true and the plan has one
// or two axes (throws if gnuplot fails).
CollectResult collect(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store, bool plot);

}  // namespace granclock::sweep
