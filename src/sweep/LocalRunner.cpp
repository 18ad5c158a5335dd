#include "sweep/LocalRunner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sched.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX kill, signal
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/StopSignals.hpp"
#include "io/ConfigFile.hpp"
#include "io/OutputLayout.hpp"

namespace granclock::sweep {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size())
    s.replace(pos, from.size(), to);
  return s;
}

nlohmann::json scheduler_json() {
  nlohmann::json j = nlohmann::json::object();
  for (const char* v : {"SLURM_JOB_ID", "SLURM_ARRAY_JOB_ID", "SLURM_ARRAY_TASK_ID"})
    if (const char* x = std::getenv(v)) j[v] = x;
  return j;
}

bool valid_summary(const fs::path& file) {
  try {
    return nlohmann::json::parse(read_file(file)).is_object();
  } catch (const std::exception&) {
    return false;
  }
}

// fork + exec with the child's stdout/stderr in log and the run's claim inherited (so that the
// claim lives as long as the child does). The child dies with the sweep (PR_SET_PDEATHSIG):
// after a SIGKILL of the sweep no orphan keeps writing into a run directory that a restart redoes.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log, int claim_fd) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error(fmt::format("cannot write '{}': {}", log.string(), std::strerror(errno)));
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log_fd);
    if (null_fd >= 0) ::close(null_fd);
    throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
  }
  if (pid == 0) {  // child: async-signal-safe calls only
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(125);  // the sweep died before prctl took effect
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    if (null_fd >= 0) ::dup2(null_fd, 0);
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
    if (claim_fd >= 0) ::fcntl(claim_fd, F_SETFD, 0);  // keep the claim across exec
    ::execvp(argv[0], argv.data());
    const char* msg = "granclock sweep: cannot execute the run command: ";
    (void)!::write(2, msg, std::strlen(msg));
    (void)!::write(2, argv[0], std::strlen(argv[0]));
    (void)!::write(2, "\n", 1);
    ::_exit(127);
  }
  ::close(log_fd);
  if (null_fd >= 0) ::close(null_fd);
  return pid;
}

struct Active {
  int position = 0;  // in the runs vector
  RunClaim claim;
  Clock::time_point start;
};

struct Deferred {
  int position = 0;
  Clock::time_point first_busy;
  Clock::time_point next_try;
};

}  // namespace

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds)) return "--";
  const long s = std::lround(std::max(0.0, seconds));
  return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}

