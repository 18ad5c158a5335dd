// The viewer page (render/ViewerPage): positions packed as uint16 round-trip within a quantum, frames
// are subsampled evenly with both ends kept, the page inlines three.js and references nothing
// remote, its base64 blob is the packed data, and bad run directories are refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>

#include "ScratchDir.hpp"
#include "SmallMdRun.hpp"
#include "core/ConfigKeys.hpp"
#include "io/ConfigFile.hpp"
#include "io/MdOutputs.hpp"
#include "io/OutputLayout.hpp"
#include "render/ViewerPage.hpp"

using namespace granclock;

namespace {

namespace fs = std::filesystem;

std::vector<render::XyzSnapshot> random_frames(int frames, int spheres, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0.0, 180.0), y(0.0, 60.0), z(1.0, 140.0);
  std::vector<render::XyzSnapshot> out(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    auto& s = out[static_cast<std::size_t>(f)];
    s.time = f;
    s.spheres.resize(static_cast<std::size_t>(spheres));
    for (int i = 0; i < spheres; ++i) {
      auto& sp = s.spheres[static_cast<std::size_t>(i)];
      sp.species = i % 5 == 0 ? 1 : 0;
      sp.position = {x(rng), y(rng), z(rng)};
      sp.radius = 1;
      sp.id = i;
    }
  }
  return out;
}

std::vector<std::uint8_t> base64_decode(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : text) {
    const auto v = alphabet.find(c);
    if (v == std::string::npos) continue;  // '=' padding
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xffu));
    }
  }
  return out;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A run directory: config.toml of a 2-compartment cell and `frames` snapshots of a small MD run.
fs::path make_run_dir(const std::string& name, int frames) {
  const fs::path dir = test::fresh_scratch_dir(name);
  md::Simulation sim = test::small_snapshot_run();
  Config cfg;
  cfg.cell.K = 2;
  cfg.gas.N0 = 200;
  cfg.gas.mass_ratio = 8.0 / 3.0;
  cfg.run.seed = 7;
  write_resolved_config(cfg, dir / layout::kConfig.name);
  fs::create_directories(dir / layout::kSnapshots.name);
  for (int k = 0; k < frames; ++k) {
    sim.run_until(sim.time() + 0.5);
    write_md_snapshot(dir / layout::kSnapshots.name / layout::snapshot_name(10 * k), sim);
  }
  return dir;
}

template <class F>
std::string config_error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a ConfigError: ") + e.what();
  }
  return "no error";
}

TEST(ViewerPage, PackingRoundTripsWithinAQuantumPerAxis) {
  const auto frames = random_frames(7, 300, 11);
  const auto p = render::pack_positions(frames);
  ASSERT_EQ(p.frames, 7);
  ASSERT_EQ(p.spheres, 300);
  ASSERT_EQ(p.q.size(), std::size_t{7 * 300 * 3});
  for (int f = 0; f < 7; ++f)
    for (int i = 0; i < 300; ++i) {
      const auto back = p.position(f, i);
      for (std::size_t a = 0; a < 3; ++a) {
        const double quantum = (p.hi[a] - p.lo[a]) / 65535.0;
        ASSERT_LE(std::abs(back[a] - frames[std::size_t(f)].spheres[std::size_t(i)].position[a]), quantum)
            << "frame " << f << " sphere " << i << " axis " << a;
      }
    }
  // The range is the spheres' own: its ends are hit exactly.
  const auto q = std::minmax_element(p.q.begin(), p.q.end());
  EXPECT_EQ(*q.first, 0);
  EXPECT_EQ(*q.second, 65535);
  // Bytes little-endian, and base64 decodes back to them.
  const auto bytes = render::packed_bytes(p);
  ASSERT_EQ(bytes.size(), 2 * p.q.size());
  EXPECT_EQ(bytes[0] | (bytes[1] << 8), p.q[0]);
  EXPECT_EQ(base64_decode(render::base64_encode(bytes)), bytes);
}

TEST(ViewerPage, Base64MatchesKnownVectors) {
  const auto enc = [](const std::string& s) { return render::base64_encode({s.begin(), s.end()}); };
  EXPECT_EQ(enc(""), "");
  EXPECT_EQ(enc("M"), "TQ==");
  EXPECT_EQ(enc("Ma"), "TWE=");
  EXPECT_EQ(enc("Man"), "TWFu");
  EXPECT_EQ(render::base64_encode({0xff, 0xfe, 0x00}), "//4A");
  EXPECT_EQ(render::base64_encode({0xff, 0xfe, 0x00, 0x01}), "//4AAQ==");
}

TEST(ViewerPage, PackingRefusesFramesOfDifferentSpheres) {
  auto frames = random_frames(3, 10, 1);
  frames[2].spheres.pop_back();
  EXPECT_NE(config_error_of([&] { (void)render::pack_positions(frames); }).find("holds 9 spheres"), std::string::npos);
  frames = random_frames(3, 10, 1);
  frames[1].spheres[4].species = 1;
  EXPECT_NE(config_error_of([&] { (void)render::pack_positions(frames); }).find("changes species"), std::string::npos);
}

