#pragma once
// An axis-aligned plane that spheres meet from one side: the floor, a lateral wall, an end wall.
// (Partitions with windows are PartitionWall.)
#include <array>
#include <cstdint>
#include <vector>

#include "md/Kinematics.hpp"
#include "md/geometry/Boundary.hpp"
#include "md/rules/WallRules.hpp"

namespace granclock::md {

struct PlaneWall {
  int axis = 2;         // 0 = x, 1 = y, 2 = z
  double position = 0;  // the plane is {q_axis = position}
  int side = +1;        // +1: spheres live at q > position; -1: at q < position
  BoundaryCategory kind = BoundaryCategory::Floor;
  bool sawtooth = false;  // a driven saw-tooth plate (else a fixed inelastic wall)
  double e_w = 1.0;
  double plate_speed = 0.0;

  [[nodiscard]] BoundaryCategory category() const { return kind; }
  [[nodiscard]] ContactRange contact_range(double r) const {
    const double q = position + static_cast<double>(side) * r;
    return {axis, q, q};
  }
  // Signed clearance of a sphere (negative: overlapping or gone through). For the checker.
  [[nodiscard]] double clearance(const Kinematics& k, double r) const {
    const double q = axis == 0 ? k.x : axis == 1 ? k.y : k.z;
    return static_cast<double>(side) * (q - position) - r;
  }
  // The plane across the whole box (z up to within.z_top), thickened away from the gas.
  void append_solid(const SolidBounds& within, std::vector<SolidBox>& out) const {
    std::array<double, 3> lo{0.0, 0.0, 0.0};
    std::array<double, 3> hi = within.extent;
    hi[2] = within.z_top;
    const auto a = static_cast<std::size_t>(axis);
    lo[a] = side > 0 ? position - within.thickness : position;
    hi[a] = side > 0 ? position : position + within.thickness;
    out.push_back({kind, position, lo, hi});
  }

  // Time from k.t until the sphere (radius r) touches the plane; kNever if it does not. A sphere
  // whose centre is on the other side of the plane never sees it.
  [[nodiscard]] double contact_time(const Kinematics& k, double r, double g) const {
    const double q = axis == 0 ? k.x : axis == 1 ? k.y : k.z;
    const double u = axis == 0 ? k.vx : axis == 1 ? k.vy : k.vz;
    const auto s = static_cast<double>(side);
    if (s * (q - position) < 0.0) return kNever;
    const double accel = axis == 2 ? -g : 0.0;
    return gap_closing_time(s * (q - position) - r, s * u, s * accel);
  }

  // The wall rule at contact, for the Container: what was touched, for the statistics.
  BoundaryCategory resolve(Kinematics& k, WallContact& c) const {
    collide(k, c);
    return kind;
  }
  // Applies the wall rule to a sphere at contact (WallContact: the TC model, and the lift off a
  // floor that gravity presses it onto). Returns the change of its normal velocity.
  double collide(Kinematics& k) const {
    WallContact plain;
    return collide(k, plain);
  }
  double collide(Kinematics& k, WallContact& c) const {
    double& v = axis == 0 ? k.vx : axis == 1 ? k.vy : k.vz;
    const double q = axis == 0 ? k.x : axis == 1 ? k.y : k.z;
    const auto s = static_cast<double>(side);
    const double u = s * v;
    const double e = c.elastic ? 1.0 : e_w;
    // Already leaving (a contact found by round-off): the rule is not applied.
    double u_out = u;
    if (u < 0.0) u_out = sawtooth ? SawtoothFloor{e, plate_speed}.rebound(u) : InelasticWall{e}.rebound(u);
    u_out = c.lift(u_out, axis == 2 ? -s * c.g : 0.0, c.radius - s * (q - position));
    v = s * u_out;
    return u_out - u;
  }
};

}  // namespace granclock::md
