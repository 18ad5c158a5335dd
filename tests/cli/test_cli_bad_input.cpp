// End-to-end: every bad input is refused by the granclock executable with exit status 2, a message
// naming what is wrong (the key, its value and the allowed range; the file and the line), and no
// run output: every key of [md], the cross-key rules, the MD's own rules, an unknown bench case,
// and a damaged run directory given to analyze and plot.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "CommandRun.hpp"
#include "core/ConfigKeys.hpp"
#include "io/ConfigFile.hpp"

using namespace granclock;
namespace fs = std::filesystem;

namespace {

using Result = test::CommandResult;

// Under a time limit (coreutils timeout: status 124, a second signal after 5 s), so that a bad
// input wrongly accepted fails the test instead of running (md.T0 = inf once ran forever).
Result run(const std::string& args) {
  return test::run_shell("timeout -k 5 60 " + std::string(GRANCLOCK_EXE) + " " + args);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// One refused configuration of `granclock md`: --set overrides and/or a TOML file (for a value of
// the wrong TOML type, which --set cannot write), the key the message must name, the value as the
// message writes it ("got VALUE"), and the allowed range ("" = the key table's range of the key).
struct BadConfig {
  std::vector<std::string> sets;
  std::string toml;
  std::string key;
  std::string value;
  std::string allowed;
};

// Short runs, so that a configuration wrongly accepted fails the test quickly instead of running.
const std::vector<std::string> kShortRun = {"run.t_end=10", "run.dt_sample=1", "run.t_skip=0"};

std::vector<BadConfig> bad_configs() {
  return {
      // Every key of [md]: out of range, and of the wrong type.
      {{"md.t_c=-1"}, "", "md.t_c", "-1.0", ""},
      {{"md.t_c=abc"}, "", "md.t_c", "\"abc\"", ""},
      {{"md.T0=0"}, "", "md.T0", "0.0", ""},
      {{"md.T0=inf"}, "", "md.T0", "inf", ""},  // the range (0, inf) excludes inf (it crashed the MD)
      {{"md.geometry=sphere"}, "", "md.geometry", "\"sphere\"", ""},
      {{}, "[md]\ngeometry = 3\n", "md.geometry", "3", ""},
      {{"md.floor=moving"}, "", "md.floor", "\"moving\"", ""},
      {{}, "[md]\nfloor = true\n", "md.floor", "true", ""},
      {{"md.g=-0.5"}, "", "md.g", "-0.5", ""},
      {{"md.g=heavy"}, "", "md.g", "\"heavy\"", ""},
      {{"md.Lz=5"}, "", "md.Lz", "5.0", ""},
      {{"md.Lz=true"}, "", "md.Lz", "true", ""},
      {{"md.phi=0.6"}, "", "md.phi", "0.6", ""},  // the range [0, 0.6) is open above
      {{"md.phi=-0.1"}, "", "md.phi", "-0.1", ""},
      {{"md.init_phi=0"}, "", "md.init_phi", "0.0", ""},
      {{"md.init_phi=0.4"}, "", "md.init_phi", "0.4", ""},
      {{"md.grid_height=-1"}, "", "md.grid_height", "-1.0", ""},
      {{"md.grid_height=5"}, "", "md.grid_height", "5", "0 (the gas's height) or [6, 1e6]"},
      {{"md.max_cell_factor=0"}, "", "md.max_cell_factor", "0", ""},
      {{"md.max_cell_factor=17"}, "", "md.max_cell_factor", "17", ""},
      {{"md.rebase_events=-1"}, "", "md.rebase_events", "-1", ""},
      {{"md.grid_height=2e6"}, "", "md.grid_height", "2000000.0", ""},
      {{"md.cell_size=1.9"}, "", "md.cell_size", "1.9", ""},
      {{"md.cell_size=2000"}, "", "md.cell_size", "2000.0", ""},
      {{"md.cell_grading=graded"}, "", "md.cell_grading", "\"graded\"", ""},
      {{}, "[md]\ncell_grading = 1.5\n", "md.cell_grading", "1.5", ""},
      {{"md.check_every=-1"}, "", "md.check_every", "-1", ""},
      {{"md.check_every=1.5"}, "", "md.check_every", "1.5", ""},
      {{"md.check_every=1e19"}, "", "md.check_every", "1e+19", ""},  // beyond int64: refused, not wrapped
      {{"md.rebase_interval=0"}, "", "md.rebase_interval", "0.0", ""},
      {{"md.rebase_interval=1e7"}, "", "md.rebase_interval", "10000000.0", ""},
      {{"md.progress_interval=-1"}, "", "md.progress_interval", "-1.0", ""},
      {{"md.progress_interval=often"}, "", "md.progress_interval", "\"often\"", ""},
      {{"md.snapshot_every=-1"}, "", "md.snapshot_every", "-1", ""},
      {{"md.snapshot_every=ten"}, "", "md.snapshot_every", "\"ten\"", ""},
      {{"md.checkpoint_every=1e13"}, "", "md.checkpoint_every", "10000000000000.0", ""},
      {{"md.checkpoint_every=0.5"}, "", "md.checkpoint_every", "0.5", ""},
      {{"md.profile_dz=0"}, "", "md.profile_dz", "0.0", ""},
      {{"md.profile_dz=1e4"}, "", "md.profile_dz", "10000.0", ""},
      // Rules across keys (core/ConfigKeys.cpp validate()).
      {{"run.t_end=100", "run.dt_sample=200", "run.t_skip=0"}, "", "run.dt_sample", "200", "(0, run.t_end = 100]"},
      {{"run.t_end=1e9", "run.dt_sample=1", "run.t_skip=0"}, "", "run.dt_sample", "1", "[run.t_end / 1e+08 = 10,"},
      {{"run.t_end=100", "run.dt_sample=1", "run.t_skip=100"}, "", "run.t_skip", "100", "[0, run.t_end = 100)"},
      {{"cell.window_width=70"}, "", "cell.window_width", "70", "[0, cell.Ly = 60]"},
      {{"flux.initial_asymmetry=1281"}, "", "flux.initial_asymmetry", "1281", "[-1280, 1280]"},
      {{"flux.initial_asymmetry=-2000"}, "", "flux.initial_asymmetry", "-2000", "[-1280, 1280]"},
      {{"analysis.f_dissolve=0.6"}, "", "analysis.f_dissolve", "0.6", "(0, analysis.f_c = 0.6)"},
      {{"analysis.f_c=0.7", "analysis.f_dissolve=0.8"}, "", "analysis.f_dissolve", "0.8", "(0, analysis.f_c = 0.7)"},
      {{"analysis.f_dissolve=0"}, "", "analysis.f_dissolve", "0.0", ""},
      // Rules of the MD (md::check_md_config): a window, a compartment, a grid a sphere cannot use.
      // (window_H = 2, 1.5 and window_width = 1.9: tests/md/test_md_cli.cpp.)
      {{"cell.window_width=2"}, "", "cell.window_width", "2", "0 (the whole wall) or (2, cell.Ly = 60]"},
      {{"cell.Lx=2"}, "", "cell.Lx", "2", "(2, inf)"},
      {{"cell.Ly=1.5"}, "", "cell.Ly", "1.5", "(2, inf)"},
      {{"md.cell_size=70"}, "", "cell.Lx", "60", "[70, inf)"},
      {{"cell.K=2", "cell.Lx=3"}, "", "cell.Lx", "3", "[4, inf)"},  // a ring of 2 needs 3 cells along x
      {{"md.geometry=periodic", "cell.Ly=5"}, "", "cell.Ly", "5", "[6, inf)"},
      {{"md.geometry=periodic", "md.Lz=8", "md.cell_size=3"}, "", "md.Lz", "8", "[9, inf)"},
      {{"md.geometry=periodic", "md.phi=0.3", "gas.N0=10"}, "", "md.phi", "0.3", "(0, 0.193925]"},
      // A gas that cannot be placed: denser than random sequential addition reaches, or found so.
      {{"md.geometry=periodic", "md.phi=0.5"}, "", "md.phi", "0.5", "(0, 0.38]"},
      {{"md.geometry=periodic", "gas.N0=100000"}, "", "gas.N0", "100000", "[1, 58785]"},
      {{"md.geometry=periodic", "md.phi=0.37"}, "", "md.phi", "0.37", "(0, 0.37)"},
      {{"cell.Lx=3", "cell.Ly=3", "gas.N0=200", "md.init_phi=0.35"}, "", "md.init_phi", "0.35", "(0, 0.35)"},
  };
}

TEST(CliBadInput, EveryBadConfigurationExitsTwoNamingKeyValueAndRangeAndWritesNothing) {
  const auto dir = test::fresh_scratch_dir("bad_input_md");
  const fs::path out = dir / "out", toml = dir / "in.toml";
  std::set<std::string> keys_tested;
  for (const auto& c : bad_configs()) {
    std::string args = "md --no-plot";
    if (!c.toml.empty()) {
      write_file_atomic(toml, c.toml);
      args += " " + toml.string();
    }
    std::string label = c.toml;
    for (const auto* sets : {&kShortRun, &c.sets}) {
      for (const auto& s : *sets) {
        args += " --set " + s;
        if (sets == &c.sets) label += " " + s;
      }
    }
    args += " --out " + out.string();
    const auto r = run(args);
    std::string allowed = c.allowed;
    if (allowed.empty()) {
      const KeySpec* spec = find_key(c.key);
      ASSERT_NE(spec, nullptr) << c.key;
      allowed = spec->range_text();
    }
    EXPECT_EQ(r.status, 2) << label << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "'" + c.key + "'")) << label << ": the key\n" << r.output;
    EXPECT_TRUE(contains(r.output, "got " + c.value)) << label << ": the value\n" << r.output;
    EXPECT_TRUE(contains(r.output, allowed)) << label << ": the range " << allowed << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << label << ": no run output for a refused configuration";
    fs::remove_all(out);
    fs::remove(toml);
    keys_tested.insert(c.key);
  }
  for (const auto& spec : md_config_keys())
    EXPECT_TRUE(keys_tested.count(spec.name)) << "no bad value of " << spec.name << " is tested";
  fs::remove_all(dir);
}

