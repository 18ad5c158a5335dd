#pragma once
// What every static boundary of the MD box shares: the categories counted in the event statistics,
// the range of centre positions from which it can be touched, and its solid part as boxes for the
// pictures. A wall type (PlaneWall, PartitionWall) is a struct with
//     ContactRange contact_range(double r) const;
//     double contact_time(const Kinematics& k, double r, double g) const;   // kNever if none
//     BoundaryCategory resolve(Kinematics& k, WallContact& c) const;        // the contact's rule
//     double clearance(const Kinematics& k, double r) const;                // for the checker
//     BoundaryCategory category() const;                                    // its nominal kind
//     double e_w;                                                           // its restitution
//     void append_solid(const SolidBounds& within, std::vector<SolidBox>& out) const;
// and the Container (Container.hpp) lists the wall types once.
#include <array>
#include <cstdint>
#include <vector>

namespace granclock::md {

// What a boundary is, for the event statistics (summary.json "events by kind").
// Partition: the solid face of a partition wall; Rim: a rim of its window slot; WindowEdge: a vertical
// edge of a narrow window.
enum class BoundaryCategory : std::uint8_t { Floor, LateralWall, EndWall, Partition, Rim, WindowEdge, Count };

constexpr const char* to_string(BoundaryCategory c) {
  switch (c) {
    case BoundaryCategory::Floor:
      return "floor";
    case BoundaryCategory::LateralWall:
      return "lateral_wall";
    case BoundaryCategory::EndWall:
      return "end_wall";
    case BoundaryCategory::Partition:
      return "partition";
    case BoundaryCategory::Rim:
      return "rim";
    case BoundaryCategory::WindowEdge:
      return "window_edge";
    case BoundaryCategory::Count:
      break;
  }
  return "?";
}

// Where a boundary can be touched: an axis and the closed range of centre coordinates along it at
// contact (a plane: one coordinate; a partition: the slab |x - x_w| <= r, which on a periodic x
// may reach past either end). The engine files each boundary under the cell layers of that range
// (cells/BoundaryFiling.hpp), so a sphere examines only the boundaries of its own layers.
struct ContactRange {
  int axis;
  double lo, hi;
};

// The solid part of a boundary as axis-aligned boxes [lo, hi], for the pictures: the walls have
// no thickness, so a box is `thickness` thick across the wall (on the side away from the gas for a
// plane) and spans the box's extent along the wall, clipped to the height z_top.
struct SolidBox {
  BoundaryCategory category;
  double wall_position;  // the wall's plane along its normal axis
  std::array<double, 3> lo, hi;
};
struct SolidBounds {
  std::array<double, 3> extent;  // the box: [0, extent] along each axis, z up to z_top
  double z_top;
  double thickness;
};

}  // namespace granclock::md
