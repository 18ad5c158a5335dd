// End-to-end: the granclock executable on small configs; outputs parse and agree with the library.
#include <gtest/gtest.h>

#include "CommandRun.hpp"

#include <sys/wait.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/WindowNoise.hpp"
#include "flux/FluxRun.hpp"
#include "io/ConfigFile.hpp"
#include "io/CountsCsv.hpp"
#include "io/MdOutputs.hpp"
#include "io/Summary.hpp"

using namespace granclock;
namespace fs = std::filesystem;

namespace {

test::CommandResult run(const std::string& args) {
  return test::run_granclock(args);
}

fs::path fresh_dir(const std::string& name) {
  auto d = test::fresh_scratch_dir("cli_" + name);
  fs::remove_all(d);  // the command under test creates it
  return d;
}

}  // namespace

TEST(CliFlux, RunsSmallConfigAndAgreesWithLibrary) {
  const auto dir = fresh_dir("flux");
  fs::create_directories(dir);
  write_file_atomic(dir / "in.toml", "[run]\nt_end = 20000.0\nt_skip = 2000.0\n[flux]\nnoise_K = 2.8\n");
  const auto r = run("flux " + (dir / "in.toml").string() + " --set run.seed=7 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"config.toml", "counts.csv", "summary.json", "counts.png", "counts.svg", "counts.gp"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  // The resolved configuration reproduces the run exactly.
  ConfigSource src;
  src.file = dir / "out" / "config.toml";
  const Config cfg = load_config(src);
  EXPECT_EQ(cfg.run.seed, 7u);
  const auto lib = flux::run_flux_model(cfg);
  EXPECT_EQ(read_file(dir / "out" / "counts.csv"), counts_csv_text(lib.counts));
  const auto summary = read_json(dir / "out" / "summary.json");
  const auto expect = clustering_json(analysis::analyse_clustering(lib.counts, clustering_params(cfg)));
  for (const char* k : {"state", "switches", "sequence", "steps", "reversal_fraction", "mean_dwell"})
    EXPECT_EQ(summary[k], expect[k]) << k;
  EXPECT_EQ(summary["run"]["integrator"], "euler-maruyama");
  fs::remove_all(dir);
}

TEST(CliFlux, AnalyzeRecomputesSummary) {
  const auto dir = fresh_dir("analyze");
  ASSERT_EQ(run("flux --no-plot --set run.t_end=40000 --out " + dir.string()).status, 0);
  const auto before = read_json(dir / "summary.json");
  fs::remove(dir / "summary.json");
  const auto r = run("analyze " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto after = read_json(dir / "summary.json");
  EXPECT_EQ(after["state"], before["state"]);
  EXPECT_EQ(after["sequence"], before["sequence"]);
  // A different threshold in config.toml changes the analysis, not the data.
  fs::remove_all(dir);
}

TEST(CliFlux, BadInputExitsTwoNamingTheKey) {
  const auto dir = fresh_dir("bad");
  fs::create_directories(dir);
  struct Case {
    std::string args, key;
  } cases[] = {
      {"flux --set gas.e=1.5 --out " + dir.string(), "gas.e"},
      {"flux --set cell.K=1 --out " + dir.string(), "cell.K"},
      {"flux --set gas.phi_h=2 --out " + dir.string(), "gas.phi_h"},
      {"flux --set run.t_end=-1 --out " + dir.string(), "run.t_end"},
      {"flux --set flux.dt=-0.1 --out " + dir.string(), "flux.dt"},
      {"flux --set nope.key=1 --out " + dir.string(), "nope.key"},
      {"stability --set gas.e_wall=7", "gas.e_wall"},
  };
  for (const auto& c : cases) {
    const auto r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.key), std::string::npos) << r.output;
  }
  write_file_atomic(dir / "bad.toml", "[flux]\nintegrator = \"euler\"\n");
  const auto r = run("flux " + (dir / "bad.toml").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("flux.integrator"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "o")) << "nothing may run on a rejected configuration";
  EXPECT_EQ(run("flux --out").status, 2);  // CLI usage error
  fs::remove_all(dir);
}

TEST(CliFlux, StabilityPrintsPrediction) {
  const auto r = run("stability --set drive.v_prime=0.5");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("prediction: clustering"), std::string::npos) << r.output;
  const auto s = run("stability --set drive.v_prime=1.2");
  EXPECT_NE(s.output.find("prediction: stable"), std::string::npos) << s.output;
}

