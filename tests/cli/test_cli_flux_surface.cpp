// End-to-end: `granclock flux-surface` measures the probes the library measures, resumes its table,
// refuses another cell's, stops promptly on SIGINT keeping what it measured, and the flux model
// reads the table through flux.surface_file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "CommandRun.hpp"
#include "flux/FluxSurface.hpp"
#include "io/ConfigFile.hpp"
#include "md/FluxProbe.hpp"

using namespace granclock;
namespace fs = std::filesystem;

namespace {

flux::FluxSurfaceTable read_table(const fs::path& file) {
  return flux::parse_flux_surface(read_file(file), file.string());
}

}  // namespace

TEST(CliFluxSurface, MeasuresTheLibrarysProbesAndResumes) {
  const auto dir = test::fresh_scratch_dir("cli_flux_surface");
  const auto table = dir / "surface.csv";
  const std::string grid = " --v-prime 0.8 --light 0,20,100 --heavy 0,10 --max-total 110 --t-warm 100 --t-measure 300";
  const auto r = test::run_granclock("flux-surface --out " + table.string() + grid + " -j 2");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto t = read_table(table);
  ASSERT_EQ(t.rows.size(), 5U);  // (0,10), (20,0), (20,10), (100,0), (100,10)
  Config cfg;
  cfg.drive.v_prime = 0.8;
  EXPECT_EQ(t.cell, flux::flux_surface_cell(cfg));
  for (const auto& row : t.rows) {
    const auto p = md::probe_window_flux(cfg, {row.n_light, row.n_heavy, 100, 300});
    EXPECT_EQ(row.crossings, p.crossings) << row.n_light << " + " << row.n_heavy;
    EXPECT_EQ(row.events, p.events);
    EXPECT_DOUBLE_EQ(row.t_measured, p.t_measured);
  }
  std::uint64_t all = 0;
  for (const auto& row : t.rows) all += row.crossings[0] + row.crossings[1];
  EXPECT_GT(all, 10U) << "the probes should see crossings";

  // Again: nothing to do, the table unchanged; a larger grid runs only the new contents.
  const std::string before = read_file(table);
  const auto again = test::run_granclock("flux-surface --out " + table.string() + grid);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("0 probes to run (5 in"), std::string::npos) << again.output;
  EXPECT_EQ(read_file(table), before);
  const auto more = test::run_granclock("flux-surface --out " + table.string() +
                                        " --v-prime 0.8 --light 0,20,50,100 --heavy 0,10 --max-total 110 --t-warm 100 "
                                        "--t-measure 300");
  ASSERT_EQ(more.status, 0) << more.output;
  EXPECT_NE(more.output.find("2 probes to run (5 in"), std::string::npos) << more.output;
  EXPECT_EQ(read_file(table).substr(0, before.size()), before);
  EXPECT_EQ(read_table(table).rows.size(), 7U);

  // Another cell's table is refused, naming --out.
  const auto other = test::run_granclock("flux-surface --set cell.window_h=60 --out " + table.string() + grid);
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("--out"), std::string::npos) << other.output;

  // The flux model takes the table, and says plainly what seven probes cannot give.
  const auto model = test::run_granclock("flux --set flux.law=measured --set flux.surface_file=" + table.string() +
                                         " --set drive.v_prime=0.8 --set gas.N0=100 --set gas.phi_h=0.1 --out " +
                                         (dir / "m").string());
  EXPECT_EQ(model.status, 2) << model.output;
  EXPECT_NE(model.output.find("coefficients"), std::string::npos) << model.output;
  fs::remove_all(dir);
}

TEST(CliFluxSurface, StopsPromptlyOnSigintKeepingCompleteProbes) {
  const auto dir = test::fresh_scratch_dir("cli_flux_surface_stop");
  const auto table = dir / "surface.csv";
  const pid_t pid = test::start_granclock({"flux-surface", "--out", table.string(), "--v-prime", "0.8", "--light",
                                           "5,800", "--heavy", "0", "--t-warm", "10", "--t-measure", "1e6", "-j", "1"},
                                          dir / "log.txt");
  // The 5-sphere probe finishes at once; the 800-sphere one (run first) takes minutes.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto t0 = std::chrono::steady_clock::now();
  ::kill(pid, SIGINT);
  const int st = test::wait_status(pid);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(st)) << read_file(dir / "log.txt");
  EXPECT_EQ(WEXITSTATUS(st), 130) << read_file(dir / "log.txt");
  EXPECT_LT(waited, 2.0);
  EXPECT_NE(read_file(dir / "log.txt").find("run the same command again to resume"), std::string::npos);
  EXPECT_TRUE(read_table(table).rows.empty());  // the unfinished probe is not written
  fs::remove_all(dir);
}
