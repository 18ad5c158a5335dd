#pragma once
// The output layout of a run directory, declared as data in one place. Writers and readers
// (and the README's table) take file names and column names from here.
#include <string>
#include <vector>

namespace granclock::layout {

struct OutputFile {
  const char* name;
  const char* content;
};

inline constexpr OutputFile kConfig{"config.toml", "resolved configuration: every key, defaults included"};
inline constexpr OutputFile kCounts{"counts.csv", "N_l, N_h and T per compartment, every run.dt_sample"};
inline constexpr OutputFile kSummary{"summary.json", "state, switches, clustering order, dwell times, run statistics"};
inline constexpr OutputFile kPlotScript{"counts.gp", "gnuplot script that draws counts.png / counts.svg"};
inline constexpr OutputFile kPlotPng{"counts.png", "paper Fig. 3 style: light (top) and heavy (bottom) counts vs time"};
inline constexpr OutputFile kPlotSvg{"counts.svg", "the same figure as SVG"};
// MD only.
inline constexpr OutputFile kCheckpoint{"checkpoint.bin",
                                        "MD state at the last checkpoint, while the run goes (granclock md --resume)"};
inline constexpr OutputFile kSnapshots{"snapshots", "MD: snapshot_<k>.csv every md.snapshot_every samples"};

inline const std::vector<OutputFile>& run_files() {
  static const std::vector<OutputFile> files{kConfig, kCounts, kSummary, kPlotScript, kPlotPng, kPlotSvg};
  return files;
}

// An MD snapshot: one row per sphere, in the order of the initial state (id = its index there);
// the first line is a comment with the time.
inline const std::vector<std::string>& snapshot_columns() {
  static const std::vector<std::string> c{"id", "species", "x", "y", "z", "vx", "vy", "vz"};
  return c;
}
inline std::string snapshot_name(long long sample) {
  return "snapshot_" + std::to_string(sample) + ".csv";
}

// counts.csv header: t, Nl_1..Nl_K, Nh_1..Nh_K, T_1..T_K (1-based compartments).
inline std::vector<std::string> counts_columns(int K) {
  std::vector<std::string> c{"t"};
  for (const char* prefix : {"Nl_", "Nh_", "T_"})
    for (int k = 1; k <= K; ++k) c.push_back(prefix + std::to_string(k));
  return c;
}

}  // namespace granclock::layout
