// The POV-Ray scene of the cell (spheres, wall panes around the window slot, end walls, framing)
// and a real render with povray: a PNG of the requested size, and the same picture as PPM decoded
// to check that it shows red (light) spheres on the left, blue (heavy) ones on the right.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ScratchDir.hpp"
#include "core/Config.hpp"
#include "render/CellRender.hpp"

using namespace granclock;
using render::CellGeometry;
using render::SnapshotSphere;

namespace {

namespace fs = std::filesystem;

// Spheres on a lattice in compartment `compartment` (1-based), from the floor up.
std::vector<SnapshotSphere> block(const CellGeometry& g, int compartment, int species, int count) {
  std::vector<SnapshotSphere> out;
  const double spacing = 2.5;
  const int per_row = static_cast<int>((g.Lx - 4.0) / spacing);
  const int per_layer = per_row * static_cast<int>((g.Ly - 4.0) / spacing);
  for (int n = 0; n < count; ++n) {
    SnapshotSphere s;
    s.species = species;
    s.radius = 1.0;
    s.mass = species == 0 ? 1.0 : 8.0;
    s.id = n;
    const int column = n % per_row;
    const int row = (n % per_layer) / per_row;
    const int layer = n / per_layer;
    s.position = {(compartment - 1) * g.Lx + 2.0 + spacing * column, 2.0 + spacing * row, 1.0 + spacing * layer};
    out.push_back(s);
  }
  return out;
}

std::vector<SnapshotSphere> light_left_heavy_right(const CellGeometry& g, int n_light, int n_heavy) {
  auto spheres = block(g, 1, 0, n_light);
  const auto heavy = block(g, g.K, 1, n_heavy);
  spheres.insert(spheres.end(), heavy.begin(), heavy.end());
  return spheres;
}

struct Box {
  std::array<double, 3> lo, hi;
};

// The boxes of the scene drawn with `texture`, parsed back from the text.
std::vector<Box> scene_boxes(const std::string& scene, const std::string& texture) {
  static const std::string num = R"(([-+0-9.eE]+))";
  const std::regex box_line(R"(^box \{ <)" + num + ", " + num + ", " + num + ">, <" + num + ", " + num + ", " + num +
                            R"(> texture \{ )" + texture + R"( \})");
  std::vector<Box> boxes;
  std::istringstream in(scene);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, box_line)) continue;
    Box b{};
    for (std::size_t a = 0; a < 3; ++a) {
      b.lo[a] = std::stod(m[1 + a].str());
      b.hi[a] = std::stod(m[4 + a].str());
    }
    boxes.push_back(b);
  }
  return boxes;
}

std::size_t count_lines(const std::string& scene, const std::string& prefix, const std::string& contains) {
  std::size_t n = 0;
  std::istringstream in(scene);
  for (std::string line; std::getline(in, line);) n += line.starts_with(prefix) && line.find(contains) != line.npos;
  return n;
}

// The panes of the wall in the plane x = wall_x: thin in x around it (the back pane spans all x).
std::vector<Box> panes_at(const std::vector<Box>& panes, double wall_x) {
  std::vector<Box> at;
  for (const auto& p : panes) {
    if (p.lo[0] <= wall_x + 1e-9 && p.hi[0] >= wall_x - 1e-9 && p.hi[0] - p.lo[0] < 1.0) at.push_back(p);
  }
  return at;
}

double yz_area(const std::vector<Box>& panes) {
  double a = 0;
  for (const auto& p : panes) a += (p.hi[1] - p.lo[1]) * (p.hi[2] - p.lo[2]);
  return a;
}

bool covers(const std::vector<Box>& panes, double y, double z) {
  return std::any_of(panes.begin(), panes.end(),
                     [&](const Box& p) { return p.lo[1] <= y && y <= p.hi[1] && p.lo[2] <= z && z <= p.hi[2]; });
}