// A refused configuration leaves an --out DIR that holds another run untouched.
TEST(CliBadInput, ARefusedConfigurationLeavesAnExistingRunAlone) {
  const auto dir = test::fresh_scratch_dir("bad_input_keep");
  fs::remove_all(dir);
  ASSERT_EQ(run("flux --set run.t_end=2000 --set run.t_skip=0 --no-plot --out " + dir.string()).status, 0);
  const std::string config = read_file(dir / "config.toml"), counts = read_file(dir / "counts.csv");
  const auto r =
      run("md --force --set cell.Lx=3 --set cell.Ly=3 --set gas.N0=200 --set md.init_phi=0.35 --out " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(read_file(dir / "config.toml"), config) << "an unplaceable gas must not overwrite config.toml";
  EXPECT_EQ(read_file(dir / "counts.csv"), counts);
  fs::remove_all(dir);
}

TEST(CliBadInput, UnknownBenchCaseExitsTwoListingTheKnownOnes) {
  for (const char* args : {"bench --case nope", "bench --quick --case hs_periodic_n1600 --case nope"}) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "'nope'")) << r.output;
    for (const char* known : {"hs_periodic_n1600", "hs_periodic_n32000", "bilayer_n1600_v0.85", "cell3_n1600_v0.85"})
      EXPECT_TRUE(contains(r.output, known)) << args << ": the known cases\n" << r.output;
    EXPECT_FALSE(contains(r.output, "collisions/s")) << "no case may run:\n" << r.output;
  }
}

