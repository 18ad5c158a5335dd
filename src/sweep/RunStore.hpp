#pragma once
// The on-disk state of a sweep directory. One directory per run, named by the run id:
//   DIR/runs/<id>/config.toml    the run's resolved configuration (input of the model)
//   DIR/runs/<id>/out/           the model's outputs (summary.json, counts.csv, ...)
//   DIR/runs/<id>/log.txt        stdout and stderr of the latest attempt
//   DIR/runs/<id>/history.log    one line per event: start, exit (code or signal), complete, failed,
//                                interrupted
//   DIR/runs/<id>/complete.json  the completion marker, written last (temporary name + rename)
//   DIR/runs/<id>/failed.json    the latest failure (exit status, log tail); never a result
//   DIR/runs/<id>/lock           flock(2)-ed by the process working on the run
// A run is complete if and only if complete.json exists; anything else is redone.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "sweep/Plan.hpp"

namespace granclock::sweep {

enum class RunStatus { Pending, Complete, Failed };
[[nodiscard]] const char* to_string(RunStatus s);

// The sweep's own files; a run's config.toml and its out/ directory's files are named in
// io/OutputLayout.hpp.
namespace files {
inline constexpr const char* kRuns = "runs";
inline constexpr const char* kOut = "out";
inline constexpr const char* kLog = "log.txt";
inline constexpr const char* kHistory = "history.log";
inline constexpr const char* kComplete = "complete.json";
inline constexpr const char* kFailed = "failed.json";
inline constexpr const char* kLock = "lock";
inline constexpr const char* kPlanCopy = "plan.toml";
inline constexpr const char* kManifest = "runs.csv";
}  // namespace files

class RunStore {
 public:
  explicit RunStore(const std::filesystem::path& sweep_dir);

  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  [[nodiscard]] std::filesystem::path run_dir(const SweepRun& run) const;
  [[nodiscard]] std::filesystem::path summary_file(const SweepRun& run) const;
  [[nodiscard]] RunStatus status(const SweepRun& run) const;
  [[nodiscard]] std::optional<nlohmann::json> failure(const SweepRun& run) const;     // failed.json
  [[nodiscard]] std::optional<nlohmann::json> completion(const SweepRun& run) const;  // complete.json

  // Writes plan.toml (the plan's text) and runs.csv (index, point, replica, id, axes, seed).
  void write_manifest(const SweepPlan& plan, const std::vector<SweepRun>& runs) const;

 private:
  std::filesystem::path dir_;
};

// An exclusive claim on one run directory, held while the run is prepared, executed and marked.
// flock(2) on DIR/runs/<id>/lock: released by the kernel when the holder dies, even by SIGKILL, so
// a stale claim never blocks a restart; two sweeps on the same directory never run the same run.
class RunClaim {
 public:
  // Returns an empty claim when another process holds the run.
  static RunClaim try_claim(const std::filesystem::path& run_dir);
  RunClaim() = default;
  RunClaim(RunClaim&& other) noexcept;
  RunClaim& operator=(RunClaim&& other) noexcept;
  RunClaim(const RunClaim&) = delete;
  RunClaim& operator=(const RunClaim&) = delete;
  ~RunClaim();
  [[nodiscard]] bool held() const { return fd_ >= 0; }
  [[nodiscard]] int fd() const { return fd_; }  // a child that inherits it keeps the claim alive

 private:
  explicit RunClaim(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// One line "UTC-time event key=value ..." appended to history.log (O_APPEND: lines never interleave).
void append_history(const std::filesystem::path& run_dir, const std::string& event, const std::string& details);
[[nodiscard]] std::string last_history_line(const std::filesystem::path& run_dir);  // "" if none
[[nodiscard]] std::string utc_now();
[[nodiscard]] std::string host_name();

// Prepares a claimed run for an attempt: checks that an existing config.toml is this run's
// (a differing one means an id collision: error), removes old markers and, unless the attempt
// resumes from a checkpoint the outputs hold, the partial outputs, and writes config.toml.
void prepare_attempt(const std::filesystem::path& run_dir, const SweepRun& run, bool keep_outputs = false);

// The final, atomic step of a successful attempt: complete.json.tmp, then rename.
void mark_complete(const std::filesystem::path& run_dir, const SweepRun& run, const nlohmann::json& details);
void mark_failed(const std::filesystem::path& run_dir, const SweepRun& run, const nlohmann::json& details);

// Last n lines of a text file ("" when unreadable).
[[nodiscard]] std::string tail_lines(const std::filesystem::path& file, int n);

}  // namespace granclock::sweep
