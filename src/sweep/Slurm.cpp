#include "sweep/Slurm.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <regex>
#include <stdexcept>

#include "io/ConfigFile.hpp"
#include "sweep/Hash.hpp"

namespace granclock::sweep {

namespace fs = std::filesystem;

int task_count(std::size_t runs, int chunk) {
  return static_cast<int>((runs + static_cast<std::size_t>(chunk) - 1) / static_cast<std::size_t>(chunk));
}

std::pair<std::size_t, std::size_t> task_range(std::size_t runs, int chunk, int task) {
  const std::size_t first = static_cast<std::size_t>(task) * static_cast<std::size_t>(chunk);
  return {std::min(first, runs), std::min(first + static_cast<std::size_t>(chunk), runs)};
}

std::vector<int> tasks_with_work(const std::vector<SweepRun>& runs, const RunStore& store, int chunk,
                                 bool retry_failed) {
  std::vector<int> tasks;
  const int n = task_count(runs.size(), chunk);
  for (int t = 0; t < n; ++t) {
    const auto [first, last] = task_range(runs.size(), chunk, t);
    for (std::size_t i = first; i < last; ++i) {
      const auto st = store.status(runs[i]);
      if (st == RunStatus::Pending || (st == RunStatus::Failed && retry_failed)) {
        tasks.push_back(t);
        break;
      }
    }
  }
  return tasks;
}

std::string array_spec(const std::vector<int>& tasks, int limit) {
  std::string s;
  for (std::size_t i = 0; i < tasks.size();) {
    std::size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    if (!s.empty()) s += ',';
    s += j == i ? std::to_string(tasks[i]) : fmt::format("{}-{}", tasks[i], tasks[j]);
    i = j + 1;
  }
  if (limit > 0) s += fmt::format("%{}", limit);
  return s;
}

void check_slurm_options(const SlurmOptions& opt) {
  // Slurm's time formats: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S.
  static const std::regex time_re(R"(^(\d+-\d+(:\d+){0,2}|\d+(:\d+){0,2})$)");
  static const std::regex name_re(R"(^[A-Za-z0-9_.,-]+$)");
  if (!opt.time_limit.empty() && !std::regex_match(opt.time_limit, time_re))
    throw ConfigError(fmt::format("--time '{}': expected a Slurm time such as HH:MM:SS or D-HH:MM:SS", opt.time_limit));
  if (!opt.partition.empty() && !std::regex_match(opt.partition, name_re))
    throw ConfigError(fmt::format("--partition '{}': not a partition name", opt.partition));
  if (!opt.job_name.empty() && !std::regex_match(opt.job_name, name_re))
    throw ConfigError(fmt::format("--job-name '{}': use letters, digits and _ . , - only", opt.job_name));
  if (opt.chunk < 1) throw ConfigError(fmt::format("--chunk {}: must be >= 1", opt.chunk));
  if (opt.array_limit < 0) throw ConfigError(fmt::format("--array-limit {}: must be >= 0", opt.array_limit));
  if (opt.cpus_per_task < 1) throw ConfigError(fmt::format("--cpus-per-task {}: must be >= 1", opt.cpus_per_task));
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";  // close the quote, an escaped quote, reopen
    } else {
      q += c;
    }
  }
  return q + "'";
}

CommandOutput run_capture(const std::vector<std::string>& argv) {
  std::string cmd;
  for (const auto& a : argv) {
    if (!cmd.empty()) cmd += ' ';
    cmd += shell_quote(a);
  }
  cmd += " 2>&1";
  CommandOutput out;
  std::FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error(fmt::format("cannot run '{}'", cmd));
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.output.append(buf, n);
  out.status = ::pclose(pipe);
  return out;
}

std::optional<fs::path> find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string p = path;
  for (std::size_t start = 0; start <= p.size();) {
    const auto end = std::min(p.find(':', start), p.size());
    const fs::path candidate = fs::path(p.substr(start, end - start)) / program;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return std::nullopt;
}

fs::path write_sbatch_script(const SweepPlan& plan, const RunStore& store, const SlurmOptions& opt,
                             const std::vector<int>& tasks, const fs::path& exe) {
  const fs::path& dir = store.dir();
  const fs::path slurm_dir = dir / kSlurmDir;
  fs::create_directories(slurm_dir);
  // The tasks read a frozen copy: editing the plan while the array waits must not change its runs.
  const fs::path frozen = slurm_dir / fmt::format("plan-{}.toml", hex16(fnv1a64(plan.text)));
  write_file_atomic(frozen, plan.text);

  std::string s = "#!/bin/bash\n";
  s += fmt::format("# Slurm job array written by `granclock sweep {} --out {} --slurm` ({}).\n", plan.origin,
                   dir.string(), utc_now());
  s += "# Array task t runs the runs [t*chunk, (t+1)*chunk) of the plan and skips those already complete,\n"
       "# so submitting this script again (or `granclock sweep ... --slurm` again) redoes only missing runs.\n"
       "# Afterwards: granclock sweep PLAN --out DIR --collect\n";
  s += fmt::format("#SBATCH --job-name={}\n", opt.job_name.empty() ? "granclock-sweep" : opt.job_name);
  s += fmt::format("#SBATCH --array={}\n", array_spec(tasks, opt.array_limit));
  s += fmt::format("#SBATCH --output={}\n", (slurm_dir / "task-%A_%a.out").string());
  s += "#SBATCH --ntasks=1\n";
  s += fmt::format("#SBATCH --cpus-per-task={}\n", opt.cpus_per_task);
  if (!opt.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", opt.partition);
  if (!opt.time_limit.empty()) s += fmt::format("#SBATCH --time={}\n", opt.time_limit);
  s += "set -eu\n";
  s += fmt::format("exec {} sweep {} --out {} --task \"$SLURM_ARRAY_TASK_ID\" --chunk {} -j {}{}\n",
                   shell_quote(exe.string()), shell_quote(frozen.string()), shell_quote(dir.string()), opt.chunk,
                   opt.cpus_per_task, opt.retry_failed ? " --retry-failed" : "");
  fs::path script = dir / kSbatchScript;
  write_file_atomic(script, s);
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return script;
}

}  // namespace granclock::sweep
