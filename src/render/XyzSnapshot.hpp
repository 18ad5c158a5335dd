#pragma once
// Reads one MD snapshot (snapshots/snapshot_<k>.xyz, written by write_md_snapshot): extended XYZ
// as declared in io/OutputLayout.hpp. The columns are found from the frame's Properties string, so
// their order does not matter; every property of layout::kSnapshotColumns must be there with its
// type and width (others are skipped). Reals are read with std::from_chars: exact for %.17g.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace granclock::render {

struct SnapshotSphere {
  int species = 0;                   // 0 light ("Li"), 1 heavy ("Pb"): layout::kSpeciesLabels
  std::array<double, 3> position{};  // x, y, z
  std::array<double, 3> velocity{};  // vx, vy, vz
  double radius = 0;
  double mass = 0;
  std::int64_t id = 0;  // index in the initial state
};

struct XyzSnapshot {
  double time = 0;
  std::array<double, 3> box{};          // the Lattice diagonal: K Lx, Ly and the grid height
  std::array<bool, 3> pbc{};            // periodic axes
  std::vector<SnapshotSphere> spheres;  // in file order (by id)
};

// Throws std::runtime_error "snapshot FILE, line N: what is wrong" (N 1-based) on a malformed
// file: missing or short lines, a non-numeric field, a count that does not match the sphere lines,
// an unknown species label, a Properties string without a column of the layout.
[[nodiscard]] XyzSnapshot read_xyz_snapshot(const std::filesystem::path& file);
// The same from text in memory; `source` names it in error messages.
[[nodiscard]] XyzSnapshot parse_xyz_snapshot(std::string_view text, const std::string& source);

}  // namespace granclock::render
