#pragma once
// A self-contained 3-D viewer of an MD run (granclock view): one HTML page holding three.js r111
// (Debian's libjs-three, read from its files when the page is written), the run's snapshots as
// quantised positions, the cell's walls and windows, and the counts of counts.csv. The page works
// offline and fetches nothing: spheres as two instanced meshes (light red, heavy blue, as the
// paper's Fig. 2), translucent partitions with their window slots cut out, the floor, orbit / zoom /
// pan, play / pause / time slider / speed, and a counts plot with a cursor at the shown frame.
//
// Packing: every frame's positions as uint16 per axis, x -> round((x - lo) / (hi - lo) 65535) with
// [lo, hi] the range the spheres take over all kept frames on that axis (so the error is at most
// (hi - lo) / 131070), frame after frame, sphere after sphere (in id order), little-endian, in one
// base64 blob; the species once. 1600 spheres x 400 frames are 3.8 MB of positions (5.1 MB base64).
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "render/CellRender.hpp"
#include "render/XyzSnapshot.hpp"

namespace granclock::render {

struct ViewerOptions {
  int max_frames = 400;  // more snapshots than this: this many, evenly spaced, first and last included
  int every = 1;         // keep every `every`-th snapshot first (1: all)
};

// What the page holds, for the caller to print (and the page states in its footer).
struct ViewerPageInfo {
  std::filesystem::path page;
  int snapshots = 0;             // found in RUN_DIR/snapshots
  int frames = 0;                // in the page
  int spheres = 0;               // per frame
  std::size_t data_bytes = 0;    // packed positions (frames x spheres x 3 x 2 bytes)
  std::size_t base64_bytes = 0;  // the same as base64 in the page
  std::size_t page_bytes = 0;    // the whole page, three.js included
  std::string packing;           // one sentence: how the positions are packed
};

// Reads RUN_DIR's config.toml (must be an MD cell), snapshots/snapshot_<k>.xyz and counts.csv (if
// there; else the plot shows the snapshots' own counts) and writes the page to `out`. Bad input
// throws ConfigError (exit 2) naming what is wrong: RUN_DIR or config.toml missing, a config that is
// not a cell, no snapshots (set md.snapshot_every), a malformed snapshot (its file and line),
// snapshots of different sphere sets. A missing three.js file throws std::runtime_error naming it.
ViewerPageInfo write_viewer_page(const std::filesystem::path& run_dir, const std::filesystem::path& out,
                                 const ViewerOptions& options = {});

// ---- the parts, exposed for the tests ----

// RUN_DIR/snapshots/snapshot_<k>.xyz ordered by k; ConfigError when there are none.
[[nodiscard]] std::vector<std::filesystem::path> list_snapshots(const std::filesystem::path& run_dir);

// Indices into `available` frames that the page keeps: every `every`-th, then at most max_frames of
// those, evenly spaced with the first and the last of them included.
[[nodiscard]] std::vector<std::size_t> pick_frames(std::size_t available, const ViewerOptions& options);

struct PackedFrames {
  int frames = 0, spheres = 0;
  std::array<double, 3> lo{}, hi{};  // per axis: q = 0 is lo, q = 65535 is hi
  std::vector<std::uint16_t> q;      // [frame][sphere][axis]
  [[nodiscard]] std::array<double, 3> position(int frame, int sphere) const;
};
// All snapshots must hold the same spheres (count and species, in id order): ConfigError otherwise.
[[nodiscard]] PackedFrames pack_positions(const std::vector<XyzSnapshot>& frames);
// The little-endian bytes of q.
[[nodiscard]] std::vector<std::uint8_t> packed_bytes(const PackedFrames& packed);
[[nodiscard]] std::string base64_encode(const std::vector<std::uint8_t>& bytes);

// The paths of three.min.js and OrbitControls.js found at configure time (libjs-three).
[[nodiscard]] std::array<std::filesystem::path, 2> three_js_files();

}  // namespace granclock::render
