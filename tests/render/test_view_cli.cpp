// End to end: a small MD run with snapshots, `granclock view` on it, and the page opened in headless
// Chromium (software WebGL): its script decodes the data and builds the scene without an error and
// says so on <body data-viewer-ready="frames=F spheres=N">. Bad run directories exit with status 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "CommandRun.hpp"
#include "io/OutputLayout.hpp"

namespace {

namespace fs = std::filesystem;
using granclock::test::run_granclock;
using granclock::test::run_shell;

// The DOM after the page's scripts ran (a fresh profile, nothing fetched).
std::string dump_dom(const fs::path& page, const fs::path& profile) {
  fs::remove_all(profile);
  const auto r =
      run_shell(std::string(GRANCLOCK_CHROMIUM) +
                " --headless --no-sandbox --enable-unsafe-swiftshader --use-angle=swiftshader --no-first-run "
                "--disable-background-networking --disable-component-update --disable-sync "
                "--virtual-time-budget=5000 --user-data-dir=" +
                profile.string() + " --dump-dom file://" + fs::absolute(page).string());
  EXPECT_EQ(r.status, 0) << "chromium (scripts/install-deps installs it): " << r.output;
  fs::remove_all(profile);
  return r.output;
}

std::string body_attribute(const std::string& dom, const std::string& name) {
  std::smatch m;
  return std::regex_search(dom, m, std::regex(name + R"re(="([^"]*)")re")) ? std::string(m[1]) : "";
}

TEST(ViewCommand, WritesAPageThatChromiumRunsWithoutError) {
  const fs::path dir = granclock::test::fresh_scratch_dir("view_cli") / "run";
  const auto md = run_granclock(
      "md --set gas.N0=200 --set run.t_end=12 --set run.dt_sample=1 --set run.t_skip=0 "
      "--set md.snapshot_every=2 --set md.progress_interval=0 --no-plot --out " +
      dir.string());
  ASSERT_EQ(md.status, 0) << md.output;
  int snapshots = 0;
  for (const auto& e : fs::directory_iterator(dir / granclock::layout::kSnapshots.name))
    snapshots += e.is_regular_file();
  ASSERT_GE(snapshots, 5);

  const auto view = run_granclock("view " + dir.string());
  ASSERT_EQ(view.status, 0) << view.output;
  const fs::path page = dir / "view.html";
  ASSERT_TRUE(fs::exists(page));
  EXPECT_NE(view.output.find(std::to_string(snapshots) + " frames"), std::string::npos) << view.output;
  EXPECT_NE(view.output.find("uint16"), std::string::npos) << view.output;

  const std::string dom = dump_dom(page, granclock::test::scratch_path("view_chromium"));
  EXPECT_EQ(body_attribute(dom, "data-viewer-error"), "");
  EXPECT_EQ(body_attribute(dom, "data-viewer-ready"), "frames=" + std::to_string(snapshots) + " spheres=200")
      << dom.substr(0, 2000);

  // --max-frames subsamples; --out names the page.
  const auto sub = run_granclock("view " + dir.string() + " --max-frames 3 --out " + (dir / "small.html").string());
  ASSERT_EQ(sub.status, 0) << sub.output;
  EXPECT_NE(sub.output.find("3 frames (of " + std::to_string(snapshots) + " snapshots)"), std::string::npos)
      << sub.output;
  EXPECT_EQ(
      body_attribute(dump_dom(dir / "small.html", granclock::test::scratch_path("view_chromium")), "data-viewer-ready"),
      "frames=3 spheres=200");

  // A run without snapshots, and no run at all: bad input (exit 2) with the reason.
  fs::remove_all(dir / granclock::layout::kSnapshots.name);
  const auto none = run_granclock("view " + dir.string());
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("md.snapshot_every"), std::string::npos) << none.output;
  const auto missing = run_granclock("view " + (dir / "nowhere").string());
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("does not exist"), std::string::npos) << missing.output;
  fs::remove_all(dir.parent_path());
}

}  // namespace
