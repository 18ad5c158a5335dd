#include "md/Run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granclock::md {

namespace {

const Config& checked(const Config& cfg) {
  check_md_config(cfg);
  return cfg;
}

RunRecord empty_record(const Config& cfg, const BoxShape& box) {
  RunRecord r;
  r.counts.K = box.K;
  r.crossings = CrossingTally(box.K);
  r.profiles = ProfileAccumulator(box.K, cfg.md.profile_dz);
  return r;
}

// Watchdog: simulated time must advance. A sequence of ever shorter collisions (a Zeno sequence)
// would otherwise keep the run busy for ever; 1e8 events in less than 1e-6 of simulated time
// never happen otherwise (1e8 events are of order one collision per sphere even for the largest
// allowed N0).
constexpr std::uint64_t kWatchEvents = 100'000'000;
constexpr double kWatchTime = 1e-6;

}  // namespace

Run::Run(const Config& cfg)
    : cfg_(checked(cfg)),
      box_(box_shape(cfg_)),
      sim_(make_setup(cfg_), initial_state(cfg_)),
      record_(empty_record(cfg_, box_)) {
  hook_engine();
}

Run::Run(const Config& cfg, const EngineState& state, RunRecord record, double wall_before)
    : cfg_(checked(cfg)),
      box_(box_shape(cfg_)),
      sim_(make_setup(cfg_), state),
      record_(std::move(record)),
      wall_before_(wall_before) {
  hook_engine();
}

void Run::hook_engine() {
  sim_.set_crossing_observer([this](const Crossing& c) {
    record_.crossings.add(c, box_.compartment_length);
    for (auto* o : observers_) o->on_crossing(*this, c);
  });
  sim_.set_rebase_hook([this](const Simulation& /*s*/) { on_rebase(); });
  rebases_seen_ = sim_.stats().rebases;
}

bool Run::finished() const {
  return !record_.counts.t.empty() && record_.counts.t.back() >= cfg_.run.t_end;
}

double Run::wall_seconds() const {
  return wall_before_ + std::chrono::duration<double>(Clock::now() - start_).count();
}

// Checkpoints at re-basings, where the engine's state is complete (see md::EngineState): a run
// resumed from one continues bit for bit. The samples taken so far travel with it.
void Run::on_rebase() {
  const bool origin = sim_.stats().rebases != rebases_seen_;
  rebases_seen_ = sim_.stats().rebases;
  const auto every = static_cast<std::uint64_t>(cfg_.md.checkpoint_every);
  const bool due = origin && every > 0 && sim_.stats().rebases % every == 0;
  poll_stop();
  if (!due && !stopping_) return;
  for (auto* o : observers_) o->on_checkpoint(*this);
  if (stopping_) {
    sim_.pause_after_rebase();
    paused_ = true;
  }
}

void Run::poll_stop() {
  if (!stopping_ && stop_requested_ && stop_requested_()) stopping_ = true;
  if (stopping_ && !told_stop_) {
    told_stop_ = true;
    for (auto* o : observers_) o->on_stop_requested(*this);
  }
}

void Run::take_sample() {
  const auto k = static_cast<std::int64_t>(record_.counts.size());
  auto c = sample_compartments(sim_, box_);
  record_.counts.push(sim_.time(), std::move(c.Nl), std::move(c.Nh), std::move(c.T));
  if (sim_.time() >= cfg_.run.t_skip) record_.profiles.add_sample(sim_);
  for (auto* o : observers_) o->on_sample(*this, k);
}

RunProgress Run::progress(Clock::time_point now) const {
  RunProgress p;
  p.t = sim_.time();
  p.t_end = cfg_.run.t_end;
  p.wall_seconds = std::chrono::duration<double>(now - start_).count();
  const double t_done = sim_.time() - t_first_;
  p.events_per_s = static_cast<double>(sim_.stats().total() - events_first_) / std::max(p.wall_seconds, 1e-9);
  // Collisions per sphere per unit time: each pair collision involves two spheres.
  p.collisions_per_sphere = t_done > 0 ? 2.0 * static_cast<double>(sim_.stats().pairs() - pairs_first_) /
                                             (static_cast<double>(sim_.size()) * t_done)
                                       : std::nan("");
  p.eta_seconds = t_done > 0 ? p.wall_seconds * (p.t_end - p.t) / t_done : std::nan("");
  return p;
}

void Run::check_progress(Clock::time_point now) {
  poll_stop();
  const double interval = cfg_.md.progress_interval;
  if (interval > 0 && std::chrono::duration<double>(now - last_progress_).count() >= interval) {
    last_progress_ = now;
    const RunProgress p = progress(now);
    for (auto* o : observers_) o->on_progress(*this, p);
  }
}

// Engine slices bounded by events (not only by simulated time), with a budget adapted to take
// about a tenth of the progress interval, so that progress and stop requests are seen on time
// however slowly simulated time runs. Slicing does not perturb the trajectory.
void Run::advance_to(double t) {
  const double interval = cfg_.md.progress_interval;
  const double target = interval > 0 ? 0.1 * interval : 0.2;
  while (sim_.time() < t) {
    const auto slice_start = Clock::now();
    const bool reached = sim_.run_until(t, budget_);
    const auto now = Clock::now();
    const double slice_wall = std::chrono::duration<double>(now - slice_start).count();
    // The budget grows only when it was what ended the slice: a fast stretch of reaching the
    // sample times must not leave a budget too large for a slow stretch that follows.
    if (slice_wall > 2 * target && budget_ > 1000) budget_ /= 2;
    if (!reached && !paused_ && slice_wall < 0.5 * target && budget_ < (std::uint64_t{1} << 40)) budget_ *= 2;
    if (sim_.time() > t_watch_ + kWatchTime) {
      t_watch_ = sim_.time();
      events_watch_ = sim_.stats().total();
    } else if (sim_.stats().total() - events_watch_ > kWatchEvents) {
      throw std::runtime_error(fmt::format(
          "md: simulated time is stuck at t = {:.17g}: {} events advanced it by less than {:g} (a sequence of "
          "ever shorter collisions, e.g. a sphere caught at a window rim); the run is stopped",
          sim_.time(), sim_.stats().total() - events_watch_, kWatchTime));
    }
    if (paused_) return;
    check_progress(now);
  }
}

RunEnd Run::run() {
  start_ = last_progress_ = Clock::now();
  t_first_ = t_watch_ = sim_.time();
  events_first_ = events_watch_ = sim_.stats().total();
  pairs_first_ = sim_.stats().pairs();
  stopping_ = told_stop_ = false;
  const double t_end = cfg_.run.t_end, dt = cfg_.run.dt_sample;
  const auto n_samples = static_cast<std::int64_t>(std::floor(t_end / dt + 1e-9));
  // Sample k is taken at k dt (k = 0: the initial state), the last one at t_end.
  for (auto k = static_cast<std::int64_t>(record_.counts.size()); k <= n_samples + 1; ++k) {
    const double t = k <= n_samples ? static_cast<double>(k) * dt : t_end;
    if (k > n_samples && t <= record_.counts.t.back()) break;
    advance_to(t);
    if (paused_) {  // at the re-basing of a stop
      paused_ = false;
      wall_before_ = wall_seconds();
      start_ = Clock::now();
      return RunEnd::Stopped;
    }
    take_sample();
  }
  for (auto* o : observers_) o->on_finish(*this);
  return RunEnd::Finished;
}

}  // namespace granclock::md