std::string describe_wait_status(int status) {
  if (WIFEXITED(status)) return fmt::format("exit status {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return fmt::format("wait status {}", status);
}

int available_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

fs::path self_executable() {
  std::error_code ec;
  auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot resolve /proc/self/exe: " + ec.message());
  return p;
}

std::vector<std::string> run_command(const SweepPlan& plan, const SweepRun& run, const RunStore& store,
                                     const fs::path& exe) {
  const auto dir = store.run_dir(run);
  std::vector<std::string> args;
  for (auto a : plan.command) {
    a = replace_all(a, "{exe}", exe.string());
    a = replace_all(a, "{model}", plan.model);
    a = replace_all(a, "{config}", (dir / layout::kConfig.name).string());
    a = replace_all(a, "{out}", (dir / files::kOut).string());
    a = replace_all(a, "{dir}", dir.string());
    args.push_back(std::move(a));
  }
  return args;
}

bool resumes_from_checkpoint(const SweepPlan& plan, const SweepRun& run, const RunStore& store) {
  return plan.model == "md" && plan.command == kDefaultCommand &&
         fs::exists(store.run_dir(run) / files::kOut / layout::kCheckpoint.name);
}

namespace {

// One local sweep: its queue of runs, the children running them (at most opt.jobs), the runs held
// by another process (tried again from time to time), and the progress line.
class LocalSweep {
 public:
  LocalSweep(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store, const LocalOptions& opt)
      : plan_(plan), runs_(runs), store_(store), opt_(opt), jobs_(std::max(1, opt.jobs)) {}

  LocalResult run();

 private:
  void queue_runs();
  void print(const std::string& text);
  [[nodiscard]] std::string progress_line() const;
  void show_progress(bool force);
  bool recover_finished_attempt(int i, const fs::path& dir);
  bool launch(int i);  // false: held by another process
  void finish(pid_t pid, int status);
  void fail(int position, pid_t pid, const fs::path& dir, double wall, int status, const std::string& why);
  void fill_slots();
  bool reap();
  void pass_on_stop();

  const SweepPlan& plan_;
  const std::vector<SweepRun>& runs_;
  const RunStore& store_;
  const LocalOptions& opt_;
  const int jobs_;
  LocalResult res_;
  std::deque<int> queue_;
  std::map<pid_t, Active> running_;
  std::deque<Deferred> deferred_;
  std::set<pid_t> told_to_stop_;
  Clock::time_point t0_ = Clock::now();
  Clock::time_point last_line_ = t0_ - std::chrono::hours(1);
  bool line_open_ = false;  // a redrawn progress line is on the terminal
  int finished_now_ = 0;
};

void LocalSweep::queue_runs() {
  res_.total = static_cast<int>(runs_.size());
  for (int i = 0; i < res_.total; ++i) {
    const auto st = store_.status(runs_[i]);
    if (st == RunStatus::Complete) {
      ++res_.complete_before;
    } else if (st == RunStatus::Failed && !opt_.retry_failed) {
      ++res_.failed_before;
      res_.failed_runs.push_back(i);
    } else {
      queue_.push_back(i);
    }
  }
}

void LocalSweep::print(const std::string& text) {
  if (!opt_.progress) return;
  if (line_open_) std::fputs("\r\033[K", opt_.progress);
  std::fputs(text.c_str(), opt_.progress);
  std::fflush(opt_.progress);
  line_open_ = false;
}

// Runs another worker holds are shown as its; fill_slots counts each as complete within half a
// second of its marker, so that two workers on one directory show the same count.
std::string LocalSweep::progress_line() const {
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0_).count();
  const int elsewhere = static_cast<int>(deferred_.size());
  const int done = res_.complete_before + res_.completed;
  const int left = res_.total - done - res_.failed - res_.failed_before - res_.busy;  // running included
  std::string eta = "--";
  if (finished_now_ > 0 && left > 0) eta = duration_text(elapsed / finished_now_ * left);
  if (left == 0) eta = "0:00:00";
  return fmt::format("{}: {}/{} complete, {} running{}, {} failed, {} to do | {} elapsed, ETA {}", opt_.label, done,
                     res_.total, running_.size(),
                     elsewhere > 0 ? fmt::format(" (and {} with another worker)", elsewhere) : std::string(),
                     res_.failed + res_.failed_before, left - static_cast<int>(running_.size()) - elsewhere,
                     duration_text(elapsed), eta);
}

void LocalSweep::show_progress(bool force) {
  if (!opt_.progress) return;
  const auto now = Clock::now();
  const auto interval = opt_.redraw ? std::chrono::milliseconds(250) : std::chrono::milliseconds(30000);
  if (!force && now - last_line_ < interval) return;
  last_line_ = now;
  if (opt_.redraw) {
    print(progress_line());
    line_open_ = true;
  } else {
    print(progress_line() + "\n");
  }
}

// The sweep stopped after the child had exited with 0 but before the marker: the outputs are whole
// (the child is gone), so the run is finished, not redone.
bool LocalSweep::recover_finished_attempt(int i, const fs::path& dir) {
  const std::string last = last_history_line(dir);
  if (last.find(" exit ") == std::string::npos || last.find(" code=0 ") == std::string::npos ||
      !valid_summary(store_.summary_file(runs_[i])))
    return false;
  const auto w = last.find("wall_seconds=");
  const double wall = w == std::string::npos ? 0.0 : std::atof(last.c_str() + w + 13);
  mark_complete(dir, runs_[i],
                {{"status", "complete"},
                 {"recovered", true},
                 {"wall_seconds", wall},
                 {"host", host_name()},
                 {"finished", utc_now()},
                 {"scheduler", scheduler_json()}});
  append_history(dir, "complete", "recovered=true (the attempt had exited with status 0)");
  ++res_.completed;
  return true;
}

bool LocalSweep::launch(int i) {
  const auto& run = runs_[i];
  const auto dir = store_.run_dir(run);
  auto claim = RunClaim::try_claim(dir);
  if (!claim.held()) return false;
  const auto st = store_.status(run);  // again, now that no one else can change it
  if (st == RunStatus::Complete) {
    ++res_.complete_before;
    return true;
  }
  if (st == RunStatus::Failed && !opt_.retry_failed) {
    ++res_.failed_before;
    res_.failed_runs.push_back(i);
    return true;
  }
  if (recover_finished_attempt(i, dir)) return true;
  pid_t pid = -1;
  try {
    const bool resume = resumes_from_checkpoint(plan_, run, store_);
    prepare_attempt(dir, run, resume);
    auto args = run_command(plan_, run, store_, opt_.exe);
    if (resume) args = {opt_.exe.string(), "md", "--resume", "--out", (dir / files::kOut).string(), "--no-plot"};
    if (resume) append_history(dir, "resume", "from out/checkpoint.bin");
    pid = spawn(args, dir / files::kLog, claim.fd());
  } catch (const std::exception& e) {  // this run cannot start; the others still can
    mark_failed(dir, run, {{"status", "failed"}, {"reason", e.what()}, {"host", host_name()}, {"finished", utc_now()}});
    append_history(dir, "failed", fmt::format("not started: {}", e.what()));
    ++res_.failed;
    res_.failed_runs.push_back(i);
    print(fmt::format("{}: run {} [{}] {} FAILED to start: {}\n", opt_.label, run.index, axes_text(plan_, run), run.id,
                      e.what()));
    return true;
  }
  append_history(dir, "start", fmt::format("pid={} sweep_pid={}", pid, ::getpid()));
  running_.emplace(pid, Active{i, std::move(claim), Clock::now()});
  return true;
}

void LocalSweep::finish(pid_t pid, int status) {
  auto node = running_.extract(pid);
  Active& a = node.mapped();
  const auto& run = runs_[a.position];
  const auto dir = store_.run_dir(run);
  const double wall = std::chrono::duration<double>(Clock::now() - a.start).count();
  const bool exited_ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  ++finished_now_;
  append_history(dir, "exit",
                 fmt::format("pid={} {}={} wall_seconds={:.3f}", pid, WIFEXITED(status) ? "code" : "signal",
                             WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status), wall));
  if (exited_ok && valid_summary(store_.summary_file(run))) {
    mark_complete(dir, run,
                  {{"status", "complete"},
                   {"wall_seconds", wall},
                   {"host", host_name()},
                   {"finished", utc_now()},
                   {"scheduler", scheduler_json()}});
    append_history(dir, "complete", fmt::format("pid={}", pid));
    ++res_.completed;
    if (!opt_.redraw) {
      print(fmt::format("{}: run {} [{}] {} complete in {:.1f} s\n", opt_.label, run.index, axes_text(plan_, run),
                        run.id, wall));
    }
    return;
  }
  if (stop_signal() != 0 && !exited_ok) {
    append_history(dir, "interrupted", fmt::format("pid={} {}", pid, describe_wait_status(status)));
    ++res_.interrupted;
    return;
  }
  fail(a.position, pid, dir, wall, status,
       exited_ok ? fmt::format("exit status 0 but no valid {}/{}", files::kOut, layout::kSummary.name)
                 : describe_wait_status(status));
}

