#pragma once
// An MD run of a configuration, as a library unit: the engine driven to run.t_end with the
// samples of docs/MODEL.md §4 (counts every run.dt_sample, profiles after run.t_skip), the
// crossings tallied, progress measured, and the moments where the engine's state is complete
// (re-basings) offered for checkpoints. No I/O: outputs, checkpoints and progress lines are
// observers (io/MdRunFiles for the files of `granclock md`), so the CLI, the sweep's runs and the
// Python module drive the same loop, and a new output is one RunObserver.
#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include "analysis/Counts.hpp"
#include "core/Config.hpp"
#include "md/MdSystem.hpp"
#include "md/Simulation.hpp"
#include "md/observables/Observables.hpp"

namespace granclock::md {

// What a run has collected besides the engine's state; a checkpoint saves it, a resume restores it.
struct RunRecord {
  CountSeries counts;           // every sample taken so far (sample k at k run.dt_sample, the last at t_end)
  CrossingTally crossings;      // window crossings per wall, direction and species
  ProfileAccumulator profiles;  // n_i(z), T_i(z) summed over the samples after run.t_skip
};

// Where a run stands, for a progress observer.
struct RunProgress {
  double t = 0, t_end = 0;
  double wall_seconds = 0;           // of this process's part of the run
  double events_per_s = 0;           // over that part
  double collisions_per_sphere = 0;  // per unit time (NaN before time has advanced)
  double eta_seconds = 0;            // NaN before time has advanced
};

class Run;

// One output or monitor of a run. Every hook does nothing by default; they are called in the order
// the observers were added.
class RunObserver {
 public:
  RunObserver() = default;
  RunObserver(const RunObserver&) = default;
  RunObserver& operator=(const RunObserver&) = default;
  RunObserver(RunObserver&&) = default;
  RunObserver& operator=(RunObserver&&) = default;
  virtual ~RunObserver() = default;
  // Sample k was just taken (run.record().counts holds it, the engine is at its time).
  virtual void on_sample(const Run& /*run*/, std::int64_t /*k*/) {}
  // A sphere crossed a window (sphere indices as in the engine: Simulation::original_index).
  virtual void on_crossing(const Run& /*run*/, const Crossing& /*c*/) {}
  // A moment where run.simulation().state() is complete: every md.checkpoint_every re-basings of
  // the time origin, and at the re-basing where a requested stop takes effect. A run resumed from
  // the state and the record saved here continues bit for bit.
  virtual void on_checkpoint(const Run& /*run*/) {}
  // A stop was asked for; the run ends at the next re-basing (every md.rebase_events events at most).
  virtual void on_stop_requested(const Run& /*run*/) {}
  // Every md.progress_interval seconds of wall time (0: never).
  virtual void on_progress(const Run& /*run*/, const RunProgress& /*p*/) {}
  // The run reached run.t_end (not called when it stopped early).
  virtual void on_finish(const Run& /*run*/) {}
};

enum class RunEnd { Finished, Stopped };

class Run {
 public:
  // A fresh run from md::initial_state(cfg). Throws std::invalid_argument naming the key when the
  // configuration cannot run (check_md_config, or spheres that cannot be placed).
  explicit Run(const Config& cfg);
  // A run continued from a checkpoint's engine state and record; `wall_before` is the wall time
  // spent on it so far (for the rates of the summary).
  Run(const Config& cfg, const EngineState& state, RunRecord record, double wall_before);
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;
  Run(Run&&) = delete;
  Run& operator=(Run&&) = delete;
  ~Run() = default;

  // Observers are not owned and must outlive run().
  void add_observer(RunObserver& observer) { observers_.push_back(&observer); }
  // Polled between slices of engine work (at least every ~0.2 s of wall time): once it returns
  // true, the run stops at the next re-basing, after the observers' on_checkpoint.
  void set_stop_request(std::function<bool()> requested) { stop_requested_ = std::move(requested); }

  // Runs to run.t_end (Finished) or to the re-basing after a stop request (Stopped). A stopped run
  // may be run() again and continues exactly as if it had not stopped. Throws std::runtime_error
  // when simulated time stops advancing (a Zeno sequence: 1e8 events within 1e-6 time units).
  RunEnd run();

  [[nodiscard]] const Config& config() const { return cfg_; }
  [[nodiscard]] const BoxShape& box() const { return box_; }
  [[nodiscard]] const Simulation& simulation() const { return sim_; }
  [[nodiscard]] const RunRecord& record() const { return record_; }
  [[nodiscard]] bool finished() const;
  // Wall time spent on the run, its earlier parts (before a resume) included.
  [[nodiscard]] double wall_seconds() const;

 private:
  using Clock = std::chrono::steady_clock;
  void hook_engine();
  void on_rebase();
  void poll_stop();
  void take_sample();
  void advance_to(double t);
  void check_progress(Clock::time_point now);
  [[nodiscard]] RunProgress progress(Clock::time_point now) const;

  Config cfg_;
  BoxShape box_;
  Simulation sim_;
  RunRecord record_;
  std::vector<RunObserver*> observers_;
  std::function<bool()> stop_requested_;
  double wall_before_ = 0;
  Clock::time_point start_ = Clock::now(), last_progress_ = start_;
  double t_first_ = 0;
  std::uint64_t events_first_ = 0, pairs_first_ = 0;
  std::uint64_t rebases_seen_ = 0;  // a sync (a re-basing at an event count) leaves it unchanged
  std::uint64_t budget_ = 20000;    // events per engine slice, adapted to ~a tenth of the progress interval
  bool stopping_ = false, told_stop_ = false, paused_ = false;
  double t_watch_ = 0;  // the Zeno watchdog: time and events when time last advanced
  std::uint64_t events_watch_ = 0;
};

}  // namespace granclock::md
