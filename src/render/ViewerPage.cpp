#include "render/ViewerPage.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/ConfigKeys.hpp"
#include "core/HtmlEscape.hpp"
#include "io/ConfigFile.hpp"
#include "io/CountsCsv.hpp"
#include "io/OutputLayout.hpp"
#include "render/ViewerTemplate.hpp"

namespace granclock::render {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kQuantMax = 65535.0;
// counts.csv rows beyond this are thinned for the plot (a 2-D canvas draws a few thousand easily).
constexpr std::size_t kMaxPlotRows = 20000;

std::string read_text(const fs::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read {} {}", what, file.string()));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The run's configuration, which must describe a compartment cell (the viewer draws its walls).
Config load_cell_config(const fs::path& run_dir) {
  if (!fs::is_directory(run_dir)) throw ConfigError(fmt::format("run directory {} does not exist", run_dir.string()));
  const fs::path file = run_dir / layout::kConfig.name;
  if (!fs::exists(file))
    throw ConfigError(fmt::format("{} has no {}: not a run directory", run_dir.string(), layout::kConfig.name));
  ConfigSource src;
  src.file = file;
  src.ignored_sections = {"sweep"};
  Config cfg = load_config(src);
  if (cfg.md.geometry != MdGeometry::Cell) {
    throw ConfigError(
        fmt::format("{}: md.geometry is \"periodic\", not a compartment cell; the viewer shows cells", file.string()));
  }
  return cfg;
}

// The sample number k of "snapshot_<k>.xyz", or -1 for another name.
long long snapshot_number(const std::string& name) {
  constexpr std::string_view prefix = "snapshot_", suffix = ".xyz";
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix)) return -1;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size() - suffix.size();
  long long k = -1;
  const auto [end, ec] = std::from_chars(first, last, k);
  return ec == std::errc() && end == last ? k : -1;
}

XyzSnapshot read_snapshot_as_input(const fs::path& file) {
  try {
    return read_xyz_snapshot(file);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::runtime_error& e) {  // a damaged snapshot is a bad input, not a failed run
    throw ConfigError(e.what());
  }
}

// Light and heavy spheres per compartment (1-based in the page's text), from the exact positions.
json frame_counts(const XyzSnapshot& s, const CellGeometry& g) {
  std::vector<int> c(2 * static_cast<std::size_t>(g.K), 0);  // Nl_1..Nl_K, Nh_1..Nh_K
  for (const auto& sp : s.spheres) {
    const int k = std::clamp(static_cast<int>(std::floor(sp.position[0] / g.Lx)), 0, g.K - 1);
    ++c[static_cast<std::size_t>(sp.species) * static_cast<std::size_t>(g.K) + static_cast<std::size_t>(k)];
  }
  return c;
}

// The plot's series: counts.csv if the run has one (every sample), else the kept frames' counts.
json plot_series(const fs::path& run_dir, const std::vector<XyzSnapshot>& frames, const CellGeometry& g) {
  json series{{"t", json::array()}, {"Nl", json::array()}, {"Nh", json::array()}};
  const fs::path file = run_dir / layout::kCounts.name;
  if (!fs::exists(file)) {
    series["source"] = "the snapshots (the run has no counts.csv)";
    for (const auto& f : frames) {
      const auto c = frame_counts(f, g).get<std::vector<int>>();
      series["t"].push_back(f.time);
      series["Nl"].push_back(std::vector<int>(c.begin(), c.begin() + g.K));
      series["Nh"].push_back(std::vector<int>(c.begin() + g.K, c.end()));
    }
    return series;
  }
  const CountSeries counts = read_counts_csv(file, g.K);
  const std::size_t stride = counts.size() / kMaxPlotRows + 1;
  series["source"] = stride == 1 ? std::string("counts.csv") : fmt::format("counts.csv (every {}th row)", stride);
  for (std::size_t i = 0; i < counts.size(); i += stride) {
    series["t"].push_back(counts.t[i]);
    series["Nl"].push_back(counts.Nl[i]);
    series["Nh"].push_back(counts.Nh[i]);
  }
  return series;
}

// The walls as boxes [lo, hi] (CellRender's panes, so the page and the POV-Ray pictures agree).
json wall_boxes(const CellGeometry& g, double z_top) {
  json panes = json::array();
  for (const auto& p : wall_panes(g, z_top)) {
    const char* kind = p.kind == WallPane::Kind::Back ? "back" : p.kind == WallPane::Kind::End ? "end" : "partition";
    panes.push_back({{"lo", p.lo}, {"hi", p.hi}, {"kind", kind}});
  }
  return panes;
}

double top_of_frames(const CellGeometry& g, const std::vector<XyzSnapshot>& frames) {
  double z_top = 0;
  for (const auto& f : frames) z_top = std::max(z_top, framed_height(g, f.spheres));
  return z_top;
}

