#include "render/CellRender.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>

#include "md/MdSystem.hpp"

namespace granclock::render {

namespace fs = std::filesystem;

CellGeometry cell_geometry(const Config& cfg) {
  CellGeometry g;
  static_cast<md::CellShape&>(g) = md::cell_shape(cfg);
  return g;
}

double framed_height(const CellGeometry& geometry, const std::vector<SnapshotSphere>& spheres) {
  if (geometry.z_extent) return *geometry.z_extent;
  const double window_top = geometry.window_h + geometry.window_H;
  double z95 = 0;
  double radius = 0;
  if (!spheres.empty()) {
    std::vector<double> z;
    z.reserve(spheres.size());
    for (const auto& s : spheres) {
      z.push_back(s.position[2]);
      radius = std::max(radius, s.radius);
    }
    const auto k = static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(z.size() - 1));
    std::nth_element(z.begin(), z.begin() + k, z.end());
    z95 = z[static_cast<std::size_t>(k)];
  }
  return std::min(std::max(1.15 * window_top, z95 + 3.0 * radius), 2.0 * window_top);
}

std::vector<WallPane> wall_panes(const CellGeometry& geometry, double z_top) {
  const md::Container walls = md::cell_walls(geometry);
  std::vector<WallPane> panes;
  for (const md::SolidBox& box : walls.solid({{geometry.length(), geometry.Ly, z_top}, z_top, kPaneThickness})) {
    WallPane::Kind kind = WallPane::Kind::Partition;
    switch (box.category) {
      case md::BoundaryCategory::EndWall:
        kind = WallPane::Kind::End;
        break;
      case md::BoundaryCategory::LateralWall:
        if (box.wall_position == 0.0) continue;  // the front wall would hide the gas
        kind = WallPane::Kind::Back;
        break;
      case md::BoundaryCategory::Floor:
        continue;  // drawn as the floor plate
      default:
        break;
    }
    panes.push_back({kind, kind == WallPane::Kind::Back ? 0.0 : box.wall_position, box.lo, box.hi});
  }
  return panes;
}

