#include "io/MdRunFiles.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/ConfigKeys.hpp"
#include "io/ConfigFile.hpp"
#include "io/OutputLayout.hpp"
#include "io/RunOutput.hpp"

namespace granclock {

namespace fs = std::filesystem;

void SnapshotWriter::on_sample(const md::Run& run, std::int64_t k) {
  const auto every = run.config().md.snapshot_every;
  if (every <= 0 || k % every != 0) return;
  fs::create_directories(dir_);
  write_md_snapshot(dir_ / layout::snapshot_name(k), run.simulation());
}

void CrossingLogWriter::on_crossing(const md::Run& run, const md::Crossing& c) {
  log_.add(c, run.simulation().original_index(c.i));
}

void CheckpointWriter::on_checkpoint(const md::Run& run) {
  // The log first: the checkpoint records its length, which must be on disk.
  const std::uint64_t log_bytes = log_.flush();
  const md::RunRecord& r = run.record();
  const MdCheckpoint ck{config_toml_, run.wall_seconds(), run.simulation().state(), r.counts, r.crossings,
                        log_bytes,    r.profiles};
  if (written_ + 1 == faults_.crash_in) write_md_checkpoint_and_die_half_way(file_, ck);
  write_md_checkpoint(file_, ck);
  if (++written_ == faults_.exit_after) {
    fmt::print(stderr, "md: exiting after checkpoint {} at t = {} (--exit-after-checkpoint)\n", written_,
               run.simulation().time());
    std::fflush(nullptr);
    std::exit(3);
  }
}

namespace {

// A fresh run writes nothing before its spheres are placed (the md::Run exists): then it clears
// what an earlier run left and writes config.toml, so that a killed run can be resumed.
fs::path prepare_dir(const fs::path& dir, const Config& cfg, bool resumed) {
  if (!resumed) {
    fs::create_directories(dir);
    fs::remove(dir / layout::kCheckpoint.name);     // an old checkpoint is not ours,
    fs::remove_all(dir / layout::kSnapshots.name);  // nor are old snapshots
    write_resolved_config(cfg, dir / layout::kConfig.name);
  }
  return dir / layout::kCheckpoint.name;
}

}  // namespace

MdRunFiles::MdRunFiles(fs::path dir, const Config& cfg, const MdCheckpoint* resumed, CheckpointFaults faults)
    : dir_(std::move(dir)),
      checkpoint_file_(prepare_dir(dir_, cfg, resumed != nullptr)),
      snapshots_(dir_ / layout::kSnapshots.name),
      crossings_(dir_ / layout::kCrossings.name, resumed != nullptr, resumed ? resumed->crossings_bytes : 0),
      checkpoints_(checkpoint_file_, resolved_toml(cfg), crossings_, faults) {}

void MdRunFiles::attach(md::Run& run) {
  run.add_observer(snapshots_);
  run.add_observer(crossings_);
  run.add_observer(checkpoints_);
}

nlohmann::json MdRunFiles::finish(const md::Run& run) {
  const double wall = run.wall_seconds();
  crossings_.flush();
  const md::BoxShape& box = run.box();
  write_profiles_csv(dir_ / layout::kProfiles.name, run.record().profiles, box.compartment_length * box.Y);
  auto summary = write_run_outputs(dir_, run.config(), run.record().counts, "md", md_run_stats(run, wall));
  fs::remove(checkpoint_file_);                              // the outputs are complete
  fs::remove(fs::path(checkpoint_file_.string() + ".tmp"));  // a crashed write's leftover
  return summary;
}

namespace {

// Crossings per wall and direction, and the light fraction (summary.json "crossings").
nlohmann::json crossings_json(const md::CrossingTally& tally, const Config& cfg, const md::BoxShape& box) {
  const int K = cfg.cell.K;
  nlohmann::json walls = nlohmann::json::array();
  const bool ring = cfg.cell.cyclic || cfg.md.geometry == MdGeometry::Periodic;
  for (int w = ring ? 0 : 1; w < K; ++w) {
    const int below = (w + K - 1) % K, above = w;  // 0-based compartments at x < x_w and x > x_w
    nlohmann::json dirs;
    for (int d = 0; d < 2; ++d) {
      const int from = d == 0 ? below : above, to = d == 0 ? above : below;
      dirs[fmt::format("{}_to_{}", from + 1, to + 1)] = {{"light", tally.count(w, d, 0)},
                                                         {"heavy", tally.count(w, d, 1)}};
    }
    walls.push_back({{"x", w * box.compartment_length}, {"between", {below + 1, above + 1}}, {"crossings", dirs}});
  }
  const auto light = tally.total(0), heavy = tally.total(1);
  return {{"total", light + heavy},
          {"light", light},
          {"heavy", heavy},
          {"light_fraction", light + heavy > 0 ? static_cast<double>(light) / static_cast<double>(light + heavy) : 0.0},
          {"walls", walls}};
}

nlohmann::json engine_stats_json(const md::Simulation& sim, double wall_seconds) {
  using md::BoundaryCategory;
  using md::EventKind;
  const auto& s = sim.stats();
  nlohmann::json events, boundary;
  for (int k = 1; k < static_cast<int>(EventKind::Count); ++k)
    events[md::to_string(static_cast<EventKind>(k))] = s.events[k];
  for (int k = 0; k < static_cast<int>(BoundaryCategory::Count); ++k)
    boundary[md::to_string(static_cast<BoundaryCategory>(k))] = s.boundary[k];
  const auto pairs = static_cast<double>(s.pairs());
  const auto total = static_cast<double>(s.total());
  const auto& g = sim.grid();
  std::vector<int> layer_factors;  // the grid's layers (as planned at the last re-basing)
  layer_factors.reserve(static_cast<std::size_t>(g.cells(2)));
  for (int l = 0; l < g.cells(2); ++l) layer_factors.push_back(g.layer_factor(l));
  return {{"engine", "edmd (partition walls with window slots)"},
          {"N", sim.size()},
          {"t_end", sim.time()},
          {"events", events},
          {"boundary_events", boundary},
          {"pair_collisions", s.pairs()},
          {"tc_fired", s.tc_fired},
          {"tc_fraction", pairs > 0 ? static_cast<double>(s.tc_fired) / pairs : 0.0},
          {"tc_wall_fired", s.tc_wall_fired},
          {"wall_lifts", s.lifts},
          {"events_total", s.total()},
          {"invariant_checks", s.checks},
          {"rebases", s.rebases},
          {"syncs", s.syncs},
          {"wall_seconds", wall_seconds},
          {"events_per_s", wall_seconds > 0 ? total / wall_seconds : 0.0},
          {"collisions_per_s", wall_seconds > 0 ? pairs / wall_seconds : 0.0},
          {"final_energy", {{"kinetic", sim.kinetic_energy()}, {"potential", sim.potential_energy()}}},
          {"grid", {g.cells(0), g.cells(1), g.cells(2)}},
          {"grid_layer_factors", layer_factors}};
}

}  // namespace

nlohmann::json md_run_stats(const md::Run& run, double wall_seconds) {
  nlohmann::json stats = engine_stats_json(run.simulation(), wall_seconds);
  stats["crossings"] = crossings_json(run.record().crossings, run.config(), run.box());
  stats["profile_samples"] = run.record().profiles.samples;
  return stats;
}

MdCheckpoint read_resume_checkpoint(const fs::path& dir, const Config& cfg) {
  const fs::path file = dir / layout::kCheckpoint.name;
  MdCheckpoint ck;
  try {
    ck = read_md_checkpoint(file);
  } catch (const std::runtime_error& e) {
    throw ConfigError(fmt::format("md --resume: {}", e.what()));
  }
  if (ck.config_toml != resolved_toml(cfg)) {
    throw ConfigError(fmt::format("md --resume: {} does not belong to {} (the configuration differs)", file.string(),
                                  (dir / layout::kConfig.name).string()));
  }
  return ck;
}

}  // namespace granclock