std::string packing_text(const PackedFrames& p) {
  return fmt::format(
      "positions as uint16 per axis over the spheres' range (x {:.4g}..{:.4g}, y {:.4g}..{:.4g}, z {:.4g}..{:.4g}; "
      "error at most range/131070), little-endian, frame after frame, in one base64 blob; species once",
      p.lo[0], p.hi[0], p.lo[1], p.hi[1], p.lo[2], p.hi[2]);
}

json page_meta(const fs::path& run_dir, const Config& cfg, const std::vector<XyzSnapshot>& frames,
               const PackedFrames& packed, const ViewerPageInfo& info) {
  const CellGeometry g = cell_geometry(cfg);
  json m;
  m["title"] = fs::absolute(run_dir).lexically_normal().filename().string();
  m["cell"] = {{"K", g.K},
               {"cyclic", g.cyclic},
               {"Lx", g.Lx},
               {"Ly", g.Ly},
               {"window_h", g.window_h},
               {"window_H", g.window_H},
               {"window_b", g.window_b()}};
  const double z_top = top_of_frames(g, frames);
  m["zTop"] = z_top;
  m["panes"] = wall_boxes(g, z_top);
  m["radius"] = frames.front().spheres.empty() ? 1.0 : frames.front().spheres.front().radius;
  m["frames"] = packed.frames;
  m["spheres"] = packed.spheres;
  m["lo"] = packed.lo;
  m["hi"] = packed.hi;
  m["times"] = json::array();
  m["frameCounts"] = json::array();
  for (const auto& f : frames) {
    m["times"].push_back(f.time);
    m["frameCounts"].push_back(frame_counts(f, g));
  }
  std::vector<int> species;
  species.reserve(frames.front().spheres.size());
  for (const auto& s : frames.front().spheres) species.push_back(s.species);
  m["species"] = species;
  m["series"] = plot_series(run_dir, frames, g);
  m["info"] = fmt::format("{} frames (of {} snapshots), {} spheres: {} bytes of positions ({} as base64). {}.",
                          info.frames, info.snapshots, info.spheres, info.data_bytes, info.base64_bytes, info.packing);
  return m;
}

// JSON inside <script>: "</" would end the element early, "<\/" is the same JSON string.
std::string script_safe(std::string text) {
  for (std::size_t i = 0; (i = text.find("</", i)) != std::string::npos; i += 3) text.replace(i, 2, "<\\/");
  return text;
}

// The template with every @@NAME@@ replaced once; the inserted text is not scanned again.
std::string fill_template(std::string_view tpl, const std::map<std::string, std::string, std::less<>>& values) {
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t a = tpl.find("@@", pos);
    if (a == std::string_view::npos) break;
    const std::size_t b = tpl.find("@@", a + 2);
    if (b == std::string_view::npos) break;
    const auto it = values.find(tpl.substr(a + 2, b - a - 2));
    if (it == values.end()) {  // not a placeholder: keep the text
      out.append(tpl.substr(pos, a + 2 - pos));
      pos = a + 2;
      continue;
    }
    out.append(tpl.substr(pos, a - pos)).append(it->second);
    pos = b + 2;
  }
  out.append(tpl.substr(pos));
  return out;
}

}  // namespace

std::vector<fs::path> list_snapshots(const fs::path& run_dir) {
  const fs::path dir = run_dir / layout::kSnapshots.name;
  std::vector<std::pair<long long, fs::path>> found;
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir))
      if (const long long k = snapshot_number(e.path().filename().string()); k >= 0) found.emplace_back(k, e.path());
  }
  if (found.empty()) {
    throw ConfigError(
        fmt::format("{} holds no snapshots ({}/snapshot_<k>.xyz): run granclock md with "
                    "--set md.snapshot_every=N (a snapshot every N samples)",
                    run_dir.string(), layout::kSnapshots.name));
  }
  std::sort(found.begin(), found.end());
  std::vector<fs::path> files;
  files.reserve(found.size());
  for (auto& f : found) files.push_back(std::move(f.second));
  return files;
}

std::vector<std::size_t> pick_frames(std::size_t available, const ViewerOptions& options) {
  const std::size_t every = static_cast<std::size_t>(std::max(1, options.every));
  std::vector<std::size_t> strided;
  for (std::size_t i = 0; i < available; i += every) strided.push_back(i);
  const std::size_t m = static_cast<std::size_t>(std::max(1, options.max_frames));
  if (strided.size() <= m) return strided;
  if (m == 1) return {strided.front()};
  // m evenly spaced of n: round(i (n - 1) / (m - 1)), distinct since m <= n, first and last included.
  std::vector<std::size_t> picked;
  picked.reserve(m);
  const auto n1 = static_cast<double>(strided.size() - 1);
  for (std::size_t i = 0; i < m; ++i)
    picked.push_back(strided[static_cast<std::size_t>(std::lround(static_cast<double>(i) * n1 / double(m - 1)))]);
  return picked;
}

