#pragma once
// The files of an MD run directory (names in io/OutputLayout.hpp), written by observers of an
// md::Run: crossings.csv as crossings happen, snapshots every md.snapshot_every samples, the
// checkpoint at the run's checkpoint moments, and at the end profiles.csv, counts.csv and
// summary.json. `granclock md` and the Python module use them alike.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "io/MdCheckpoint.hpp"
#include "io/MdOutputs.hpp"
#include "md/Run.hpp"

namespace granclock {

// Writes DIR/snapshots/snapshot_<k>.xyz at every sample k that is a multiple of md.snapshot_every.
class SnapshotWriter final : public md::RunObserver {
 public:
  explicit SnapshotWriter(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void on_sample(const md::Run& run, std::int64_t k) override;

 private:
  std::filesystem::path dir_;
};

// Appends every crossing to DIR/crossings.csv (cut back to the checkpoint's length on resume).
class CrossingLogWriter final : public md::RunObserver {
 public:
  CrossingLogWriter(const std::filesystem::path& file, bool resume, std::uint64_t resume_bytes)
      : log_(file, resume, resume_bytes) {}
  void on_crossing(const md::Run& run, const md::Crossing& c) override;
  // At a checkpoint, before it is written: the rows so far on disk; returns the file's length.
  std::uint64_t flush() { return log_.flush(); }

 private:
  CrossingLog log_;
};

// Fault injection for the tests of checkpoints (`granclock md --exit-after-checkpoint N`, `--crash-in-checkpoint N`).
struct CheckpointFaults {
  std::int64_t exit_after = 0;  // exit with status 3 right after writing checkpoint N
  std::int64_t crash_in = 0;    // die (status 4) half way through writing checkpoint N
};

// Writes DIR/checkpoint.bin (atomically) at every checkpoint moment of the run, with the
// crossing log's length, which is flushed first.
class CheckpointWriter final : public md::RunObserver {
 public:
  CheckpointWriter(std::filesystem::path file, std::string config_toml, CrossingLogWriter& log,
                   CheckpointFaults faults = {})
      : file_(std::move(file)), config_toml_(std::move(config_toml)), log_(log), faults_(faults) {}
  void on_checkpoint(const md::Run& run) override;

 private:
  std::filesystem::path file_;
  std::string config_toml_;
  CrossingLogWriter& log_;
  CheckpointFaults faults_;
  std::int64_t written_ = 0;
};

// The files of one run directory: a fresh run (config.toml written now, an old checkpoint and old
// snapshots removed) or a resumed one (crossings.csv cut back to the checkpoint). Add observers()
// to the run in this order; after a Finished run, finish() writes the final outputs.
class MdRunFiles {
 public:
  MdRunFiles(std::filesystem::path dir, const Config& cfg, const MdCheckpoint* resumed, CheckpointFaults faults = {});
  void attach(md::Run& run);
  // profiles.csv, counts.csv, summary.json (returned); the checkpoint is removed, the run complete.
  nlohmann::json finish(const md::Run& run);
  [[nodiscard]] const std::filesystem::path& checkpoint_file() const { return checkpoint_file_; }

 private:
  std::filesystem::path dir_, checkpoint_file_;
  SnapshotWriter snapshots_;
  CrossingLogWriter crossings_;
  CheckpointWriter checkpoints_;
};

// summary.json "run" of an MD run: the engine's event statistics, rates over `wall_seconds`, the
// grid, the crossings per wall and direction, and the profile samples.
[[nodiscard]] nlohmann::json md_run_stats(const md::Run& run, double wall_seconds);

// An MD run's restart data from DIR/checkpoint.bin, checked against the run's configuration:
// ConfigError naming the file when it is damaged or belongs to another configuration.
[[nodiscard]] MdCheckpoint read_resume_checkpoint(const std::filesystem::path& dir, const Config& cfg);

}  // namespace granclock