TEST(CliCycles, FindsBothCyclesContinuesThemAndWritesTheirFiles) {
  const auto dir = fresh_dir("cycles");
  // A narrow range: the branch stops at both ends of it (the stable cycle outlives it on both sides).
  const auto r = run("cycles --continue drive.v_prime:0.845:0.86 --lyapunov --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(dir / "cycles.json"));
  ASSERT_EQ(j["cycles"].size(), 2U);
  EXPECT_NE(j["cycles"][0]["direction"], j["cycles"][1]["direction"]);
  EXPECT_NEAR(j["cycles"][0]["period"].get<double>(), j["cycles"][1]["period"].get<double>(), 1e-3);
  EXPECT_TRUE(j["cycles"][0]["stable"].get<bool>());
  EXPECT_NEAR(j["lyapunov"]["exponents"][0].get<double>(), 0.0, 1e-9);
  ASSERT_EQ(j["continuation"].size(), 2U);
  for (const auto& c : j["continuation"]) {
    EXPECT_EQ(c["lower"]["kind"], "beyond range") << c.dump();
    EXPECT_EQ(c["upper"]["kind"], "beyond range") << c.dump();
  }
  EXPECT_TRUE(fs::exists(dir / "cycle_paths.csv"));
  EXPECT_TRUE(fs::exists(dir / "branch_1-2-3.csv"));
  EXPECT_NE(r.output.find("Floquet multipliers"), std::string::npos) << r.output;
}

TEST(CliCycles, BadContinuationExitsTwoNamingTheProblem) {
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"cycles --continue drive.v_prime:0.9:0.8", "FROM must be below TO"},
           {"cycles --continue drive.v_prime", "KEY:FROM:TO"},
           {"cycles --continue cell.K:1:5", "not a real configuration key"},
           {"cycles --continue drive.v_prime:0.9:1.0", "must contain its value"}}) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << args << "\n" << r.output;
  }
}

TEST(CliHopping, PrintsTheMapAndTheKThatAgreeWithTheMd) {
  const auto r = run("hopping --K 0,2.8 --seeds 1 --set run.t_end=150000 --set run.t_skip=10000 --md-reversals 0/30");
  ASSERT_EQ(r.status, 0) << r.output;
  // No noise: no reversal, as 0 of 30 in the "MD": K = 0 agrees, K = 2.8 (about half reversed) does not.
  EXPECT_NE(r.output.find("agrees (two-proportion |z| < 2) at K = 0\n"), std::string::npos) << r.output;
  for (const auto* bad : {"--md-reversals 5/3", "--md-reversals five", "--K -1", "--seeds 0"}) {
    const auto b = run(std::string("hopping ") + bad);
    EXPECT_EQ(b.status, 2) << bad << "\n" << b.output;
  }
}

// --md-runs: dwell times from run directories (here a noisy flux model's, as an MD run would give
// them) against each K's by a two-sample Kolmogorov-Smirnov test.
TEST(CliHopping, ComparesDwellTimesWithRunDirectories) {
  const auto dir = fresh_dir("hopping_dwells");
  ASSERT_EQ(run("flux --set flux.noise_K=2.8 --set run.seed=99 --set run.t_end=400000 --set run.t_skip=10000 --no-plot "
                "--out " +
                dir.string())
                .status,
            0);
  const auto r =
      run("hopping --K 2.8,12 --seeds 2 --set run.t_end=400000 --set run.t_skip=10000 --md-runs " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("two-sample Kolmogorov-Smirnov"), std::string::npos) << r.output;
  // The same model agrees; twelve times the noise hops far more often (shorter dwells) and does not.
  EXPECT_NE(r.output.find("agrees (p > 0.05) at K = 2.8\n"), std::string::npos) << r.output;
  const auto none = run("hopping --K 1 --seeds 1 --md-runs " + fresh_dir("hopping_no_run").string());
  EXPECT_EQ(none.status, 2) << none.output;
  fs::remove_all(dir);
}

// A new run never overwrites another's outputs silently: --out DIR holding a run is refused (exit 2,
// naming --force), whether its configuration is the same or not; --force overwrites.
TEST(CliFlux, RefusesAnOutDirHoldingARunUnlessForced) {
  const auto dir = fresh_dir("flux_used");
  const std::string args = "flux --set run.t_end=3000 --set run.t_skip=0 --no-plot --out " + dir.string();
  ASSERT_EQ(run(args).status, 0);
  const std::string before = read_file(dir / "counts.csv");
  auto r = run(args);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("this configuration's"), std::string::npos) << r.output;
  r = run(args + " --set drive.v_prime=1.1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("another run's"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(dir / "counts.csv"), before) << "a refused run must not touch the outputs";
  ASSERT_EQ(run(args + " --set drive.v_prime=1.1 --force").status, 0);
  EXPECT_NE(read_file(dir / "counts.csv"), before);
  fs::remove_all(dir);
}

