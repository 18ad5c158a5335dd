// End to end: `granclock md` writes the shared outputs with event statistics; `granclock bench`
// prints its JSON; bad keys exit with status 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "ScratchDir.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  return WEXITSTATUS(std::system((std::string(GRANCLOCK_EXE) + " " + args).c_str()));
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
  const fs::path a = granclock::test::scratch_path("md_cli_a"),
                 b = granclock::test::scratch_path("md_cli_b");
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
  const fs::path a = granclock::test::scratch_path("md_cli_plot"),
                 b = granclock::test::scratch_path("md_cli_noplot");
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

TEST(MdCommand, BadKeyExitsWithStatus2) {
  EXPECT_EQ(run("md --set md.nonsense=1 --out /tmp/granclock_md_bad 2> /dev/null"), 2);
  EXPECT_EQ(run("md --set md.geometry=sphere --out /tmp/granclock_md_bad 2> /dev/null"), 2);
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
