// End to end: `granclock md` writes the shared outputs with event statistics; `granclock bench`
// prints its JSON; bad keys exit with status 2.
#include <gtest/gtest.h>

#include <chrono>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "CommandRun.hpp"
#include "MdRunFiles.hpp"

namespace {

namespace fs = std::filesystem;

using granclock::test::exit_status;
using granclock::test::expect_same_md_files;

int run(const std::string& args) {
  return exit_status(std::system((std::string(GRANCLOCK_EXE) + " " + args).c_str()));
}

TEST(MdCommand, WritesConfigCountsAndSummaryWithEventStatistics) {
  const fs::path dir = granclock::test::scratch_path("md_cli_test");
  fs::remove_all(dir);
  ASSERT_EQ(run("md --set gas.N0=300 --set run.t_end=20 --set run.dt_sample=1 --set run.t_skip=0 --set "
                "md.progress_interval=0 --out " +
                dir.string() + " > /dev/null"),
            0);
  for (const char* f : {"config.toml", "counts.csv", "summary.json"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("run"));
  const auto& r = j["run"];
  EXPECT_GT(r["events"]["pair"].get<double>(), 0);
  EXPECT_GT(r["boundary_events"]["floor"].get<double>(), 0);
  EXPECT_TRUE(r.contains("tc_fired"));
  EXPECT_TRUE(r.contains("events_per_s"));
  EXPECT_EQ(j["model"].get<std::string>(), "md");
  // counts.csv: one row per sample plus the header; all 300 spheres in compartment 1.
  std::ifstream counts(dir / "counts.csv");
  int lines = 0;
  for (std::string line; std::getline(counts, line);) ++lines;
  EXPECT_GE(lines, 21);
  fs::remove_all(dir);
}

TEST(MdCommand, SameSeedSameSummaryCounts) {
  const fs::path a = granclock::test::scratch_path("md_cli_a"), b = granclock::test::scratch_path("md_cli_b");
  const std::string args =
      "md --set gas.N0=200 --set run.t_end=10 --set run.dt_sample=1 --set run.t_skip=0 --set md.progress_interval=0 "
      "--out ";
  ASSERT_EQ(run(args + a.string() + " > /dev/null"), 0);
  ASSERT_EQ(run(args + b.string() + " > /dev/null"), 0);
  std::ifstream ia(a / "summary.json"), ib(b / "summary.json");
  const auto ja = nlohmann::json::parse(ia), jb = nlohmann::json::parse(ib);
  EXPECT_EQ(ja["run"]["events"], jb["run"]["events"]);
  EXPECT_EQ(ja["run"]["final_energy"], jb["run"]["final_energy"]);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(MdCommand, DrawsTheCountsPlotUnlessNoPlot) {
  const fs::path a = granclock::test::scratch_path("md_cli_plot"), b = granclock::test::scratch_path("md_cli_noplot");
  fs::remove_all(a);
  fs::remove_all(b);
  const std::string args =
      "md --set gas.N0=100 --set run.t_end=5 --set run.dt_sample=1 --set run.t_skip=0 --set md.progress_interval=0 ";
  ASSERT_EQ(run(args + "--out " + a.string() + " > /dev/null"), 0);
  ASSERT_EQ(run(args + "--no-plot --out " + b.string() + " > /dev/null"), 0);
  EXPECT_TRUE(fs::exists(a / "counts.png"));
  EXPECT_TRUE(fs::exists(a / "counts.svg"));
  EXPECT_TRUE(fs::exists(b / "summary.json"));
  EXPECT_FALSE(fs::exists(b / "counts.png"));
  EXPECT_FALSE(fs::exists(b / "counts.svg"));
  fs::remove_all(a);
  fs::remove_all(b);
}

using granclock::test::read_all;
using granclock::test::summary_without_timing;

// crossings.csv (appended during the run, cut back to the checkpoint's length on resume) and
// profiles.csv are byte for byte those of the uninterrupted run, and not empty.
const std::string kCheckpointed =
    "md --set gas.N0=600 --set run.t_end=300 --set run.dt_sample=8 --set run.t_skip=0 --set md.rebase_interval=16 "
    "--set md.checkpoint_every=2 --set md.progress_interval=0 --no-plot ";

TEST(MdCommand, ResumedRunEqualsTheUninterruptedOneBitForBit) {
  const fs::path a = granclock::test::scratch_path("md_ck_a"), b = granclock::test::scratch_path("md_ck_b");
  fs::remove_all(a);
  fs::remove_all(b);
  ASSERT_EQ(run(kCheckpointed + "--out " + a.string() + " > /dev/null"), 0);
  EXPECT_FALSE(fs::exists(a / "checkpoint.bin"));  // removed once the outputs are complete
  // Stopped right after its third checkpoint (t = 96, a sample time too), then resumed; twice, so
  // a resumed run's own checkpoints are tested as well.
  ASSERT_EQ(run(kCheckpointed + "--exit-after-checkpoint 3 --out " + b.string() + " 2> /dev/null"), 3);
  ASSERT_TRUE(fs::exists(b / "checkpoint.bin"));
  ASSERT_EQ(run("md --resume --no-plot --exit-after-checkpoint 2 --out " + b.string() + " 2> /dev/null"), 3);
  ASSERT_EQ(run("md --resume --no-plot --out " + b.string() + " > /dev/null"), 0);
  EXPECT_EQ(read_all(a / "counts.csv"), read_all(b / "counts.csv"));
  EXPECT_EQ(summary_without_timing(a), summary_without_timing(b));
  EXPECT_EQ(read_all(a / "config.toml"), read_all(b / "config.toml"));
  expect_same_md_files(a, b);
  fs::remove_all(a);
  fs::remove_all(b);
}

// With snapshots on, a stopped and resumed run writes the snapshots of the uninterrupted one.
TEST(MdCommand, ResumedRunWritesTheSameSnapshots) {
  const fs::path a = granclock::test::scratch_path("md_cks_a"), b = granclock::test::scratch_path("md_cks_b");
  fs::remove_all(a);
  fs::remove_all(b);
  const std::string snapshots = kCheckpointed + "--set md.snapshot_every=4 ";
  ASSERT_EQ(run(snapshots + "--out " + a.string() + " > /dev/null"), 0);
  ASSERT_EQ(run(snapshots + "--exit-after-checkpoint 3 --out " + b.string() + " 2> /dev/null"), 3);
  ASSERT_EQ(run("md --resume --no-plot --out " + b.string() + " > /dev/null"), 0);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(a / "snapshots")) names.push_back(e.path().filename().string());
  EXPECT_GE(names.size(), 9u);  // samples 0, 4, ..., 36
  for (const auto& n : names) EXPECT_EQ(read_all(a / "snapshots" / n), read_all(b / "snapshots" / n)) << n;
  std::size_t in_b = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(b / "snapshots")) ++in_b;
  EXPECT_EQ(in_b, names.size());
  EXPECT_EQ(read_all(a / "counts.csv"), read_all(b / "counts.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

// --resume of a run that has completed says so (exit 2) and rewrites nothing; without the run's
// config.toml it names the missing file.
TEST(MdCommand, ResumeOfACompletedRunOrWithoutItsConfigSaysWhy) {
  const fs::path d = granclock::test::scratch_path("md_ck_done");
  const fs::path log = granclock::test::scratch_path("md_ck_done.log");
  fs::remove_all(d);
  ASSERT_EQ(run(kCheckpointed + "--exit-after-checkpoint 1 --out " + d.string() + " 2> /dev/null"), 3);
  const std::string config = read_all(d / "config.toml");
  fs::rename(d / "config.toml", d / "config.away");
  EXPECT_EQ(run("md --resume --out " + d.string() + " 2> " + log.string()), 2);
  EXPECT_NE(read_all(log).find("config.toml"), std::string::npos) << read_all(log);
  fs::rename(d / "config.away", d / "config.toml");
  ASSERT_EQ(run("md --resume --no-plot --out " + d.string() + " > /dev/null"), 0);
  const auto written = fs::last_write_time(d / "summary.json");
  const std::string counts = read_all(d / "counts.csv"), summary = read_all(d / "summary.json");
  EXPECT_EQ(run("md --resume --out " + d.string() + " 2> " + log.string()), 2);
  EXPECT_NE(read_all(log).find("is complete"), std::string::npos) << read_all(log);
  EXPECT_EQ(read_all(d / "counts.csv"), counts);
  EXPECT_EQ(read_all(d / "summary.json"), summary);
  EXPECT_EQ(fs::last_write_time(d / "summary.json"), written);
  EXPECT_EQ(read_all(d / "config.toml"), config);
  fs::remove_all(d);
  fs::remove(log);
}

// Dying half way through writing a checkpoint (the temporary file half written, not renamed)
// leaves the previous checkpoint whole: the run resumes from it and ends as the uninterrupted one.
TEST(MdCommand, CrashWhileWritingACheckpointLeavesThePreviousOneUsable) {
  const fs::path a = granclock::test::scratch_path("md_crash_a"), b = granclock::test::scratch_path("md_crash_b");
  fs::remove_all(a);
  fs::remove_all(b);
  ASSERT_EQ(run(kCheckpointed + "--out " + a.string() + " > /dev/null"), 0);
  ASSERT_EQ(run(kCheckpointed + "--crash-in-checkpoint 3 --out " + b.string() + " 2> /dev/null"), 4);
  ASSERT_TRUE(fs::exists(b / "checkpoint.bin.tmp")) << "the crash should leave its half-written file";
  ASSERT_TRUE(fs::exists(b / "checkpoint.bin"));
  ASSERT_EQ(run("md --resume --no-plot --out " + b.string() + " > /dev/null"), 0);
  EXPECT_EQ(read_all(a / "counts.csv"), read_all(b / "counts.csv"));
  EXPECT_EQ(summary_without_timing(a), summary_without_timing(b));
  expect_same_md_files(a, b);
  EXPECT_FALSE(fs::exists(b / "checkpoint.bin.tmp"));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(MdCommand, KilledRunResumesFromItsLastCheckpoint) {
  const fs::path a = granclock::test::scratch_path("md_kill_a"), b = granclock::test::scratch_path("md_kill_b");
  fs::remove_all(a);
  fs::remove_all(b);
  const std::string args =
      "md --set gas.N0=1600 --set run.t_end=1500 --set run.dt_sample=10 --set run.t_skip=0 --set md.rebase_interval=10 "
      "--set md.checkpoint_every=1 --set md.progress_interval=0 --no-plot --out ";
  ASSERT_EQ(run(args + a.string() + " > /dev/null"), 0);
  // SIGKILL as soon as a checkpoint exists (no clean shutdown of any kind), then resume.
  const std::string kill_script =
      "( " + std::string(GRANCLOCK_EXE) + " " + args + b.string() + " > /dev/null & pid=$!; while [ ! -f " +
      (b / "checkpoint.bin").string() +
      " ]; do sleep 0.01; if ! kill -0 $pid 2>/dev/null; then exit 9; fi; done; sleep 0.3; kill -9 $pid; "
      "wait $pid; exit 0 )";
  ASSERT_EQ(exit_status(std::system(kill_script.c_str())), 0) << "the run ended before its first checkpoint";
  ASSERT_FALSE(fs::exists(b / "summary.json"));
  ASSERT_EQ(run("md --resume --no-plot --out " + b.string() + " > /dev/null"), 0);
  EXPECT_EQ(read_all(a / "counts.csv"), read_all(b / "counts.csv"));
  EXPECT_EQ(summary_without_timing(a), summary_without_timing(b));
  expect_same_md_files(a, b);
  fs::remove_all(a);
  fs::remove_all(b);
}

// SIGINT and SIGTERM stop the run at its next re-basing with a checkpoint (exit 128 + signal); the
// resumed run equals the uninterrupted one.
TEST(MdCommand, SignalWritesACheckpointAndTheResumedRunIsTheSame) {
  const fs::path a = granclock::test::scratch_path("md_sig_a");
  fs::remove_all(a);
  const std::string args =
      "md --set gas.N0=1600 --set run.t_end=3000 --set run.dt_sample=10 --set run.t_skip=0 "
      "--set md.checkpoint_every=0 --set md.progress_interval=0.2 --no-plot --out ";
  ASSERT_EQ(run(args + a.string() + " > /dev/null 2>&1"), 0);
  for (const char* sig : {"INT", "TERM"}) {
    const fs::path b = granclock::test::scratch_path(std::string("md_sig_") + sig);
    fs::remove_all(b);
    // Signal once the run is under way (its first progress line), then wait for it.
    const std::string script = "( " + std::string(GRANCLOCK_EXE) + " " + args + b.string() + " > /dev/null 2> " +
                               b.string() + ".err & pid=$!; while ! grep -q events/s " + b.string() +
                               ".err 2>/dev/null; do sleep 0.02; if ! kill -0 $pid 2>/dev/null; then exit 9; fi; "
                               "done; kill -" +
                               sig + " $pid; wait $pid; exit $? )";
    const int status = exit_status(std::system(script.c_str()));
    ASSERT_EQ(status, std::string(sig) == "INT" ? 130 : 143) << read_all(b.string() + ".err");
    EXPECT_TRUE(fs::exists(b / "checkpoint.bin")) << "no checkpoint although md.checkpoint_every = 0";
    EXPECT_NE(read_all(b.string() + ".err").find("granclock md --resume --out"), std::string::npos);
    ASSERT_FALSE(fs::exists(b / "summary.json"));
    ASSERT_EQ(run("md --resume --no-plot --out " + b.string() + " > /dev/null 2>&1"), 0);
    EXPECT_EQ(read_all(a / "counts.csv"), read_all(b / "counts.csv"));
    EXPECT_EQ(summary_without_timing(a), summary_without_timing(b));
    expect_same_md_files(a, b);
    fs::remove_all(b);
    fs::remove(b.string() + ".err");
  }
  fs::remove_all(a);
}

// Progress lines come every md.progress_interval of wall time even when one sample interval of
// simulated time takes far longer (the engine calls are bounded by events): here the whole run is
// one sample interval.
TEST(MdCommand, ProgressLinesComeOnTimeWhateverTheSampleInterval) {
  const fs::path d = granclock::test::scratch_path("md_progress");
  fs::remove_all(d);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run("md --set gas.N0=1600 --set run.t_end=4000 --set run.dt_sample=4000 --set run.t_skip=0 "
                "--set md.progress_interval=0.25 --no-plot --out " +
                d.string() + " > /dev/null 2> " + d.string() + ".err"),
            0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string err = read_all(d.string() + ".err");
  int lines = 0;
  for (auto pos = err.find("md: t = "); pos != std::string::npos; pos = err.find("md: t = ", pos + 1)) ++lines;
  ASSERT_GT(wall, 1.0) << "the run is too short to test progress";
  // At least half the lines the wall time allows (one per 0.25 s), each with the rates and an ETA.
  EXPECT_GE(lines, static_cast<int>(wall / 0.25 / 2)) << err;
  for (const char* s : {"events/s", "collisions per sphere per unit time", "ETA"})
    EXPECT_NE(err.find(s), std::string::npos) << s;
  fs::remove_all(d);
  fs::remove(d.string() + ".err");
}

// A fresh MD run refuses an --out DIR that holds a run (naming --force and --resume), even the
// same configuration's; --force starts afresh.
TEST(MdCommand, RefusesAnOutDirHoldingARunUnlessForcedOrResumed) {
  const fs::path d = granclock::test::scratch_path("md_used");
  fs::remove_all(d);
  const std::string args =
      "md --set gas.N0=100 --set run.t_end=200 --set run.dt_sample=10 --set run.t_skip=0 "
      "--set md.progress_interval=0 --no-plot --out " +
      d.string();
  ASSERT_EQ(run(args + " > /dev/null"), 0);
  const std::string before = read_all(d / "counts.csv");
  const std::string err = d.string() + ".err";
  EXPECT_EQ(run(args + " > /dev/null 2> " + err), 2);
  for (const char* s : {"--force", "--resume", "this configuration's"})
    EXPECT_NE(read_all(err).find(s), std::string::npos) << s << ": " << read_all(err);
  EXPECT_EQ(run(args + " --set run.seed=5 > /dev/null 2> " + err), 2);
  EXPECT_NE(read_all(err).find("another run's"), std::string::npos) << read_all(err);
  EXPECT_EQ(read_all(d / "counts.csv"), before) << "a refused run must not touch the outputs";
  EXPECT_EQ(run(args + " --set run.seed=5 --force > /dev/null"), 0);
  EXPECT_NE(read_all(d / "counts.csv"), before);
  fs::remove_all(d);
  fs::remove(err);
}

TEST(MdCommand, ResumeRefusesWhatItCannotContinue) {
  const fs::path d = granclock::test::scratch_path("md_ck_bad");
  fs::remove_all(d);
  fs::create_directories(d);
  EXPECT_EQ(run("md --resume --out " + d.string() + " 2> /dev/null"), 2);  // no checkpoint
  ASSERT_EQ(run(kCheckpointed + "--exit-after-checkpoint 1 --out " + d.string() + " 2> /dev/null"), 3);
  EXPECT_EQ(run("md --resume --set gas.N0=10 --out " + d.string() + " 2> /dev/null"), 2);
  // A checkpoint of another configuration.
  const std::string config = read_all(d / "config.toml");
  {  // another seed: a valid configuration, but not the checkpoint's
    std::string other = config;
    const auto at = other.find("seed = ");
    ASSERT_NE(at, std::string::npos);
    other.replace(at, other.find('\n', at) - at, "seed = 987654");
    std::ofstream out(d / "config.toml");
    out << other;
  }
  EXPECT_EQ(run("md --resume --out " + d.string() + " 2> /dev/null"), 2);
  {
    std::ofstream out(d / "config.toml");
    out << config;
  }
  // A truncated checkpoint.
  const std::string ck = read_all(d / "checkpoint.bin");
  {
    std::ofstream out(d / "checkpoint.bin", std::ios::binary);
    out << ck.substr(0, ck.size() / 2);
  }
  EXPECT_EQ(run("md --resume --out " + d.string() + " 2> /dev/null"), 2);
  fs::remove_all(d);
}

TEST(MdCommand, SnapshotsHoldEverySphereInsideTheCellWithoutOverlaps) {
  const fs::path d = granclock::test::scratch_path("md_snap");
  fs::remove_all(d);
  ASSERT_EQ(run("md --set gas.N0=300 --set run.t_end=20 --set run.dt_sample=1 --set run.t_skip=0 --set "
                "md.snapshot_every=5 --set md.progress_interval=0 --no-plot --out " +
                d.string() + " > /dev/null"),
            0);
  int files = 0;
  for (const auto& e : fs::directory_iterator(d / "snapshots")) files += e.path().extension() == ".xyz" ? 1 : 0;
  EXPECT_EQ(files, 5);  // samples 0, 5, 10, 15, 20
  // Extended XYZ: the count, the frame line (box K Lx, Ly, grid height; x periodic: a ring), then
  // species pos velo radius mass id per sphere.
  std::ifstream in(d / "snapshots" / "snapshot_10.xyz");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "300");
  std::getline(in, line);
  const std::string lattice = R"(Lattice="180 0 0 0 60 0 0 0 )";
  const std::string rest =
      R"(" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:mass:R:1:id:I:1 Time=10 pbc="T F F")";
  EXPECT_EQ(line.substr(0, lattice.size()), lattice) << line;
  ASSERT_GT(line.size(), lattice.size() + rest.size()) << line;
  EXPECT_EQ(line.substr(line.size() - rest.size()), rest) << line;
  EXPECT_GT(std::stod(line.substr(lattice.size())), 0.0) << line;  // the grid height
  std::vector<std::array<double, 3>> r;
  int heavy = 0;
  for (int id = 0; std::getline(in, line); ++id) {
    std::istringstream row(line);
    std::string species;
    double x[3], v[3], radius = 0, mass = 0;
    int file_id = -1;
    row >> species >> x[0] >> x[1] >> x[2] >> v[0] >> v[1] >> v[2] >> radius >> mass >> file_id;
    ASSERT_FALSE(row.fail()) << line;
    EXPECT_EQ(file_id, id);
    EXPECT_TRUE(species == "Li" || species == "Pb") << species;  // light, heavy
    heavy += species == "Pb" ? 1 : 0;
    EXPECT_EQ(mass, species == "Pb" ? 8.0 : 1.0);  // gas.mass_ratio = 8
    EXPECT_EQ(radius, 1.0);
    r.push_back({x[0], x[1], x[2]});
    EXPECT_GE(r.back()[1], 1.0 - 1e-9);  // lateral walls at y = 0 and 60, radius 1
    EXPECT_LE(r.back()[1], 59.0 + 1e-9);
    EXPECT_GE(r.back()[2], 1.0 - 1e-9);  // above the floor
  }
  ASSERT_EQ(r.size(), 300u);
  EXPECT_EQ(heavy, 60);  // round(phi_h N0) = 0.2 * 300
  for (std::size_t i = 0; i < r.size(); ++i) {
    for (std::size_t j = i + 1; j < r.size(); ++j) {
      const double dx = r[i][0] - r[j][0], dy = r[i][1] - r[j][1], dz = r[i][2] - r[j][2];
      ASSERT_GE(dx * dx + dy * dy + dz * dz, 4.0 * (1.0 - 1e-9)) << i << " " << j;
    }
  }
  fs::remove_all(d);
}

TEST(MdCommand, BadKeyExitsWithStatus2) {
  EXPECT_EQ(run("md --set md.nonsense=1 --out /tmp/granclock_md_bad 2> /dev/null"), 2);
  EXPECT_EQ(run("md --set md.geometry=sphere --out /tmp/granclock_md_bad 2> /dev/null"), 2);
}

// A window a sphere cannot pass is refused before anything is written, naming the key and range.
TEST(MdCommand, WindowsTooSmallForASphereAreRefused) {
  const fs::path dir = granclock::test::scratch_path("md_cli_window");
  fs::remove_all(dir);
  for (const char* setting : {"cell.window_H=2", "cell.window_H=1.5", "cell.window_width=1.9"}) {
    const std::string bad = setting;
    const fs::path log = dir.string() + ".log";
    EXPECT_EQ(run("md --set " + bad + " --out " + dir.string() + " 2> " + log.string()), 2) << bad;
    const std::string msg = read_all(log);
    const std::string key = bad.substr(0, bad.find('='));
    EXPECT_NE(msg.find("'" + key + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("must be"), std::string::npos) << msg;
    EXPECT_FALSE(fs::exists(dir)) << "no run output for a refused configuration";
    fs::remove(log);
  }
  // The flux model has point particles: the same window is fine there.
  EXPECT_EQ(run("flux --set cell.window_H=1.5 --set run.t_end=100 --set run.t_skip=0 --no-plot --out " + dir.string() +
                " > /dev/null"),
            0);
  fs::remove_all(dir);
}

TEST(BenchCommand, PrintsJsonCases) {
  const fs::path out = granclock::test::scratch_path("bench_test.json");
  ASSERT_EQ(run("bench --json --quick > " + out.string()), 0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j["cases"].is_array());
  ASSERT_GE(j["cases"].size(), 3u);
  for (const auto& c : j["cases"]) {
    EXPECT_TRUE(c.contains("name"));
    EXPECT_GT(c["n"].get<int>(), 0);
    EXPECT_GT(c["collisions_per_s"].get<double>(), 0);
    EXPECT_GT(c["events_per_s"].get<double>(), 0);
  }
  fs::remove(out);
}

}  // namespace
