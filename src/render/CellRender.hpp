#pragma once
// 3-D pictures of the compartment cell (paper Fig. 2 style) with POV-Ray 3.7: the K compartments
// side by side, seen from the front and slightly above, the partition walls as light, translucent
// panes with their window slot open, the floor plate, the spheres (light red, heavy blue) and the
// compartment numbers 1..K under the floor's front edge.
//
// The scene is written in the simulation's own right-handed coordinates (x along the compartments,
// y across, z up; MODEL.md §2), with the camera given by explicit vectors. The front side wall
// (y = 0) is not drawn, since it would hide the gas; the back one (y = Ly) is a faint pane. On a
// ring the wall at x = 0 (the same plane as x = K Lx) is drawn at both ends of the unrolled row.
// Numbers are drawn as stroke digits built from cylinders: Debian's povray package ships no fonts
// (they are in povray-includes), so a text object would tie the picture to another package.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/Config.hpp"
#include "md/geometry/CellWalls.hpp"
#include "render/XyzSnapshot.hpp"

namespace granclock::render {

// The cell's shape (the walls the engine builds from it, md::cell_walls) and the framed height.
struct CellGeometry : md::CellShape {
  std::optional<double> z_extent;  // top of the framed region; unset: framed_height(spheres)
};

[[nodiscard]] CellGeometry cell_geometry(const Config& cfg);

struct Rgb {
  double r = 0, g = 0, b = 0;
};

struct RenderOptions {
  int width = 1200;  // pixels
  int height = 600;
  Rgb light_colour{0.80, 0.08, 0.06};  // species 0
  Rgb heavy_colour{0.08, 0.22, 0.80};  // species 1
  bool labels = true;                  // compartment numbers 1..K
  int threads = 0;                     // POV-Ray render threads; 0: its default (one per core)
};

// The height up to which the picture frames the cell: geometry.z_extent if set, otherwise
//   max(1.15 (h + H), z95 + 3 r), at most 2 (h + H),
// with z95 the 95th percentile of the spheres' z and r their largest radius: the windows with some
// wall above them, and the bulk of the gas. The cap keeps a few very high flyers (or a hot, dilute
// gas) from shrinking the cell to a strip; spheres above the frame are still in the scene but fall
// outside the picture.
[[nodiscard]] double framed_height(const CellGeometry& geometry, const std::vector<SnapshotSphere>& spheres);

// The solid part of a wall as an axis-aligned box [lo, hi] in cell coordinates (x, y, z), from the
// walls of md::cell_walls (Container::solid). A partition is split around its window slot: below
// it, above it (up to the framed height) and, for a narrow window, beside it, so the slot is an
// opening in the picture. The floor is drawn as a plate and the front wall (y = 0) not at all.
struct WallPane {
  enum class Kind { Partition, End, Back };
  Kind kind = Kind::Partition;
  double wall_x = 0;  // the wall's plane (Back: unused)
  std::array<double, 3> lo{}, hi{};
};
inline constexpr double kPaneThickness = 0.25;  // the walls have none; a pane needs some to be seen edge-on
[[nodiscard]] std::vector<WallPane> wall_panes(const CellGeometry& geometry, double z_top);

// The POV-Ray 3.7 scene (a pure function). Every sphere is one line
//   sphere { <x, y, z>, r texture { T_light } }   (T_heavy for species 1)
// and every pane one line  box { <lo>, <hi> texture { T_pane } }  in cell coordinates.
[[nodiscard]] std::string cell_scene(const CellGeometry& geometry, const std::vector<SnapshotSphere>& spheres,
                                     const RenderOptions& options);

struct RenderedCell {
  std::filesystem::path scene;  // the .pov written next to the image
  std::filesystem::path image;
  double seconds = 0;  // wall time of the povray run
};

// Writes the scene as <image stem>.pov next to `image` (creating its directory) and runs povray
// (looked up in PATH at run time) in that directory with relative file names, as POV-Ray's default
// I/O restrictions allow writing only below the current directory. The format follows the
// extension: .png (PNG) or .ppm (binary PPM). Throws std::runtime_error when povray is missing
// (naming scripts/install-deps), fails (its exit status and the tail of its output) or writes no image.
RenderedCell render_cell(const CellGeometry& geometry, const std::vector<SnapshotSphere>& spheres,
                         const RenderOptions& options, const std::filesystem::path& image);

}  // namespace granclock::render