// A partition wall's panes leave exactly the window slot open (up to z_top): none overlaps the slot,
// together they cover the rest of the wall, and points just beside the slot are covered.
void expect_slot_open(const CellGeometry& g, const std::vector<Box>& wall, double z_top, double wall_x) {
  const double b = g.window_width > 0 ? g.window_width : g.Ly;
  const double y0 = 0.5 * (g.Ly - b);
  const double y1 = 0.5 * (g.Ly + b);
  const double z0 = g.window_h;
  const double z1 = g.window_h + g.window_H;
  ASSERT_FALSE(wall.empty()) << "no panes at x = " << wall_x;
  for (const auto& p : wall) {
    const bool overlaps = p.lo[1] < y1 - 1e-9 && p.hi[1] > y0 + 1e-9 && p.lo[2] < z1 - 1e-9 && p.hi[2] > z0 + 1e-9;
    EXPECT_FALSE(overlaps) << "a pane of the wall at x = " << wall_x << " covers part of the window: y [" << p.lo[1]
                           << ", " << p.hi[1] << "], z [" << p.lo[2] << ", " << p.hi[2] << "]";
  }
  EXPECT_NEAR(yz_area(wall), g.Ly * z_top - b * g.window_H, 1e-3) << "wall at x = " << wall_x;
  EXPECT_TRUE(covers(wall, 0.5 * g.Ly, z0 - 0.5)) << "below the window, x = " << wall_x;
  EXPECT_TRUE(covers(wall, 0.5 * g.Ly, z1 + 0.5)) << "above the window, x = " << wall_x;
  EXPECT_FALSE(covers(wall, 0.5 * (y0 + y1), 0.5 * (z0 + z1))) << "in the window, x = " << wall_x;
  if (y0 > 0) {
    EXPECT_TRUE(covers(wall, 0.5 * y0, 0.5 * (z0 + z1))) << "beside a narrow window, x = " << wall_x;
  }
}

TEST(CellScene, OneSpherePerInputSphereInItsSpeciesColour) {
  const CellGeometry g;
  const auto spheres = light_left_heavy_right(g, 137, 23);
  render::RenderOptions options;
  options.light_colour = {0.9, 0.1, 0.2};
  options.heavy_colour = {0.1, 0.3, 0.7};
  const std::string scene = render::cell_scene(g, spheres, options);
  EXPECT_EQ(count_lines(scene, "sphere {", "texture { T_light }"), 137U);
  EXPECT_EQ(count_lines(scene, "sphere {", "texture { T_heavy }"), 23U);
  EXPECT_EQ(count_lines(scene, "sphere {", "texture { T_"), 160U);  // nothing else is drawn as a sphere line
  EXPECT_NE(scene.find("#declare T_light = texture { pigment { rgb <0.9, 0.1, 0.2> }"), std::string::npos) << scene;
  EXPECT_NE(scene.find("#declare T_heavy = texture { pigment { rgb <0.1, 0.3, 0.7> }"), std::string::npos);
  // Position and radius as given.
  EXPECT_NE(scene.find("sphere { <2, 2, 1>, 1 texture { T_light } }"), std::string::npos);
}

TEST(CellScene, RingPositionsAreWrappedOntoTheRow) {
  const CellGeometry g;  // a ring of 3 x 60
  SnapshotSphere a, b;
  a.radius = b.radius = 1;
  a.position = {-1.5, 10, 5};
  b.position = {181.25, 20, 5};
  const std::string scene = render::cell_scene(g, {a, b}, {});
  EXPECT_NE(scene.find("sphere { <178.5, 10, 5>, 1"), std::string::npos);
  EXPECT_NE(scene.find("sphere { <1.25, 20, 5>, 1"), std::string::npos);
}

TEST(CellScene, WallPanesLeaveTheWindowSlotOpen) {
  for (const double window_width : {0.0, 20.0}) {
    SCOPED_TRACE(window_width == 0 ? "full-width window" : "narrow window");
    CellGeometry g;
    g.window_width = window_width;
    g.z_extent = 90.0;
    const std::string scene = render::cell_scene(g, light_left_heavy_right(g, 50, 50), {});
    const auto panes = scene_boxes(scene, "T_pane");
    // A ring of 3: the wall at 0 = 180 drawn at both ends, and those at 60 and 120.
    for (int k = 0; k <= g.K; ++k) expect_slot_open(g, panes_at(panes, k * g.Lx), 90.0, k * g.Lx);
    // The panes are what wall_panes() returns.
    EXPECT_EQ(panes.size(), render::wall_panes(g, 90.0).size());
  }
}