void LocalSweep::fail(int position, pid_t pid, const fs::path& dir, double wall, int status, const std::string& why) {
  const auto& run = runs_[position];
  const auto log = dir / files::kLog;
  mark_failed(dir, run,
              {{"status", "failed"},
               {"reason", why},
               {"exit_status", WIFEXITED(status) ? nlohmann::json(WEXITSTATUS(status)) : nlohmann::json()},
               {"signal", WIFSIGNALED(status) ? nlohmann::json(WTERMSIG(status)) : nlohmann::json()},
               {"log", log.string()},
               {"log_tail", tail_lines(log, 20)},
               {"wall_seconds", wall},
               {"host", host_name()},
               {"finished", utc_now()},
               {"scheduler", scheduler_json()}});
  append_history(dir, "failed", fmt::format("pid={} {}", pid, why));
  ++res_.failed;
  res_.failed_runs.push_back(position);
  print(fmt::format("{}: run {} [{}] {} FAILED ({}); log: {}\n", opt_.label, run.index, axes_text(plan_, run), run.id,
                    why, log.string()));
}

// Starts queued runs while a job slot is free; runs another process held are tried again every
// half second, and left to it once nothing else is left and opt.busy_grace_s has passed.
void LocalSweep::fill_slots() {
  const auto now = Clock::now();
  while (stop_signal() == 0 && static_cast<int>(running_.size()) < jobs_) {
    if (!queue_.empty()) {
      const int i = queue_.front();
      queue_.pop_front();
      if (!launch(i)) deferred_.push_back({i, now, now + std::chrono::milliseconds(500)});
      continue;
    }
    auto it = std::find_if(deferred_.begin(), deferred_.end(), [&](const Deferred& d) { return d.next_try <= now; });
    if (it == deferred_.end()) break;
    Deferred d = *it;
    deferred_.erase(it);
    if (store_.status(runs_[d.position]) == RunStatus::Complete) {  // the other worker finished it
      ++res_.complete_before;
      continue;
    }
    if (launch(d.position)) continue;
    const bool give_up = running_.empty() && queue_.empty() &&
                         std::chrono::duration<double>(now - d.first_busy).count() > opt_.busy_grace_s;
    if (give_up) {
      ++res_.busy;
      print(fmt::format("{}: run {} {} is being run by another process; left to it\n", opt_.label,
                        runs_[d.position].index, runs_[d.position].id));
    } else {
      d.next_try = now + std::chrono::milliseconds(500);
      deferred_.push_back(d);
    }
  }
}