TEST(ViewerPage, PicksEvenlySpacedFramesWithFirstAndLast) {
  using V = std::vector<std::size_t>;
  EXPECT_EQ(render::pick_frames(5, {.max_frames = 400, .every = 1}), (V{0, 1, 2, 3, 4}));
  EXPECT_EQ(render::pick_frames(10, {.max_frames = 4, .every = 1}), (V{0, 3, 6, 9}));
  EXPECT_EQ(render::pick_frames(10, {.max_frames = 400, .every = 3}), (V{0, 3, 6, 9}));
  EXPECT_EQ(render::pick_frames(10, {.max_frames = 1, .every = 1}), (V{0}));
  const auto p = render::pick_frames(1001, {.max_frames = 400, .every = 1});
  ASSERT_EQ(p.size(), 400u);
  EXPECT_EQ(p.front(), 0u);
  EXPECT_EQ(p.back(), 1000u);
  for (std::size_t i = 1; i < p.size(); ++i) {  // gaps of 1000/399 = 2.506...: 2 or 3
    EXPECT_GE(p[i] - p[i - 1], 2u) << i;
    EXPECT_LE(p[i] - p[i - 1], 3u) << i;
  }
}

TEST(ViewerPage, PageInlinesThreeJsAndTheDataAndFetchesNothing) {
  const fs::path dir = make_run_dir("viewer_page", 3);
  const fs::path out = dir / "view.html";
  const auto info = render::write_viewer_page(dir, out);
  EXPECT_EQ(info.snapshots, 3);
  EXPECT_EQ(info.frames, 3);
  EXPECT_EQ(info.spheres, 200);
  EXPECT_EQ(info.data_bytes, std::size_t{3 * 200 * 3 * 2});
  const std::string page = slurp(out);
  EXPECT_EQ(info.page_bytes, page.size());
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos) << "three.js r111 not inlined";
  EXPECT_NE(page.find("THREE.OrbitControls"), std::string::npos) << "OrbitControls not inlined";
  EXPECT_FALSE(std::regex_search(page, std::regex(R"(<script[^>]*\ssrc\s*=)", std::regex::icase)));
  EXPECT_FALSE(std::regex_search(page, std::regex(R"((src|href)\s*=\s*["']?\s*https?:)", std::regex::icase)));
  EXPECT_EQ(page.find("@@"), std::string::npos) << "a placeholder left unfilled";
  // The blob is the packed positions of the snapshots.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(page, m, std::regex(R"(id="positions">([A-Za-z0-9+/=]*)</script>)")));
  std::vector<render::XyzSnapshot> frames;
  for (const auto& f : render::list_snapshots(dir)) frames.push_back(render::read_xyz_snapshot(f));
  EXPECT_EQ(base64_decode(m[1]), render::packed_bytes(render::pack_positions(frames)));
  // The footer states the size and the packing.
  EXPECT_NE(page.find("uint16"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ViewerPage, MaxFramesSubsamplesTheSnapshots) {
  const fs::path dir = make_run_dir("viewer_subsample", 5);
  const auto info = render::write_viewer_page(dir, dir / "v.html", {.max_frames = 3, .every = 1});
  EXPECT_EQ(info.snapshots, 5);
  EXPECT_EQ(info.frames, 3);
  fs::remove_all(dir);
}

TEST(ViewerPage, RefusesBadRunDirectoriesByName) {
  const fs::path missing = test::scratch_path("viewer_missing");
  fs::remove_all(missing);
  EXPECT_NE(
      config_error_of([&] { (void)render::write_viewer_page(missing, missing / "v.html"); }).find("does not exist"),
      std::string::npos);

  const fs::path dir = make_run_dir("viewer_bad", 2);
  fs::remove_all(dir / layout::kSnapshots.name);
  const auto no_snapshots = config_error_of([&] { (void)render::write_viewer_page(dir, dir / "v.html"); });
  EXPECT_NE(no_snapshots.find("no snapshots"), std::string::npos) << no_snapshots;
  EXPECT_NE(no_snapshots.find("md.snapshot_every"), std::string::npos) << no_snapshots;

  fs::create_directories(dir / layout::kSnapshots.name);
  std::ofstream(dir / layout::kSnapshots.name / "snapshot_3.xyz") << "2\nnot a frame line\n";
  const auto damaged = config_error_of([&] { (void)render::write_viewer_page(dir, dir / "v.html"); });
  EXPECT_NE(damaged.find("snapshot_3.xyz"), std::string::npos) << damaged;
  EXPECT_NE(damaged.find("line"), std::string::npos) << damaged;

  Config periodic;
  periodic.md.geometry = MdGeometry::Periodic;
  write_resolved_config(periodic, dir / layout::kConfig.name);
  const auto not_cell = config_error_of([&] { (void)render::write_viewer_page(dir, dir / "v.html"); });
  EXPECT_NE(not_cell.find("not a compartment cell"), std::string::npos) << not_cell;
  fs::remove(dir / layout::kConfig.name);
  const auto no_config = config_error_of([&] { (void)render::write_viewer_page(dir, dir / "v.html"); });
  EXPECT_NE(no_config.find("config.toml"), std::string::npos) << no_config;
  fs::remove_all(dir);
}

}  // namespace