TEST(CellScene, ALineHasSolidEndWalls) {
  CellGeometry g;
  g.cyclic = false;
  g.K = 3;
  g.z_extent = 100.0;
  const std::string scene = render::cell_scene(g, light_left_heavy_right(g, 20, 20), {});
  const auto panes = scene_boxes(scene, "T_pane");
  for (const double end : {0.0, g.length()}) {
    const auto wall = panes_at(panes, end);
    ASSERT_EQ(wall.size(), 1U) << "end wall at x = " << end;
    EXPECT_NEAR(yz_area(wall), g.Ly * 100.0, 1e-9) << "end wall at x = " << end << " is not solid";
    EXPECT_TRUE(covers(wall, 0.5 * g.Ly, g.window_h + 0.5 * g.window_H)) << "end wall at x = " << end;
    // On the outside of the cell: the pane does not reach into an end compartment.
    EXPECT_TRUE(end == 0.0 ? wall[0].hi[0] <= 0.0 : wall[0].lo[0] >= end);
  }
  for (int k = 1; k < g.K; ++k) expect_slot_open(g, panes_at(panes, k * g.Lx), 100.0, k * g.Lx);
  const auto kinds = render::wall_panes(g, 100.0);
  EXPECT_EQ(
      std::count_if(kinds.begin(), kinds.end(), [](const auto& p) { return p.kind == render::WallPane::Kind::End; }),
      2);
  // A ring has no end walls.
  g.cyclic = true;
  const auto ring = render::wall_panes(g, 100.0);
  EXPECT_EQ(
      std::count_if(ring.begin(), ring.end(), [](const auto& p) { return p.kind == render::WallPane::Kind::End; }), 0);
}

TEST(CellScene, FramedHeightShowsTheWindowsAndTheGasButNotTheOutliers) {
  CellGeometry g;  // window top at 71
  const double top = g.window_h + g.window_H;
  EXPECT_DOUBLE_EQ(render::framed_height(g, {}), 1.15 * top);
  auto low = block(g, 1, 0, 500);  // a packed block up to z < 30
  EXPECT_DOUBLE_EQ(render::framed_height(g, low), 1.15 * top);
  // 95% of the gas up to z = 100 (the rest far above): framed to the 95th percentile + 3 r.
  std::vector<SnapshotSphere> hot;
  for (int n = 0; n < 1000; ++n) {
    SnapshotSphere s;
    s.radius = 1;
    s.position = {30, 30, n < 950 ? 0.1 * n + 5 : 1e4};
    hot.push_back(s);
  }
  EXPECT_NEAR(render::framed_height(g, hot), 0.1 * 949 + 5 + 3, 0.11);
  // A gas mostly very high is capped at twice the window top.
  for (auto& s : hot) s.position[2] += 500;
  EXPECT_DOUBLE_EQ(render::framed_height(g, hot), 2 * top);
  g.z_extent = 42;
  EXPECT_DOUBLE_EQ(render::framed_height(g, hot), 42);
}

TEST(CellScene, LabelsOnlyWhenAsked) {
  CellGeometry g;
  g.K = 12;
  render::RenderOptions options;
  const std::string with = render::cell_scene(g, {}, options);
  for (int k = 1; k <= g.K; ++k)
    EXPECT_NE(with.find("union {  // compartment " + std::to_string(k) + "\n"), std::string::npos) << k;
  options.labels = false;
  EXPECT_EQ(render::cell_scene(g, {}, options).find("// compartment"), std::string::npos);
}

TEST(CellScene, GeometryFromTheConfig) {
  Config cfg;
  cfg.cell.K = 4;
  cfg.cell.cyclic = false;
  cfg.cell.Lx = 50;
  cfg.cell.Ly = 40;
  cfg.cell.window_h = 30;
  cfg.cell.window_H = 5;
  cfg.cell.window_width = 12;
  const CellGeometry g = render::cell_geometry(cfg);
  EXPECT_EQ(g.K, 4);
  EXPECT_FALSE(g.cyclic);
  EXPECT_EQ(g.Lx, 50);
  EXPECT_EQ(g.Ly, 40);
  EXPECT_EQ(g.window_h, 30);
  EXPECT_EQ(g.window_H, 5);
  EXPECT_EQ(g.window_b(), 12);
  EXPECT_FALSE(g.z_extent.has_value());
}

// ---- real renders ----

