// Soak test (label `soak`, not run by scripts/test unless asked: `ctest --preset release -L soak`).
// A hot three-compartment run of at least 1e9 events with the invariant checker every 1e6 events,
// run twice: once straight through, once killed (SIGKILL, no clean shutdown) every few minutes and
// resumed from its last checkpoint. Asserts: both end; every invariant check passed (the run would
// stop otherwise); the per-species totals of every sample equal the initial ones; every window
// crossing lies where a sphere fits through the window (no leak through a partition); and the
// interrupted run's outputs are byte for byte the uninterrupted run's.
//
// Scale from the environment: GRANCLOCK_SOAK_EVENTS (default 1e9), GRANCLOCK_SOAK_KILL_SECONDS
// (mean time between kills, default 150). It prints the figures quoted in docs/MD_ENGINE.md.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "CommandRun.hpp"
#include "MdRunFiles.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::atof(v) : fallback;
}

using granclock::test::read_all;
using granclock::test::summary_without_timing;

pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  return granclock::test::start_granclock(args, log, "", true);
}

// Waits for pid until the deadline; true (and its exit status) if it ended by then.
bool wait_until(pid_t pid, Clock::time_point deadline, int& status) {
  while (Clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

const std::vector<std::string> kHotCell{"--set",    "gas.N0=1600",
                                        "--set",    "drive.v_prime=1.2",
                                        "--set",    "run.dt_sample=10",
                                        "--set",    "run.t_skip=0",
                                        "--set",    "md.check_every=1000000",
                                        "--set",    "md.checkpoint_every=1",
                                        "--set",    "md.progress_interval=30",
                                        "--no-plot"};

std::vector<std::string> md_args(double t_end, const fs::path& out) {
  std::vector<std::string> a{"md"};
  a.insert(a.end(), kHotCell.begin(), kHotCell.end());
  a.insert(a.end(), {"--set", "run.t_end=" + std::to_string(t_end), "--out", out.string()});
  return a;
}

int run_to_end(const std::vector<std::string>& args, const fs::path& log) {
  return granclock::test::exit_status(granclock::test::wait_status(start(args, log)));
}

}  // namespace

TEST(Soak, KilledAndResumedHotCellEqualsTheUninterruptedRun) {
  const double target_events = env_or("GRANCLOCK_SOAK_EVENTS", 1e9);
  const double kill_seconds = env_or("GRANCLOCK_SOAK_KILL_SECONDS", 150);
  const fs::path root = granclock::test::fresh_scratch_dir("soak");
  const fs::path probe = root / "probe", a = root / "straight", b = root / "killed";

  // The simulated time that holds the target: the event rate between t = 1000 and 2000 (two short
  // runs; the gas spreads from compartment 1 first, at a higher rate), with a margin of 20% (the
  // assertion below checks the count).
  const auto events_to = [&](double t) {
    const fs::path p = probe / std::to_string(static_cast<int>(t));
    EXPECT_EQ(run_to_end(md_args(t, p), root / "probe.log"), 0) << read_all(root / "probe.log");
    std::ifstream in(p / "summary.json");
    return nlohmann::json::parse(in)["run"]["events_total"].get<double>();
  };
  const double rate = (events_to(2000.0) - events_to(1000.0)) / 1000.0;
  ASSERT_GT(rate, 0.0);
  const double t_end = 10.0 * std::ceil(1.2 * target_events / rate / 10.0);

  const auto t0 = Clock::now();
  ASSERT_EQ(run_to_end(md_args(t_end, a), root / "straight.log"), 0) << read_all(root / "straight.log");
  const double straight_wall = std::chrono::duration<double>(Clock::now() - t0).count();

  // The same run, killed at random moments (mean kill_seconds apart) and resumed until it ends.
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  int kills = 0, status = 0;
  bool resume = false;
  const auto t1 = Clock::now();
  for (;;) {
    std::vector<std::string> args = md_args(t_end, b);
    if (resume) args = {"md", "--resume", "--no-plot", "--out", b.string()};
    const pid_t pid = start(args, root / "killed.log");
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(u(rng) * kill_seconds));
    if (wait_until(pid, deadline, status)) break;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    ++kills;
    resume = fs::exists(b / "checkpoint.bin");
    ASSERT_LT(kills, 1000) << "no end in sight";
  }
  const double killed_wall = std::chrono::duration<double>(Clock::now() - t1).count();
  ASSERT_EQ(granclock::test::exit_status(status), 0) << read_all(root / "killed.log");

  std::ifstream sa(a / "summary.json");
  const auto summary = nlohmann::json::parse(sa);
  const double events = summary["run"]["events_total"].get<double>();
  const double checks = summary["run"]["invariant_checks"].get<double>();
  EXPECT_GE(events, target_events);
  EXPECT_GE(checks, std::floor(events / 1e6) - 1.0) << "the checker ran every 1e6 events";
  EXPECT_GE(kills, 1) << "the run must have been interrupted at least once";

  // Per-species totals of every sample (columns: t, then N_l per compartment, N_h, T).
  const int n_light = 1600 - static_cast<int>(std::lround(0.2 * 1600)), n_heavy = 1600 - n_light;
  std::ifstream counts(a / "counts.csv");
  std::string line;
  std::getline(counts, line);  // header
  std::size_t rows = 0;
  while (std::getline(counts, line)) {
    std::stringstream row(line);
    std::vector<double> v;
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::atof(cell.c_str()));
    ASSERT_GE(v.size(), 7u);
    EXPECT_EQ(v[1] + v[2] + v[3], n_light) << line;
    EXPECT_EQ(v[4] + v[5] + v[6], n_heavy) << line;
    ++rows;
  }
  EXPECT_GT(rows, 10u);

  // Every crossing where a sphere fits through the window: h + r <= z <= h + H - r (defaults
  // h = 65, H = 6, r = 1; columns t,id,species,from,to,y,z).
  std::ifstream crossings(a / "crossings.csv");
  std::getline(crossings, line);
  std::size_t n_crossings = 0, leaks = 0;
  while (std::getline(crossings, line)) {
    const double z = std::atof(line.substr(line.rfind(',') + 1).c_str());
    if (z < 66.0 - 1e-9 || z > 70.0 + 1e-9) ++leaks;
    ++n_crossings;
  }
  EXPECT_GT(n_crossings, 1000u);
  EXPECT_EQ(leaks, 0u);

  for (const char* f : {"counts.csv", "crossings.csv", "profiles.csv", "config.toml"})
    EXPECT_EQ(read_all(a / f), read_all(b / f)) << f;
  EXPECT_EQ(summary_without_timing(a), summary_without_timing(b));

  std::printf(
      "soak: t_end = %.0f, %.3g events, %.0f invariant checks, %zu crossings, %zu samples; straight run %.0f s; "
      "killed %d times and resumed: %.0f s\n",
      t_end, events, checks, n_crossings, rows, straight_wall, kills, killed_wall);
  fs::remove_all(root);
}
