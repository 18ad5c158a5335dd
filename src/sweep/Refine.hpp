#pragma once
// Refinement of a sweep along one numeric axis (docs/SWEEP.md): between neighbouring points whose
// majority states differ, the midpoint is added, round after round, until neighbours are at most
// STEP apart. Refined points are runs like any other (ids and seeds from their configuration), so
// a refinement resumes like a sweep; their values are kept in DIR/refined_points.csv, which
// --collect, --status and --slurm read too.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sweep/LocalRunner.hpp"
#include "sweep/Plan.hpp"
#include "sweep/RunStore.hpp"

namespace granclock::sweep {

inline constexpr const char* kRefinedFile = "refined_points.csv";

struct RefineSpec {
  int axis = -1;  // index into plan.axes (a numeric axis)
  double step = 0;
};

// "AXIS:STEP", e.g. "drive.v_prime:0.0125". Throws ConfigError naming --refine, the axis and the range.
[[nodiscard]] RefineSpec parse_refine(const std::string& text, const SweepPlan& plan);

// The refined points of DIR (as axis values, in the order they were added); the file's header
// must name the plan's axes.
[[nodiscard]] std::vector<std::vector<ConfigValue>> refined_points(const SweepPlan& plan, const RunStore& store);

// The plan's points and the refined ones of DIR (in the order they were added): every run.
[[nodiscard]] std::vector<SweepRun> all_runs(const SweepPlan& plan, const RunStore& store);

// The majority state of each point with a complete run (analysis::majority_state of its replicas).
[[nodiscard]] std::map<int, std::string> point_majorities(const std::vector<SweepRun>& runs, const RunStore& store);

// The midpoints one round adds: for each line of points along the axis (the other axes fixed),
// between neighbours with known, different majorities more than STEP apart. Pure.
[[nodiscard]] std::vector<std::vector<ConfigValue>> refinement_points(const std::vector<SweepRun>& runs,
                                                                      const std::map<int, std::string>& majority,
                                                                      const RefineSpec& spec);

// Appends points to DIR/refined_points.csv (written atomically).
void add_refined_points(const SweepPlan& plan, const RunStore& store,
                        const std::vector<std::vector<ConfigValue>>& points);

// One round of refine_locally: its runs and how they went, and the points it adds for the next.
struct RefineRound {
  int round = 0;
  std::vector<SweepRun> runs;
  LocalResult result;
  std::vector<std::vector<ConfigValue>> fresh;  // empty: the refinement is done
};

// Runs every run of the plan (refined points included) locally, then adds the refinement points
// and runs them, round after round, until a round adds none. Runs another process holds are
// waited for, however long (their states decide the next round; a claim dies with its process).
// after_round sees each round before its points are added; returning false stops. Returns the
// last round.
RefineRound refine_locally(const SweepPlan& plan, const RunStore& store, const RefineSpec& spec, LocalOptions options,
                           const std::function<bool(const RefineRound&)>& after_round);

}  // namespace granclock::sweep
