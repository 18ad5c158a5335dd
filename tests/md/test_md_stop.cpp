// End to end: a stop (SIGINT) takes effect promptly on a run whose simulated time runs slowly, and
// the stopped run, resumed, gives the uninterrupted run's outputs byte for byte. (Label e2e: it
// times a release build; under the sanitizers a second of events takes far longer.)
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "CommandRun.hpp"
#include "MdRunFiles.hpp"

namespace {

namespace fs = std::filesystem;
using granclock::test::exit_status;
using granclock::test::read_all;
using granclock::test::run_granclock;

// 20000 hot, elastic spheres (fixed floor, e = e_w = 1: the gas stays hot) rising from compartment
// 1: the run covers about one md.rebase_interval (64) in about 10 s, so before re-basings at event
// counts (md.rebase_events) a stop waited for the end of the run.
const std::string kDense =
    "md --set gas.N0=20000 --set md.T0=100 --set gas.e=1 --set gas.e_wall=1 --set md.floor=fixed "
    "--set run.t_end=70 --set run.dt_sample=1 --set run.t_skip=0 --set md.checkpoint_every=0 "
    "--set md.progress_interval=0.2 --no-plot --out ";

TEST(MdStop, SigintStopsADenseRunWithinTwoSecondsAndTheResumedRunIsTheSame) {
  const fs::path a = granclock::test::scratch_path("md_stop_a"), b = granclock::test::scratch_path("md_stop_b");
  fs::remove_all(a);
  fs::remove_all(b);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_granclock(kDense + a.string()).status, 0);
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // SIGINT at the first progress line (0.2 s in); the shell reports when it sent it and when the
  // run exited, in seconds since the epoch with nanoseconds.
  const std::string err = b.string() + ".err", times = b.string() + ".times";
  const std::string script = "( " + std::string(GRANCLOCK_EXE) + " " + kDense + b.string() + " > /dev/null 2> " + err +
                             " & pid=$!; while ! grep -q events/s " + err +
                             " 2>/dev/null; do sleep 0.02; if ! kill -0 $pid 2>/dev/null; then exit 9; fi; done; "
                             "date +%s.%N > " +
                             times + "; kill -INT $pid; wait $pid; s=$?; date +%s.%N >> " + times + "; exit $s )";
  ASSERT_EQ(exit_status(std::system(script.c_str())), 130) << read_all(err);
  const std::string t = read_all(times);
  const double sent = std::stod(t), exited = std::stod(t.substr(t.find('\n') + 1));
  EXPECT_LT(exited - sent, 2.0) << "the stop took " << exited - sent << " s; the whole run takes " << whole << " s\n"
                                << read_all(err);
  EXPECT_GT(whole, 4.0 * (exited - sent)) << "the run should be long against the stop (else nothing is tested)";
  ASSERT_TRUE(fs::exists(b / "checkpoint.bin"));
  ASSERT_FALSE(fs::exists(b / "summary.json"));
  ASSERT_EQ(run_granclock("md --resume --no-plot --out " + b.string()).status, 0);
  EXPECT_EQ(read_all(a / "counts.csv"), read_all(b / "counts.csv"));
  EXPECT_EQ(granclock::test::summary_without_timing(a), granclock::test::summary_without_timing(b));
  granclock::test::expect_same_md_files(a, b);
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove(err);
  fs::remove(times);
}

}  // namespace
