#include "md/geometry/CellWalls.hpp"

namespace granclock::md {

Container cell_walls(const CellShape& shape, const WallMaterial& material) {
  const double X = shape.length();
  const double Y = shape.Ly;
  const double ew = material.e_w;
  Container c;
  c.add(PlaneWall{2, 0.0, +1, BoundaryCategory::Floor, material.sawtooth_floor, ew, material.plate_speed});
  c.add(PlaneWall{1, 0.0, +1, BoundaryCategory::LateralWall, false, ew, 0.0});
  c.add(PlaneWall{1, Y, -1, BoundaryCategory::LateralWall, false, ew, 0.0});
  if (!shape.cyclic) {
    c.add(PlaneWall{0, 0.0, +1, BoundaryCategory::EndWall, false, ew, 0.0});
    c.add(PlaneWall{0, X, -1, BoundaryCategory::EndWall, false, ew, 0.0});
  }
  const double width = shape.window_b();
  for (int k = shape.cyclic ? 0 : 1; k < shape.K; ++k) {
    PartitionWall w;
    w.x_w = k * shape.compartment_length();
    w.period = shape.cyclic ? X : 0.0;
    w.z_lo = shape.window_h;
    w.z_hi = shape.window_h + shape.window_H;
    w.narrow = width < Y;
    w.y_lo = w.narrow ? 0.5 * (Y - width) : 0.0;
    w.y_hi = w.narrow ? 0.5 * (Y + width) : Y;
    w.e_w = ew;
    c.add(w);
  }
  return c;
}

}  // namespace granclock::md
