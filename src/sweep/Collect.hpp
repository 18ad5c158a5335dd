#pragma once
// Collection: every complete run's summary.json into DIR/phase_diagram.csv (one row per run), the
// majority state of each point into DIR/phase_diagram_states.csv, and the phase diagram (paper
// Fig. 1(d) style) as DIR/phase_diagram.gp / .png / .svg.
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/Plan.hpp"
#include "sweep/RunStore.hpp"

namespace granclock::sweep {

inline constexpr const char* kTableFile = "phase_diagram.csv";
inline constexpr const char* kStatesFile = "phase_diagram_states.csv";
inline constexpr const char* kPlotScript = "phase_diagram.gp";

struct CollectResult {
  int rows = 0;     // complete runs collected
  int failed = 0;   // runs whose latest attempt failed (not collected)
  int pending = 0;  // runs not complete yet (not collected)
  std::filesystem::path table, states;
  bool plotted = false;
  std::string plot_note;  // why there is no figure, when there is none
};

// The state of a point from its replicas: the state more than half of them have, else "undecided".
[[nodiscard]] std::string majority_state(const std::vector<std::string>& states);

// Writes the table and the states file; draws the figure when plot is true and the plan has one
// or two axes (throws if gnuplot fails).
CollectResult collect(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store, bool plot);

}  // namespace granclock::sweep