namespace {

using Vec = std::array<double, 3>;

Vec operator+(const Vec& a, const Vec& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec operator-(const Vec& a, const Vec& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec operator*(double s, const Vec& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
double dot(const Vec& a, const Vec& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec unit(const Vec& a) {
  return (1.0 / std::sqrt(dot(a, a))) * a;
}

std::string pov(const Vec& v) {
  return fmt::format("<{:.7g}, {:.7g}, {:.7g}>", v[0], v[1], v[2]);
}
std::string pov(const Rgb& c) {
  return fmt::format("rgb <{:.4g}, {:.4g}, {:.4g}>", c.r, c.g, c.b);
}

// The view: from the front (-y), a little to the left and above.
constexpr double kAzimuthDeg = -18.0;   // of the camera, from the -y axis towards -x
constexpr double kElevationDeg = 20.0;  // above the horizontal
constexpr double kFieldDeg = 24.0;      // horizontal field of view
constexpr double kFloorThickness = 1.5;

// The camera's frame: screen right, screen up and the view direction (unit vectors).
struct Camera {
  Vec location, right, up, forward;
};

// A camera looking along the fixed view direction that just fits the corners of the framed box
// into the picture, centred on their image. For a corner q (relative to the target) at distance D
// the screen coordinates are (q.R, q.U) / (D - q.d), so D >= |q.R| / tan_h + q.d and likewise for U.
Camera fit_camera(const Vec& lo, const Vec& hi, double aspect) {
  const double deg = std::numbers::pi / 180.0;
  const Vec d = {std::sin(kAzimuthDeg * deg) * std::cos(kElevationDeg * deg),
                 -std::cos(kAzimuthDeg * deg) * std::cos(kElevationDeg * deg), std::sin(kElevationDeg * deg)};
  const Vec right = unit(cross(-1.0 * d, {0, 0, 1}));
  const Vec up = cross(right, -1.0 * d);
  const double margin = 0.95;  // of the picture the box may fill
  const double tan_h = margin * std::tan(0.5 * kFieldDeg * deg);
  const double tan_v = tan_h / aspect;
  std::array<Vec, 8> corners{};
  for (std::size_t c = 0; c < corners.size(); ++c)
    corners[c] = {(c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]};
  Vec target = 0.5 * (lo + hi);
  double distance = 0;
  for (int pass = 0; pass < 6; ++pass) {  // re-centring moves the target a little each time
    distance = 0;
    for (const auto& p : corners) {
      const Vec q = p - target;
      distance =
          std::max(distance, std::max(std::abs(dot(q, right)) / tan_h, std::abs(dot(q, up)) / tan_v) + dot(q, d));
    }
    double sx_lo = 1e300, sx_hi = -1e300, sy_lo = 1e300, sy_hi = -1e300;
    for (const auto& p : corners) {
      const Vec q = p - target;
      const double depth = distance - dot(q, d);
      sx_lo = std::min(sx_lo, dot(q, right) / depth);
      sx_hi = std::max(sx_hi, dot(q, right) / depth);
      sy_lo = std::min(sy_lo, dot(q, up) / depth);
      sy_hi = std::max(sy_hi, dot(q, up) / depth);
    }
    target = target + (0.5 * (sx_lo + sx_hi) * distance) * right + (0.5 * (sy_lo + sy_hi) * distance) * up;
  }
  return {target + distance * d, right, up, -1.0 * d};
}

// Seven-segment stroke digits in the x-z plane at y, facing -y: segments a..g as pairs of corners
// of the digit's box (0 bottom-left, 1 bottom-right, 2 mid-left, 3 mid-right, 4 top-left, 5 top-right).
constexpr std::array<std::array<int, 2>, 7> kSegments{{{4, 5}, {5, 3}, {3, 1}, {0, 1}, {2, 0}, {4, 2}, {2, 3}}};
constexpr std::array<const char*, 10> kDigitSegments{"abcdef", "bc",     "abged", "abgcd",   "fgbc",
                                                     "afgcd",  "afgedc", "abc",   "abcdefg", "abcdfg"};

void append_number(std::string& s, int number, double x_centre, double y, double z_bottom, double height) {
  const std::string digits = std::to_string(number);
  const double w = 0.5 * height;
  const double stroke = 0.09 * height;
  const double pitch = 1.6 * w;
  const double x0 = x_centre - 0.5 * (pitch * static_cast<double>(digits.size() - 1) + w);
  s += fmt::format("union {{  // compartment {}\n", number);
  for (std::size_t i = 0; i < digits.size(); ++i) {
    const int digit = digits[i] - '0';
    // A 1 stands in the middle of its box, not on the right as on a display.
    const double left = x0 + pitch * static_cast<double>(i) - (digit == 1 ? 0.5 * w : 0.0);
    const auto corner = [&](int c) -> Vec {
      const int level = c / 2;  // 0 bottom, 1 middle, 2 top
      return {left + ((c & 1) ? w : 0.0), y, z_bottom + 0.5 * height * static_cast<double>(level)};
    };
    for (const char* seg = kDigitSegments[static_cast<std::size_t>(digit)]; *seg != '\0'; ++seg) {
      const auto& ends = kSegments[static_cast<std::size_t>(*seg - 'a')];
      const Vec a = corner(ends[0]);
      const Vec b = corner(ends[1]);
      s += fmt::format("  cylinder {{ {}, {}, {:.4g} }} sphere {{ {}, {:.4g} }} sphere {{ {}, {:.4g} }}\n", pov(a),
                       pov(b), stroke, pov(a), stroke, pov(b), stroke);
    }
  }
  s += "  texture { T_label } no_shadow\n}\n";
}

void append_edge(std::string& s, const Vec& a, const Vec& b, double radius, const char* texture) {
  s += fmt::format("cylinder {{ {}, {}, {:.4g} texture {{ {} }} no_shadow }}\n", pov(a), pov(b), radius, texture);
}

}  // namespace

std::string cell_scene(const CellGeometry& geometry, const std::vector<SnapshotSphere>& spheres,
                       const RenderOptions& options) {
  const auto& g = geometry;
  const double L = g.length();
  const double z_top = framed_height(g, spheres);
  const double label_height = std::clamp(0.18 * g.Lx, 2.0, 0.6 * z_top);
  const double label_gap = 0.15 * label_height;
  const double label_bottom = -kFloorThickness - label_gap - label_height;
  const double aspect = static_cast<double>(options.width) / static_cast<double>(options.height);
  const double t = kPaneThickness;
  const Camera camera =
      fit_camera({-t, 0, options.labels ? label_bottom : -kFloorThickness}, {L + t, g.Ly + t, z_top}, aspect);
  const double size = std::max({L, g.Ly, z_top});

  std::string s;
  auto out = std::back_inserter(s);
  fmt::format_to(
      out,
      "// granclock cell: K = {} compartments ({}), Lx = {:g}, Ly = {:g}, window z in [{:g}, {:g}], "
      "width {:g}; {} spheres; framed up to z = {:.4g}.\n"
      "// Cell coordinates (x along the compartments, y across, z up), the camera as explicit vectors.\n"
      "// Written by granclock (src/render/CellRender.cpp); render with povray -D +W{} +H{} +A0.3 +I<this>\n",
      g.K, g.cyclic ? "ring" : "line with end walls", g.Lx, g.Ly, g.window_h, g.window_h + g.window_H, g.window_b(),
      spheres.size(), z_top, options.width, options.height);
  s += "#version 3.7;\n";
  s += "global_settings { assumed_gamma 1.0 ambient_light rgb 1 max_trace_level 12 }\n";
  s += "background { rgb 1 }\n";
  // Explicit vectors rather than look_at: a pixel's ray is direction + sx right + sy up, so the
  // picture is the cell seen from the front, never mirrored (look_at would pick the handedness
  // from the right vector's sign, and does so ambiguously for a z-up sky).
  const double focal = 0.5 * aspect / std::tan(0.5 * kFieldDeg * std::numbers::pi / 180.0);
  fmt::format_to(out, "camera {{ perspective location {} right {} up {} direction {} }}\n", pov(camera.location),
                 pov(aspect * camera.right), pov(camera.up), pov(focal * camera.forward));
  // Light: a soft key light from the upper front left (the spheres' shadows on the floor tell their
  // height), a shadowless fill from the camera and some ambient, so no side is black.
  const Vec centre = {0.5 * L, 0.5 * g.Ly, 0.3 * z_top};
  const Vec key = centre + Vec{-0.4 * size, -1.1 * size, 1.6 * size};
  const double spread = 0.12 * size;
  fmt::format_to(out,
                 "light_source {{ {} rgb 0.85 area_light <{:.4g}, 0, 0>, <0, 0, {:.4g}>, 4, 4 adaptive 0 circular "
                 "orient }}\n",
                 pov(key), spread, spread);
  fmt::format_to(out, "light_source {{ {} rgb 0.35 shadowless }}\n", pov(camera.location));
  s += "#declare F_sphere = finish { ambient 0.12 diffuse 0.75 specular 0.35 roughness 0.02 }\n";
  fmt::format_to(out, "#declare T_light = texture {{ pigment {{ {} }} finish {{ F_sphere }} }}\n",
                 pov(options.light_colour));
  fmt::format_to(out, "#declare T_heavy = texture {{ pigment {{ {} }} finish {{ F_sphere }} }}\n",
                 pov(options.heavy_colour));
  s += "#declare T_pane = texture { pigment { rgbt <0.78, 0.80, 0.85, 0.5> } finish { ambient 0.4 diffuse 0.4 } }\n";
  s += "#declare T_floor = texture { pigment { rgb <0.74, 0.75, 0.78> } finish { ambient 0.3 diffuse 0.6 } }\n";
  s += "#declare T_edge = texture { pigment { rgb <0.45, 0.47, 0.52> } finish { ambient 0.5 diffuse 0.3 } }\n";
  s += "#declare T_rim = texture { pigment { rgb <0.15, 0.15, 0.18> } finish { ambient 0.5 diffuse 0.3 } }\n";
  s += "#declare T_label = texture { pigment { rgb <0.2, 0.2, 0.22> } finish { ambient 0.6 diffuse 0.3 } }\n";

  s += "// the floor plate (z = 0)\n";
  fmt::format_to(out, "box {{ {}, {} texture {{ T_floor }} }}\n", pov(Vec{-t, 0, -kFloorThickness}),
                 pov(Vec{L + t, g.Ly, 0}));

  s += "// walls: the solid parts only (the window slot is left open); the front wall y = 0 is not drawn\n";
  for (const auto& p : wall_panes(g, z_top))
    fmt::format_to(out, "box {{ {}, {} texture {{ T_pane }} no_shadow }}\n", pov(p.lo), pov(p.hi));
  // Outlines: the floor's edges, each wall's edges and, darker, the window's rims and edges.
  const double edge = 0.0025 * size;
  append_edge(s, {-t, 0, 0}, {L + t, 0, 0}, edge, "T_edge");
  append_edge(s, {0, g.Ly, 0}, {0, g.Ly, z_top}, edge, "T_edge");
  append_edge(s, {L, g.Ly, 0}, {L, g.Ly, z_top}, edge, "T_edge");
  append_edge(s, {0, g.Ly, z_top}, {L, g.Ly, z_top}, edge, "T_edge");
  for (int k = 0; k <= g.K; ++k) {
    const double x = k * g.Lx;
    append_edge(s, {x, 0, 0}, {x, 0, z_top}, edge, "T_edge");
    append_edge(s, {x, 0, z_top}, {x, g.Ly, z_top}, edge, "T_edge");
  }
  const md::Container walls = md::cell_walls(g);  // kept alive: the loop reads its partitions
  for (const md::PartitionWall& w : walls.partitions()) {
    if (w.z_lo >= z_top) continue;
    const double top = std::min(w.z_hi, z_top);
    for (const double x : w.images(L)) {
      append_edge(s, {x, w.y_lo, w.z_lo}, {x, w.y_hi, w.z_lo}, 2 * edge, "T_rim");
      append_edge(s, {x, w.y_lo, top}, {x, w.y_hi, top}, 2 * edge, "T_rim");
      if (w.narrow) {
        append_edge(s, {x, w.y_lo, w.z_lo}, {x, w.y_lo, top}, 1.5 * edge, "T_rim");
        append_edge(s, {x, w.y_hi, w.z_lo}, {x, w.y_hi, top}, 1.5 * edge, "T_rim");
      }
    }
  }

  if (options.labels) {
    s += "// compartment numbers under the floor's front edge\n";
    for (int k = 1; k <= g.K; ++k) append_number(s, k, (k - 0.5) * g.Lx, -0.5, label_bottom, label_height);
  }

  fmt::format_to(out, "// {} spheres (T_light: species 0, T_heavy: species 1)\n", spheres.size());
  for (const auto& sp : spheres) {
    Vec p = sp.position;
    if (g.cyclic && L > 0) p[0] -= L * std::floor(p[0] / L);  // onto [0, K Lx) of the unrolled ring
    fmt::format_to(out, "sphere {{ {}, {:.7g} texture {{ {} }} }}\n", pov(p), sp.radius,
                   sp.species == 0 ? "T_light" : "T_heavy");
  }
  return s;
}

namespace {

std::optional<fs::path> find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  const std::string_view dirs = path;
  for (std::size_t start = 0; start <= dirs.size();) {
    const auto end = std::min(dirs.find(':', start), dirs.size());
    if (end > start) {
      fs::path candidate = fs::path(dirs.substr(start, end - start)) / program;
      // Absolute, since the child changes directory before exec.
      if (::access(candidate.c_str(), X_OK) == 0) return fs::absolute(candidate);
    }
    start = end + 1;
  }
  return std::nullopt;
}

struct ChildRun {
  int status = 0;      // waitpid status
  std::string output;  // stdout and stderr together
};

// Runs argv[0] (a path) with argv in `dir`, without a shell, and collects its output.
ChildRun run_in_directory(const std::vector<std::string>& argv, const fs::path& dir) {
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string cwd = dir.string();
  std::array<int, 2> fds{};
  if (::pipe2(fds.data(), O_CLOEXEC) != 0) throw std::runtime_error(fmt::format("pipe: {}", std::strerror(errno)));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(fmt::format("fork: {}", std::strerror(errno)));
  }
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    if (::chdir(cwd.c_str()) != 0) {
      constexpr char kMessage[] = "cannot change into the output directory\n";
      (void)!::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
      ::_exit(126);
    }
    ::execv(args[0], args.data());
    constexpr char kMessage[] = "cannot execute povray\n";
    (void)!::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    ::_exit(127);
  }
  ::close(fds[1]);
  ChildRun run;
  std::array<char, 4096> buffer{};
  while (true) {
    const ssize_t n = ::read(fds[0], buffer.data(), buffer.size());
    if (n > 0) {
      run.output.append(buffer.data(), static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(fds[0]);
  while (::waitpid(pid, &run.status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(fmt::format("waitpid: {}", std::strerror(errno)));
  }
  return run;
}

// The last lines of POV-Ray's output (its progress counter rewrites one line with '\r').
std::string tail(std::string text, std::size_t lines) {
  std::replace(text.begin(), text.end(), '\r', '\n');
  std::size_t pos = text.size();
  while (pos > 0 && text[pos - 1] == '\n') --pos;
  text.resize(pos);
  for (std::size_t n = 0; n < lines && pos != std::string::npos && pos > 0; ++n) pos = text.rfind('\n', pos - 1);
  return pos == std::string::npos ? text : text.substr(pos + 1);
}

}  // namespace

RenderedCell render_cell(const CellGeometry& geometry, const std::vector<SnapshotSphere>& spheres,
                         const RenderOptions& options, const fs::path& image) {
  const std::string ext = image.extension().string();
  if (ext != ".png" && ext != ".ppm")
    throw std::runtime_error(fmt::format("render {}: the image must be .png or .ppm", image.string()));
  if (options.width < 1 || options.height < 1)
    throw std::runtime_error(fmt::format("render {}: size {}x{}", image.string(), options.width, options.height));
  const auto povray = find_in_path("povray");
  if (!povray) {
    throw std::runtime_error(
        "povray not found in PATH: it renders the cell pictures; install it with scripts/install-deps "
        "(Debian package povray)");
  }
  const fs::path dir = image.has_parent_path() ? image.parent_path() : fs::path(".");
  fs::create_directories(dir);
  RenderedCell rendered;
  rendered.image = image;
  rendered.scene = dir / image.filename().replace_extension(".pov");
  {
    std::ofstream out(rendered.scene, std::ios::binary | std::ios::trunc);
    out << cell_scene(geometry, spheres, options);
    if (!out.flush()) throw std::runtime_error(fmt::format("render: cannot write {}", rendered.scene.string()));
  }
  fs::remove(image);  // so that an image found afterwards is this run's

  std::vector<std::string> argv{povray->string(),
                                "+I" + rendered.scene.filename().string(),
                                "+O" + image.filename().string(),
                                ext == ".png" ? "+FN" : "+FP",
                                fmt::format("+W{}", options.width),
                                fmt::format("+H{}", options.height),
                                "+A0.3",
                                "-D",    // no display window
                                "-P",    // no pause at the end
                                "-V",    // no progress counter
                                "-GS",   // no statistics (-GA would silence the parse errors as well)
                                "-GR"};  // no render-options listing
  if (options.threads > 0) argv.push_back(fmt::format("+WT{}", options.threads));
  const auto start = std::chrono::steady_clock::now();
  const ChildRun run = run_in_directory(argv, dir);
  rendered.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool exited_ok = WIFEXITED(run.status) && WEXITSTATUS(run.status) == 0;
  if (!exited_ok || !fs::exists(image) || fs::file_size(image) == 0) {
    const std::string how = WIFEXITED(run.status)     ? fmt::format("exit status {}", WEXITSTATUS(run.status))
                            : WIFSIGNALED(run.status) ? fmt::format("killed by signal {}", WTERMSIG(run.status))
                                                      : fmt::format("wait status {}", run.status);
    throw std::runtime_error(fmt::format("povray {} rendering {} ({}); the end of its output:\n{}",
                                         exited_ok ? "wrote no image" : "failed", rendered.scene.string(), how,
                                         tail(run.output, 15)));
  }
  return rendered;
}

}  // namespace granclock::render