// Progress lines every md.progress_interval of wall time (plain lines when stderr is not a
// terminal), and they do not touch the run: the outputs are the library's, run without them.
TEST(CliFlux, LongRunsPrintProgressThatDoesNotChangeTheRun) {
  const auto dir = fresh_dir("flux_progress");
  for (const std::string noise : {"0", "2.8"}) {
    SCOPED_TRACE("noise_K = " + noise);
    const auto r = run("flux --set run.t_end=400000 --set flux.noise_K=" + noise +
                       " --set md.progress_interval=0.05 --no-plot --force --out " + dir.string());
    ASSERT_EQ(r.status, 0) << r.output;
    std::size_t lines = 0;
    for (std::size_t p = r.output.find("flux: t = "); p != std::string::npos; p = r.output.find("flux: t = ", p + 1))
      ++lines;
    EXPECT_GE(lines, 3u) << r.output;
    EXPECT_NE(r.output.find("ETA"), std::string::npos);
    EXPECT_EQ(r.output.find('\r'), std::string::npos) << "not a terminal: plain lines";
    ConfigSource src;
    src.file = dir / "config.toml";
    EXPECT_EQ(read_file(dir / "counts.csv"), counts_csv_text(flux::run_flux_model(load_config(src)).counts));
  }
  fs::remove_all(dir);
}

