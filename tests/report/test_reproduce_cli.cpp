// End-to-end: `granclock reproduce --scale test` writes a report whose every referenced file
// exists, whose figure data parse, whose claims follow from the data (and change when the data
// do), and which headless Chromium shows with every image loaded.
#include <gtest/gtest.h>

#include "CommandRun.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "io/ConfigFile.hpp"
#include "io/Summary.hpp"

using namespace granclock;
namespace fs = std::filesystem;

namespace {

using Result = test::CommandResult;
using test::run_shell;

Result reproduce(const fs::path& dir, const std::string& extra = "") {
  return run_shell(std::string(GRANCLOCK_EXE) + " reproduce --scale test -j 2 --out " + dir.string() + " " + extra);
}

// The claims table of report.md: claim number -> verdict.
std::map<int, std::string> verdicts(const fs::path& dir) {
  std::map<int, std::string> v;
  std::istringstream md(read_file(dir / "report.md"));
  static const std::regex row(R"(^\| (\d+) \| .* \| \*\*(reproduced|not reproduced|not determined)\*\* \|$)");
  for (std::string line; std::getline(md, line);) {
    std::smatch m;
    if (std::regex_match(line, m, row)) v[std::stoi(m[1])] = m[2];
  }
  return v;
}

// Every relative src= / href= of index.html and every ](link) of report.md.
std::set<std::string> references(const fs::path& dir) {
  std::set<std::string> refs;
  const std::string html = read_file(dir / "index.html");
  static const std::regex attr(R"re((?:src|href)="([^"#]+)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attr); it != std::sregex_iterator(); ++it)
    refs.insert((*it)[1]);
  const std::string md = read_file(dir / "report.md");
  static const std::regex link(R"(\]\(([^)#\s]+)\))");
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator(); ++it)
    refs.insert((*it)[1]);
  return refs;
}

// A CSV parses: a header, then rows with as many fields as it has; a column is numeric in every
// row or in none.
void expect_csv_parses(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::string header;
  ASSERT_TRUE(std::getline(in, header)) << file;
  const auto split = [](const std::string& s) {
    std::vector<std::string> f;
    std::stringstream ss(s);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (!s.empty() && s.back() == ',') f.emplace_back();
    return f;
  };
  const auto cols = split(header).size();
  std::vector<int> numeric(cols, 0);
  int rows = 0, line_no = 1;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto f = split(line);
    ASSERT_EQ(f.size(), cols) << file << ":" << line_no;
    for (std::size_t c = 0; c < cols; ++c) {
      char* end = nullptr;
      std::strtod(f[c].c_str(), &end);
      numeric[c] += (!f[c].empty() && *end == '\0') || f[c] == "nan" ? 1 : 0;
    }
    ++rows;
  }
  EXPECT_GT(rows, 0) << file;
  for (std::size_t c = 0; c < cols; ++c) EXPECT_TRUE(numeric[c] == 0 || numeric[c] == rows) << file << " column " << c;
}

std::string chromium(const std::string& args, const fs::path& profile) {
  fs::remove_all(profile);
  const auto r = run_shell(std::string(GRANCLOCK_CHROMIUM) +
                           " --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking "
                           "--disable-component-update --disable-sync --user-data-dir=" +
                           profile.string() + " " + args);
  EXPECT_EQ(r.status, 0) << "chromium (scripts/install-deps installs it): " << r.output;
  return r.output;
}

// What the page's own check wrote on <body data-images="...">.
std::string image_check(const fs::path& index, const fs::path& profile) {
  const auto dom = chromium("--virtual-time-budget=20000 --dump-dom file://" + fs::absolute(index).string(), profile);
  std::smatch m;
  return std::regex_search(dom, m, std::regex(R"re(data-images="([^"]*)")re")) ? std::string(m[1]) : "no marker";
}

// Sets the state of every summary.json of a sweep's runs at phi_h (or all, phi < 0) and v' (or all).
void set_states(const fs::path& sweep, double phi, double v, const std::string& state, int light_first = -1,
                int decided = -1) {
  for (const auto& run : fs::directory_iterator(sweep / "runs")) {
    ConfigSource src;
    src.file = run.path() / "config.toml";
    const Config c = load_config(src);
    if ((phi >= 0 && std::abs(c.gas.phi_h - phi) > 1e-9) || (v >= 0 && std::abs(c.drive.v_prime - v) > 1e-9)) continue;
    const auto file = run.path() / "out" / "summary.json";
    auto j = read_json(file);
    j["state"] = state;
    if (light_first >= 0)
      j["dissolutions"] = {{"list", nlohmann::json::array()}, {"light_half_first", light_first}, {"decided", decided}};
    write_json(j, file);
  }
}

}  // namespace

TEST(ReproduceCli, TestScaleReportIsCompleteAndItsClaimsFollowTheData) {
  const auto dir = test::fresh_scratch_dir("reproduce") / "report";
  const auto exported = dir.parent_path() / "results";
  const auto r = reproduce(dir, "--export " + exported.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // Progress: every stage announced on stderr.
  for (int k = 1; k <= 5; ++k) EXPECT_NE(r.output.find("reproduce [" + std::to_string(k) + "/5]"), std::string::npos);
  // The steps that compute many points say how many, and how long they took.
  EXPECT_NE(r.output.find("reproduce: flux scan "), std::string::npos);
  EXPECT_NE(r.output.find(" points in "), std::string::npos);
  EXPECT_NE(r.output.find("reproduce: measured flux model "), std::string::npos) << r.output;

  // Every file the report refers to exists; every figure has its PNG, SVG, data and script.
  const auto refs = references(dir);
  EXPECT_GT(refs.size(), 30u);
  for (const auto& f : refs) EXPECT_TRUE(fs::exists(dir / f)) << f;
  // The oscillating run in the 3-D viewer, beside Fig. 2, with three.js inlined.
  EXPECT_NE(std::find(refs.begin(), refs.end(), "figures/viewer_osc.html"), refs.end());
  EXPECT_NE(read_file(dir / "figures" / "viewer_osc.html").find("REVISION"), std::string::npos);
  int figures = 0;
  for (const auto& e : fs::directory_iterator(dir / "figures")) {
    const auto& p = e.path();
    if (p.extension() == ".csv") expect_csv_parses(p);
    if (p.extension() == ".png") {
      ++figures;
      EXPECT_EQ(read_file(p).substr(1, 3), "PNG") << p;
    }
    if (p.extension() == ".gp") {
      const auto stem = p.parent_path() / p.stem();
      EXPECT_TRUE(fs::exists(stem.string() + ".png") && fs::exists(stem.string() + ".svg")) << p;
    }
  }
  EXPECT_GE(figures, 14);  // Fig. 1a-d, 2a-e, 3a-b, dwell times, the cycles, hopping against K
  const std::string html = read_file(dir / "index.html");
  EXPECT_EQ(html.find("://"), std::string::npos) << "the page must not load anything from the network";
  EXPECT_EQ(html.find("issue"), std::string::npos) << "no development notes in the report";
  for (const char* s : {"Fig. 1(a)", "Fig. 1(d)", "Fig. 2(a)", "Fig. 3(a)", "Fig. 3(b)", "claims", "wall time"})
    EXPECT_NE(html.find(s), std::string::npos) << s;

  // The grid was refined in v' (test scale: step 0.1) where neighbouring majorities differ.
  EXPECT_EQ(read_file(dir / "sweeps" / "md_phase_diagram" / "refined_points.csv"),
            "drive.v_prime,gas.phi_h\n0.7,0.2\n0.7,0.6\n");

  // What the MD cost, from each run's completion marker (one core per run).
  const std::string first = read_file(dir / "report.md");
  EXPECT_NE(first.find("core-hours over 15 of its 15 complete runs (each run's own duration on one core, from its "
                       "complete.json); hosts: "),
            std::string::npos)
      << first;

  // The claims table: twelve verdicts, read from the data.
  auto v = verdicts(dir);
  ASSERT_EQ(v.size(), 12u) << read_file(dir / "report.md");

  // --export kept the results of every MD run (summary.json), and the counts of each state's first
  // replica (Fig. 1(a-c)); on a fresh machine, --import makes them complete runs again and the
  // report draws the same verdicts and Fig. 1(a-c) without running the MD.
  int exported_runs = 0;
  for (const auto& e : fs::recursive_directory_iterator(exported)) {
    if (e.path().filename() != "out") continue;
    ++exported_runs;
    const bool state_run = e.path().string().find("md_states") != std::string::npos;
    for (const auto& f : fs::directory_iterator(e.path())) {
      const auto name = f.path().filename().string();
      EXPECT_TRUE(name == "summary.json" || (state_run && name == "counts.csv")) << f.path();
    }
    if (state_run) {
      EXPECT_TRUE(fs::exists(e.path() / "counts.csv")) << e.path();  // test scale: one replica
    }
  }
  EXPECT_EQ(exported_runs, 15);  // 3 states, 8 grid, 4 refined
  const auto elsewhere = dir.parent_path() / "elsewhere";
  const auto imported = reproduce(elsewhere, "--no-run --import " + exported.string());
  ASSERT_EQ(imported.status, 0) << imported.output;
  EXPECT_NE(imported.output.find("md_phase_diagram: copied 12 complete runs"), std::string::npos) << imported.output;
  EXPECT_EQ(verdicts(elsewhere), v);
  const std::string md_elsewhere = read_file(elsewhere / "report.md");
  EXPECT_EQ(md_elsewhere.find("holds no counts.csv"), std::string::npos);
  EXPECT_NE(md_elsewhere.find("figures/fig1a_md_v"), std::string::npos) << md_elsewhere;
  for (const auto& f : references(elsewhere)) EXPECT_TRUE(fs::exists(elsewhere / f)) << f;

  // Change the data, redraw without running the MD, and see the verdicts follow. Claim 1: the three
  // states at phi_h = 0.2; claim 4: light spheres first (a sign test over the dissolutions).
  set_states(dir / "sweeps" / "md_states", -1, 0.6, "ASY", 5, 5);
  set_states(dir / "sweeps" / "md_states", -1, 0.65, "OSC", 0, 0);
  set_states(dir / "sweeps" / "md_states", -1, 0.8, "HOM", 0, 0);
  set_states(dir / "sweeps" / "md_phase_diagram", 0.2, -1, "HOM", 0, 0);
  ASSERT_EQ(reproduce(dir, "--no-run").status, 0);
  // Drawn from earlier runs: it says so, with their age, instead of a wall time of its own.
  const std::string redrawn = read_file(dir / "report.md");
  EXPECT_NE(redrawn.find("Drawn with `--no-run`"), std::string::npos);
  EXPECT_NE(redrawn.find("its 15 MD runs finished"), std::string::npos);  // 3 states, 8 grid, 4 refined
  EXPECT_EQ(redrawn.find("wall time"), std::string::npos);
  v = verdicts(dir);
  EXPECT_EQ(v[1], "reproduced");
  EXPECT_EQ(v[4], "reproduced");                                    // 5 of 5, p = 1/32
  set_states(dir / "sweeps" / "md_states", -1, 0.65, "HOM", 0, 0);  // no OSC left, every point decided
  set_states(dir / "sweeps" / "md_states", -1, 0.6, "ASY", 0, 5);   // heavy first in 5 of 5
  ASSERT_EQ(reproduce(dir, "--no-run").status, 0);
  v = verdicts(dir);
  EXPECT_EQ(v[1], "not reproduced");
  EXPECT_EQ(v[4], "not reproduced");
  set_states(dir / "sweeps" / "md_states", -1, 0.65, "undecided", 0, 0);
  ASSERT_EQ(reproduce(dir, "--no-run").status, 0);
  EXPECT_EQ(verdicts(dir)[1], "not determined");

  // Headless Chromium: every image decodes, and the page is not blank.
  const auto profile = test::scratch_path("reproduce_chromium");
  const std::string check = image_check(dir / "index.html", profile);
  long images = 0;
  for (auto pos = html.find("<img "); pos != std::string::npos; pos = html.find("<img ", pos + 1)) ++images;
  EXPECT_EQ(check, "ok " + std::to_string(images));
  const auto shot = dir.parent_path() / "screenshot.png";
  chromium(
      "--screenshot=" + shot.string() + " --window-size=1200,4000 file://" + fs::absolute(dir / "index.html").string(),
      profile);
  const auto stats = test::png_stats(shot, GRANCLOCK_PYTHON3);
  ASSERT_EQ(stats.run.status, 0) << stats.run.output;
  EXPECT_EQ(stats.width, 1200);
  EXPECT_EQ(stats.height, 4000);
  EXPECT_GT(stats.inked, 0.05) << "the screenshot is (nearly) blank";
  EXPECT_GT(stats.colours, 200) << "the screenshot has too few colours to hold figures";
  // The page's check can fail: a missing figure is reported as broken.
  fs::remove(dir / "figures" / "fig3a_flux_deterministic.png");
  EXPECT_EQ(image_check(dir / "index.html", profile).rfind("broken: figures/fig3a_flux_deterministic.png", 0), 0u);
  fs::remove_all(profile);
}

TEST(ReproduceCli, SlurmSubmitsTheMdSweepsAndTheReportSaysWhatIsPending) {
  // A stand-in sbatch that records its arguments and answers a job id, as `sbatch --parsable` does.
  const auto root = test::fresh_scratch_dir("reproduce_slurm");
  const auto bin = root / "bin";
  fs::create_directories(bin);
  write_file_atomic(bin / "sbatch",
                    "#!/bin/sh\necho \"$@\" >> \"" + (root / "sbatch_calls").string() + "\"\necho 4242\n");
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  const auto dir = root / "report";
  const auto r = run_shell("PATH=" + bin.string() + ":$PATH " + GRANCLOCK_EXE +
                           " reproduce --scale test -j 2 --slurm --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string calls = read_file(root / "sbatch_calls");
  for (const char* sweep : {"md_states", "md_phase_diagram"}) {
    EXPECT_TRUE(fs::exists(dir / "sweeps" / sweep / "sweep.sbatch")) << sweep;
    EXPECT_NE(calls.find((dir / "sweeps" / sweep / "sweep.sbatch").string()), std::string::npos) << calls;
  }
  // Nothing has run: the MD claims cannot be decided, and the report says why.
  const auto v = verdicts(dir);
  for (int k : {1, 2, 3, 4}) EXPECT_EQ(v.at(k), "not determined") << k;
  const std::string md = read_file(dir / "report.md");
  EXPECT_NE(md.find("the three states 0 of 3, the phase diagram 0 of 8 runs"), std::string::npos);
  EXPECT_NE(md.find("submitted to Slurm"), std::string::npos);
  for (const auto& f : references(dir)) EXPECT_TRUE(fs::exists(dir / f)) << f;
}
