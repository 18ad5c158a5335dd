#pragma once
// The walls of the compartment cell, declared once: the engine's Container (make_setup) and the
// pictures (render::wall_panes, the viewer) are both built here, so a wall drawn is a wall the
// spheres meet.
//
// Cell: floor at z = 0 (saw-tooth or fixed), lateral walls at y = 0 and y = Ly, on a line end walls
// at x = 0 and x = K Lx, and a PartitionWall with its window slot at every compartment boundary:
// on a ring at every k Lx (the one at x = 0 is also the one at x = K Lx), on a line between
// neighbours only. The window: window_h < z < window_h + window_H across the whole wall, or a
// centred slot window_width wide.
#include "md/geometry/Container.hpp"

namespace granclock::md {

struct CellShape {
  int K = 3;
  bool cyclic = true;
  double Lx = 60.0;           // compartment length along x
  double Ly = 60.0;           // width along y
  double window_h = 65.0;     // lower edge of the window slot
  double window_H = 6.0;      // height of the slot
  double window_width = 0.0;  // 0: the full wall width Ly; else a centred window of this width

  [[nodiscard]] double window_b() const { return window_width > 0.0 ? window_width : Ly; }
  [[nodiscard]] double length() const { return K * Lx; }
  [[nodiscard]] double compartment_length() const { return length() / K; }  // Lx, as the engine rounds it
};

struct WallMaterial {
  double e_w = 1.0;             // restitution of every wall
  bool sawtooth_floor = false;  // a driven saw-tooth plate (else a fixed inelastic floor)
  double plate_speed = 0.0;
};

[[nodiscard]] Container cell_walls(const CellShape& shape, const WallMaterial& material = {});

}  // namespace granclock::md