// Collects the children that have exited; true if any had.
bool LocalSweep::reap() {
  bool reaped = false;
  for (auto it = running_.begin(); it != running_.end();) {
    int status = 0;
    const pid_t pid = it->first;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    ++it;
    if (r == pid) {
      finish(pid, status);
      reaped = true;
    } else if (r < 0 && errno != EINTR) {
      throw std::runtime_error(fmt::format("waitpid({}) failed: {}", pid, std::strerror(errno)));
    }
  }
  return reaped;
}

// A terminal's Ctrl-C reaches the children itself; SIGTERM (kill, scancel) is passed on, also to a
// child forked while the signal arrived.
void LocalSweep::pass_on_stop() {
  if (stop_signal() == 0) return;
  for (const auto& [pid, a] : running_)
    if (told_to_stop_.insert(pid).second) ::kill(pid, SIGTERM);
}

LocalResult LocalSweep::run() {
  queue_runs();
  const StopSignals signals;
  try {
    while (true) {
      pass_on_stop();
      fill_slots();
      if (running_.empty() && (stop_signal() != 0 || (queue_.empty() && deferred_.empty()))) break;
      const bool reaped = reap();
      show_progress(reaped && opt_.redraw);
      if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (...) {
    // Leave no child behind: it would keep writing into a run directory nobody watches.
    for (const auto& [pid, a] : running_) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
    throw;
  }
  res_.signal = stop_signal();
  if (opt_.progress) print(progress_line() + "\n");
  return res_;
}

}  // namespace

LocalResult run_local(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store,
                      const LocalOptions& opt) {
  return LocalSweep(plan, runs, store, opt).run();
}

}  // namespace granclock::sweep