// `granclock plot DIR` draws a finished run's counts: the gnuplot script, a PNG that decodes and
// is not blank (tests/report/png_tools.py), and an SVG with the data drawn.
TEST(CliPlot, DrawsTheCountsOfARunDirectory) {
  const auto dir = fresh_dir("plot");
  ASSERT_EQ(run("flux --no-plot --set run.t_end=20000 --set run.t_skip=0 --out " + dir.string()).status, 0);
  for (const char* f : {"counts.png", "counts.svg", "counts.gp"}) ASSERT_FALSE(fs::exists(dir / f)) << f;
  const auto r = run("plot " + dir.string() + " --title 'a test run'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"counts.png", "counts.svg", "counts.gp"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string svg = read_file(dir / "counts.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("a test run"), std::string::npos) << "the title is drawn";
  EXPECT_NE(svg.find("<path"), std::string::npos) << "the curves are drawn";
  const auto stats = test::png_stats(dir / "counts.png");
  ASSERT_EQ(stats.run.status, 0) << stats.run.output;
  EXPECT_GT(stats.width, 300);
  EXPECT_GT(stats.height, 200);
  EXPECT_GT(stats.inked, 0.01) << "not blank";
  EXPECT_GE(stats.colours, 3) << "axes and at least two curve colours";
  // A directory without counts.csv: exit 2, naming the file.
  fs::remove(dir / "counts.csv");
  const auto bad = run("plot " + dir.string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("counts.csv"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

namespace {

// The comma-separated fields of each line of a CSV file after its header.
std::vector<std::vector<std::string>> csv_rows(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

}  // namespace

// `granclock window-noise DIR` on a short MD run: a table for both species, and a CSV whose numbers
// are the library's on the run's own files (analysis::measure_window_noise, MODEL.md 5.8); bad input
// exits 2 naming what is wrong.
TEST(CliWindowNoise, MeasuresAnMdRunsNoiseAsTheLibraryDoes) {
  const auto dir = fresh_dir("window_noise");
  ASSERT_EQ(run("md --set gas.N0=600 --set run.t_end=300 --set run.dt_sample=8 --set run.t_skip=0 "
                "--set md.progress_interval=0 --no-plot --out " +
                dir.string())
                .status,
            0);
  const auto csv = dir / "noise.csv";
  const auto r = run("window-noise " + dir.string() + " --dt 5,20 --out " + csv.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* part : {"light:", "heavy:", "K [95%]", "plain", "cluster (>0.6)"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;

  ConfigSource src;
  src.file = dir / "config.toml";
  const Config cfg = load_config(src);
  const CountSeries counts = read_counts_csv(dir / "counts.csv", cfg.cell.K);
  std::vector<analysis::WindowCrossing> crossings;
  for (const auto& c : read_crossings_csv(dir / "crossings.csv"))
    crossings.push_back({c.t, c.species, c.from - 1, c.to - 1});
  ASSERT_GT(crossings.size(), 100u) << "the run should see window crossings";
  analysis::WindowNoiseParams p;
  p.K = cfg.cell.K;
  p.cyclic = cfg.cell.cyclic;
  p.t_skip = cfg.run.t_skip;
  p.t_end = std::min(cfg.run.t_end, counts.t.back());  // as the command does
  p.dts = {5, 20};
  p.f_c = cfg.analysis.f_c;
  const auto expected = analysis::measure_window_noise(crossings, counts, p);
  const auto rows = csv_rows(csv);
  ASSERT_EQ(rows.size(), 3 * expected.size());  // all, cluster, spread per species and dt
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& all = rows[3 * i];  // species,dt,state,intervals,pairs,blocks,mean_total,K2,K2_err,K,...
    ASSERT_EQ(all.size(), 14u);
    EXPECT_EQ(all[0], expected[i].species == 0 ? "light" : "heavy");
    EXPECT_EQ(all[2], "all");
    EXPECT_EQ(std::stoul(all[3]), expected[i].intervals);
    EXPECT_DOUBLE_EQ(std::stod(all[7]), expected[i].all.K2) << i;
    EXPECT_DOUBLE_EQ(std::stod(all[8]), expected[i].all.K2_err) << i;
    EXPECT_DOUBLE_EQ(std::stod(all[13]), expected[i].all.K2_plain) << i;
  }

  const auto bad_dt = run("window-noise " + dir.string() + " --dt 10,0");
  EXPECT_EQ(bad_dt.status, 2) << bad_dt.output;
  EXPECT_NE(bad_dt.output.find("--dt"), std::string::npos) << bad_dt.output;
  const auto too_long = run("window-noise " + dir.string() + " --dt 1000");  // longer than the run: no estimate
  EXPECT_EQ(too_long.status, 0) << too_long.output;
  write_file_atomic(dir / "crossings.csv", read_file(dir / "crossings.csv") + "12.5,3,light,1\n");
  const auto damaged = run("window-noise " + dir.string());
  EXPECT_EQ(damaged.status, 2) << damaged.output;
  EXPECT_NE(damaged.output.find("crossings.csv:" + std::to_string(crossings.size() + 2) + ":"), std::string::npos)
      << damaged.output;
  fs::remove(dir / "crossings.csv");
  const auto missing = run("window-noise " + dir.string());
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("crossings.csv"), std::string::npos) << missing.output;
  fs::remove_all(dir);
}

// `granclock config` prints the resolved configuration, which loads back to the same
// configuration: printed again it is the same text, and a run from it has the same config.toml.
TEST(CliConfig, PrintedConfigurationRoundTrips) {
  const auto dir = fresh_dir("config");
  fs::create_directories(dir);
  const auto r =
      run("config --set drive.v_prime=0.7125 --set gas.N0=1234 --set flux.noise_K=1.5 --set "
          "run.seed=9007199254740991");
  ASSERT_EQ(r.status, 0) << r.output;
  write_file_atomic(dir / "printed.toml", r.output);
  ConfigSource src;
  src.file = dir / "printed.toml";
  const Config cfg = load_config(src);
  EXPECT_EQ(cfg.drive.v_prime, 0.7125);
  EXPECT_EQ(cfg.gas.N0, 1234);
  EXPECT_EQ(cfg.run.seed, 9007199254740991ULL);  // the largest allowed (2^53 - 1)
  EXPECT_EQ(resolved_toml(cfg), r.output);
  const auto again = run("config " + (dir / "printed.toml").string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(again.output, r.output);
  ASSERT_EQ(run("flux " + (dir / "printed.toml").string() +
                " --set run.t_end=2000 --set run.t_skip=0 --no-plot --out " + (dir / "run").string())
                .status,
            0);
  const std::string header = "# granclock resolved configuration";
  std::string run_config = read_file(dir / "run" / "config.toml");
  EXPECT_EQ(run_config.rfind(header, 0), 0u);
  // The run's config.toml differs from the printed one only in the two keys set on its command line.
  ConfigSource run_src;
  run_src.file = dir / "run" / "config.toml";
  Config expected = cfg;
  expected.run.t_end = 2000;
  expected.run.t_skip = 0;
  EXPECT_EQ(resolved_toml(load_config(run_src)), resolved_toml(expected));
  // --keys: the key reference of docs/CONFIG.md.
  const auto keys = run("config --keys");
  ASSERT_EQ(keys.status, 0);
  EXPECT_NE(read_file(fs::path(GRANCLOCK_SOURCE_DIR) / "docs" / "CONFIG.md").find(keys.output), std::string::npos);
  fs::remove_all(dir);
}
