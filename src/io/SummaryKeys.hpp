#pragma once
// The keys of summary.json, declared once: the writers (io/Summary.cpp, io/RunOutput.cpp,
// io/MdRunFiles.cpp) and every reader (the report, sweep collection and refinement, `cycles`,
// `md`, Python) use these names, so a renamed key is one edit and a reader cannot ask for a key
// no writer writes (test: SummaryKeys.EveryDeclaredKeyIsWritten).
#include <array>

namespace granclock::summary_key {

// The clustering analysis (clustering_json; the same for the top level, all spheres, and for each
// species under kLight / kHeavy).
inline constexpr const char* kState = "state";
inline constexpr const char* kStateRule = "state_rule";
inline constexpr const char* kSwitches = "switches";
inline constexpr const char* kSequence = "sequence";
inline constexpr const char* kSteps = "steps";
inline constexpr const char* kReversalFraction = "reversal_fraction";
inline constexpr const char* kMeanDwell = "mean_dwell";
inline constexpr const char* kDwellTimes = "dwell_times";
inline constexpr const char* kSwitchTimes = "switch_times";
inline constexpr const char* kClusteredFraction = "clustered_fraction";
inline constexpr const char* kMeanMaxFraction = "mean_max_fraction";
inline constexpr const char* kLight = "light";
inline constexpr const char* kHeavy = "heavy";
inline constexpr const char* kClusterLifetimes = "cluster_lifetimes";  // {kComplete: [...], kCensored: [...]}
inline constexpr const char* kComplete = "complete";
inline constexpr const char* kCensored = "censored";
inline constexpr const char* kTAnalysed = "t_analysed";  // [t_first, t_last]
// How clusters dissolved (dissolutions_json): {kList: [...], kLightHalfFirst: n, kDecided: n}.
inline constexpr const char* kDissolutions = "dissolutions";
inline constexpr const char* kList = "list";
inline constexpr const char* kLightHalfFirst = "light_half_first";
inline constexpr const char* kDecided = "decided";
// What ran: "md" or the flux law, and its statistics.
inline constexpr const char* kModel = "model";
inline constexpr const char* kRun = "run";

// The top-level keys of every summary.json (a reader may rely on them).
inline constexpr std::array kTopLevel{kState,       kStateRule,         kSwitches,        kSequence,
                                      kSteps,       kReversalFraction,  kMeanDwell,       kDwellTimes,
                                      kSwitchTimes, kClusteredFraction, kMeanMaxFraction, kClusterLifetimes,
                                      kTAnalysed,   kDissolutions,      kModel,           kRun};

}  // namespace granclock::summary_key