// analyze and plot on a run directory whose counts.csv is missing or damaged: exit 2, the file and
// the line, and summary.json and the plot left as they were.
TEST(CliBadInput, DamagedRunDirectoryExitsTwoNamingFileAndLine) {
  const auto root = test::fresh_scratch_dir("bad_input_runs");
  const fs::path good = root / "good";
  ASSERT_EQ(run("flux --set run.t_end=2000 --set run.t_skip=0 --no-plot --out " + good.string()).status, 0);
  const std::string text = read_file(good / "counts.csv");
  // Line n (1-based) of counts.csv starts at line_start(n).
  auto line_start = [&](int n) {
    std::size_t pos = 0;
    for (int i = 1; i < n; ++i) pos = text.find('\n', pos) + 1;
    return pos;
  };
  const auto lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  ASSERT_GT(lines, 10);
  struct Damage {
    std::string name;
    std::string counts;  // "" = no counts.csv
    std::string where;   // expected in the message after the file's path
  };
  std::string non_numeric = text;
  const std::size_t third = line_start(3), comma = non_numeric.find(',', third);
  non_numeric.replace(comma + 1, non_numeric.find(',', comma + 1) - comma - 1, "abc");
  const std::string header_K2 = "t,Nl_1,Nl_2,Nh_1,Nh_2,T_1,T_2";
  const std::string wrong_K = header_K2 + text.substr(text.find('\n'));
  const std::string short_row = text.substr(0, line_start(5)) + "1.5,2,3\n" + text.substr(line_start(6));
  const std::vector<Damage> damages = {
      {"missing", "", ""},
      {"cut_mid_line", text.substr(0, line_start(lines) + 8), ":" + std::to_string(lines) + ":"},
      {"cut_mid_number", text.substr(0, text.size() - 2), ":" + std::to_string(lines) + ":"},
      {"header_of_wrong_K", wrong_K, ":1:"},
      {"non_numeric_cell", non_numeric, ":3:"},
      {"short_row", short_row, ":5:"},
      {"header_only", text.substr(0, line_start(2)), ":2:"},
  };
  for (const auto& d : damages) {
    const fs::path dir = root / d.name;
    fs::create_directories(dir);
    for (const char* f : {"config.toml", "summary.json"}) fs::copy_file(good / f, dir / f);
    if (!d.counts.empty()) write_file_atomic(dir / "counts.csv", d.counts);
    const std::string summary = read_file(dir / "summary.json");
    for (const char* command : {"analyze", "plot"}) {
      const auto r = run(std::string(command) + " " + dir.string());
      const std::string label = std::string(command) + " " + d.name;
      EXPECT_EQ(r.status, 2) << label << "\n" << r.output;
      EXPECT_TRUE(contains(r.output, (dir / "counts.csv").string() + d.where)) << label << "\n" << r.output;
      EXPECT_EQ(read_file(dir / "summary.json"), summary) << label << ": summary.json rewritten";
      EXPECT_FALSE(fs::exists(dir / "counts.png")) << label << ": a plot of a damaged table";
    }
  }
  // The undamaged directory is accepted by both (what the damage alone breaks).
  EXPECT_EQ(run("analyze " + good.string()).status, 0);
  fs::remove_all(root);
}

}  // namespace
