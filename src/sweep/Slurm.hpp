#pragma once
// Slurm job arrays: array task t runs the runs [t*chunk, (t+1)*chunk) of the expansion with
// `granclock sweep PLAN --out DIR --task t --chunk chunk`. A task skips complete runs, so a
// re-submitted array redoes only what is missing; the array itself lists only tasks with work.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/Plan.hpp"
#include "sweep/RunStore.hpp"

namespace granclock::sweep {

struct SlurmOptions {
  int chunk = 1;           // runs per array task
  int array_limit = 0;     // at most this many tasks at once ("%M"); 0: no limit
  int cpus_per_task = 1;   // each task runs its chunk on this many workers
  std::string partition;   // "" = the cluster's default
  std::string time_limit;  // "" = the partition's default; Slurm's formats (HH:MM:SS, D-HH:MM, ...)
  std::string job_name;    // "" = granclock-sweep
  bool retry_failed = false;
};

inline constexpr const char* kSbatchScript = "sweep.sbatch";
inline constexpr const char* kSlurmDir = "slurm";  // task logs and the frozen plan

[[nodiscard]] int task_count(std::size_t runs, int chunk);
// The runs (positions in the expansion) of array task t.
[[nodiscard]] std::pair<std::size_t, std::size_t> task_range(std::size_t runs, int chunk, int task);
// Tasks that still have a run to do (not complete; failed only with retry_failed).
[[nodiscard]] std::vector<int> tasks_with_work(const std::vector<SweepRun>& runs, const RunStore& store, int chunk,
                                               bool retry_failed);
// "0-3,5,7-9" (+ "%M" when limit > 0).
[[nodiscard]] std::string array_spec(const std::vector<int>& tasks, int limit);

// Throws ConfigError on a malformed --time or --partition.
void check_slurm_options(const SlurmOptions& opt);

// Writes DIR/slurm/plan-<hash>.toml (the plan, frozen for the tasks) and DIR/sweep.sbatch; returns
// the script's path.
std::filesystem::path write_sbatch_script(const SweepPlan& plan, const RunStore& store, const SlurmOptions& opt,
                                          const std::vector<int>& tasks, const std::filesystem::path& exe);

// Runs argv (no shell), capturing stdout and stderr together.
struct CommandOutput {
  int status = 0;  // waitpid status
  std::string output;
};
[[nodiscard]] CommandOutput run_capture(const std::vector<std::string>& argv);

// A program in PATH, if any.
[[nodiscard]] std::optional<std::filesystem::path> find_in_path(const std::string& program);
// Single-quoted for sh.
[[nodiscard]] std::string shell_quote(const std::string& s);

}  // namespace granclock::sweep