std::array<double, 3> PackedFrames::position(int frame, int sphere) const {
  std::array<double, 3> p{};
  const std::size_t o =
      (static_cast<std::size_t>(frame) * static_cast<std::size_t>(spheres) + static_cast<std::size_t>(sphere)) * 3;
  for (std::size_t a = 0; a < 3; ++a) p[a] = lo[a] + q[o + a] * ((hi[a] - lo[a]) / kQuantMax);
  return p;
}

PackedFrames pack_positions(const std::vector<XyzSnapshot>& frames) {
  PackedFrames p;
  if (frames.empty()) return p;
  const auto& first = frames.front().spheres;
  p.frames = static_cast<int>(frames.size());
  p.spheres = static_cast<int>(first.size());
  p.lo = {INFINITY, INFINITY, INFINITY};
  p.hi = {-INFINITY, -INFINITY, -INFINITY};
  for (const auto& f : frames) {
    if (f.spheres.size() != first.size()) {
      throw ConfigError(fmt::format("snapshot at t = {} holds {} spheres, the first one {}: not one run's snapshots",
                                    f.time, f.spheres.size(), first.size()));
    }
    for (std::size_t i = 0; i < first.size(); ++i) {
      if (f.spheres[i].species != first[i].species)
        throw ConfigError(fmt::format("sphere {} changes species at t = {}: not one run's snapshots", i, f.time));
      for (std::size_t a = 0; a < 3; ++a) {
        p.lo[a] = std::min(p.lo[a], f.spheres[i].position[a]);
        p.hi[a] = std::max(p.hi[a], f.spheres[i].position[a]);
      }
    }
  }
  for (std::size_t a = 0; a < 3; ++a)
    if (!(p.hi[a] > p.lo[a])) p.hi[a] = p.lo[a] + 1.0;  // one value on this axis (or no spheres)
  p.q.reserve(frames.size() * first.size() * 3);
  for (const auto& f : frames) {
    for (const auto& s : f.spheres) {
      for (std::size_t a = 0; a < 3; ++a)
        p.q.push_back(
            static_cast<std::uint16_t>(std::lround((s.position[a] - p.lo[a]) / (p.hi[a] - p.lo[a]) * kQuantMax)));
    }
  }
  return p;
}

std::vector<std::uint8_t> packed_bytes(const PackedFrames& packed) {
  std::vector<std::uint8_t> b;
  b.reserve(2 * packed.q.size());
  for (const std::uint16_t v : packed.q) {  // little-endian whatever the host, as the page reads it
    b.push_back(static_cast<std::uint8_t>(v & 0xffu));
    b.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  return b;
}

std::string base64_encode(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = std::uint32_t(bytes[i]) << 16;
    if (n > 1) v |= std::uint32_t(bytes[i + 1]) << 8;
    if (n > 2) v |= std::uint32_t(bytes[i + 2]);
    for (std::size_t c = 0; c < 4; ++c) out.push_back(c <= n ? kAlphabet[(v >> (18 - 6 * c)) & 63u] : '=');
  }
  return out;
}

std::array<fs::path, 2> three_js_files() {
  return {fs::path(GRANCLOCK_THREE_JS), fs::path(GRANCLOCK_ORBIT_CONTROLS_JS)};
}

ViewerPageInfo write_viewer_page(const fs::path& run_dir, const fs::path& out, const ViewerOptions& options) {
  const Config cfg = load_cell_config(run_dir);
  const auto files = list_snapshots(run_dir);
  std::vector<XyzSnapshot> frames;
  for (const std::size_t i : pick_frames(files.size(), options)) frames.push_back(read_snapshot_as_input(files[i]));
  const PackedFrames packed = pack_positions(frames);
  const auto bytes = packed_bytes(packed);
  std::string blob = base64_encode(bytes);

  ViewerPageInfo info;
  info.page = out;
  info.snapshots = static_cast<int>(files.size());
  info.frames = packed.frames;
  info.spheres = packed.spheres;
  info.data_bytes = bytes.size();
  info.base64_bytes = blob.size();
  info.packing = packing_text(packed);

  const auto js = three_js_files();
  const std::string three = read_text(js[0], "three.js (Debian package libjs-three, scripts/install-deps):");
  const std::string orbit =
      read_text(js[1], "three.js OrbitControls (Debian package libjs-three, scripts/install-deps):");
  const json meta = page_meta(run_dir, cfg, frames, packed, info);
  const std::string page = fill_template(viewer_template(), {{"TITLE", html_escape(meta["title"].get<std::string>())},
                                                             {"THREE_JS", three},
                                                             {"ORBIT_CONTROLS_JS", orbit},
                                                             {"META_JSON", script_safe(meta.dump())},
                                                             {"POSITIONS_B64", std::move(blob)}});
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  std::ofstream f(out, std::ios::binary);
  f << page;
  if (!f.flush()) throw std::runtime_error(fmt::format("cannot write {}", out.string()));
  info.page_bytes = page.size();
  return info;
}

}  // namespace granclock::render