bool povray_on_path() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    if (!d.empty() && ::access((fs::path(d) / "povray").c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t big_endian(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

struct Rgb8 {
  int r, g, b;
};

// A binary PPM (P6, maxval 255) as POV-Ray writes it.
std::vector<Rgb8> read_ppm(const fs::path& file, int& width, int& height) {
  const std::string bytes = read_bytes(file);
  std::istringstream in(bytes);
  std::string magic;
  int maxval = 0;
  in >> magic;
  // Comments may follow the magic number.
  while (in >> std::ws && in.peek() == '#') in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  in >> width >> height >> maxval;
  in.get();  // the one blank before the raster
  if (magic != "P6" || maxval != 255 || !in) throw std::runtime_error("not an 8-bit P6 PPM: " + file.string());
  const auto start = static_cast<std::size_t>(in.tellg());
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (bytes.size() < start + 3 * n) throw std::runtime_error("PPM shorter than its header says: " + file.string());
  std::vector<Rgb8> pixels(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = [&](std::size_t k) {
      return static_cast<int>(static_cast<unsigned char>(bytes[start + 3 * i + k]));
    };
    pixels[i] = {c(0), c(1), c(2)};
  }
  return pixels;
}

TEST(CellRender, PovrayIsInstalled) {
  EXPECT_TRUE(povray_on_path()) << "povray is not in PATH: the cell pictures need it; install it with "
                                   "scripts/install-deps (Debian package povray)";
}

TEST(CellRender, RendersAPngOfTheRequestedSize) {
  const fs::path dir = test::fresh_scratch_dir("cell_render_png");
  const CellGeometry g;
  render::RenderOptions options;
  options.width = 360;
  options.height = 180;
  options.threads = 1;
  render::RenderedCell out;
  try {
    out = render::render_cell(g, light_left_heavy_right(g, 150, 50), options, dir / "cell.png");
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  EXPECT_EQ(out.scene, dir / "cell.pov");
  EXPECT_TRUE(fs::exists(out.scene));
  const std::string png = read_bytes(dir / "cell.png");
  ASSERT_GE(png.size(), 33U);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << "no PNG signature";
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian(png, 16), 360U) << "width";
  EXPECT_EQ(big_endian(png, 20), 180U) << "height";
  fs::remove_all(dir);
}

// The same kind of scene as PPM, decoded: red spheres (compartment 1) on the left of the picture,
// blue ones (compartment 3) on the right, and not one colour. Would fail for a blank, black or
// mirrored picture, or one without spheres.
TEST(CellRender, ThePictureShowsRedLightSpheresLeftAndBlueHeavyOnesRight) {
  const fs::path dir = test::fresh_scratch_dir("cell_render_ppm");
  const CellGeometry g;
  render::RenderOptions options;
  options.width = 400;
  options.height = 200;
  options.threads = 1;
  try {
    (void)render::render_cell(g, light_left_heavy_right(g, 150, 50), options, dir / "cell.ppm");
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  int width = 0, height = 0;
  const auto pixels = read_ppm(dir / "cell.ppm", width, height);
  ASSERT_EQ(width, 400);
  ASSERT_EQ(height, 200);
  std::size_t red = 0, blue = 0, white = 0;
  double red_x = 0, blue_x = 0;
  std::set<int> colours;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const auto [r, gr, b] = pixels[i];
    const double x = static_cast<double>(i % static_cast<std::size_t>(width)) / width;
    colours.insert((r << 16) | (gr << 8) | b);
    if (r > 100 && r > 2 * gr && r > 2 * b) {
      ++red;
      red_x += x;
    }
    if (b > 100 && 2 * b > 3 * r && 4 * b > 5 * gr) {
      ++blue;
      blue_x += x;
    }
    white += r > 250 && gr > 250 && b > 250;
  }
  EXPECT_GT(red, 300U) << "too few red pixels";
  EXPECT_GT(blue, 100U) << "too few blue pixels";
  EXPECT_GT(colours.size(), 200U) << "hardly any shading";
  EXPECT_GT(white, pixels.size() / 20) << "no white background";
  EXPECT_LT(white, pixels.size() * 9 / 10) << "almost blank";
  if (red > 0) {
    EXPECT_LT(red_x / static_cast<double>(red), 0.45) << "the light spheres of compartment 1 are not on the left";
  }
  if (blue > 0) {
    EXPECT_GT(blue_x / static_cast<double>(blue), 0.55) << "the heavy spheres of compartment 3 are not on the right";
  }
  fs::remove_all(dir);
}

TEST(CellRender, APovrayFailureIsReportedWithItsStatusAndOutput) {
  const fs::path dir = test::fresh_scratch_dir("cell_render_fail");
  const CellGeometry g;
  SnapshotSphere broken;
  broken.radius = 1;
  broken.position = {std::nan(""), 1, 1};  // writes "nan", which POV-Ray cannot parse
  render::RenderOptions options;
  options.width = 40;
  options.height = 20;
  try {
    (void)render::render_cell(g, {broken}, options, dir / "broken.png");
    ADD_FAILURE() << "rendered a scene POV-Ray cannot parse";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("povray failed"), std::string::npos) << message;
    EXPECT_NE(message.find("exit status"), std::string::npos) << message;
    EXPECT_NE(message.find("broken.pov"), std::string::npos) << message;
    EXPECT_NE(message.find("Parse Error"), std::string::npos) << "no tail of povray's output: " << message;
  }
  EXPECT_THROW((void)render::render_cell(g, {}, options, dir / "cell.jpg"), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
