#pragma once
// A partition wall between two compartments: the plane x = x_w, of zero thickness, with a window
// (an open rectangle z_lo < z < z_hi, y_lo < y < y_hi of the plane). The solid part S is the plane
// minus the open window; a sphere of radius r touches the wall when its centre comes within r of S.
//
// Where the nearest point of S can lie: if the centre's projection onto the plane is in S, it is
// the projection (a *face* contact, |x - x_w| = r, linear in time). Otherwise the projection is
// inside the window and the nearest point lies on the window's boundary; every line through a side
// of the window (the two *rims*, along y at z = z_lo and z = z_hi; for a narrow window the two
// vertical *edges* at y = y_lo and y = y_hi) lies entirely in S, and the foot of the perpendicular
// from such a centre onto each line lies on the window's side itself, so
//     dist(c, S) = min(|x - x_w| if the projection is in S, distances to the four lines).
// A corner of the window is therefore never the only nearest point (the solid takes 270 degrees
// around it): touching a corner is touching a rim and an edge at once, and needs no equation of its
// own. The tests check this against a brute-force distance to S, corners included.
//
// Contact times: a face is a linear equation, an edge (a line along z) a quadratic (x and y move
// uniformly), a rim (a line along y) the quartic (x - x_w)^2 + (z - z_rim)^2 = r^2 under gravity.
// Its earliest root is isolated by splitting the flight into pieces on which the quartic is
// monotone (between the roots of its derivatives, found by bisection of the monotone derivative
// on each piece), restricted first to the times at which |x - x_w| <= r and |z - z_rim| <= r, and
// the first decreasing piece on which it reaches 0 is bisected to the last bit. Every function is
// evaluated from the geometry (no expanded coefficients), so nothing cancels near contact.
#include <cstdint>
#include <vector>

#include "md/Kinematics.hpp"
#include "md/geometry/Boundary.hpp"
#include "md/rules/WallRules.hpp"

namespace granclock::md {

// Which part of a partition wall a sphere touches.
enum class WallFeature : std::uint8_t { Face, Rim, Edge };

struct PartitionWall {
  double x_w = 0.0;
  double period = 0.0;            // > 0: x is periodic with this length (the wall at x = 0 of a ring)
  double z_lo = 0.0, z_hi = 0.0;  // the window: z_lo < z < z_hi ...
  double y_lo = 0.0, y_hi = 0.0;  // ... and y_lo < y < y_hi
  bool narrow = false;            // the window is narrower than the wall: vertical edges count
  double e_w = 1.0;

  // Signed x distance of a centre from the wall (minimum image on a periodic x).
  [[nodiscard]] double offset(double x) const {
    double d = x - x_w;
    if (period > 0.0) {
      if (d > 0.5 * period) {
        d -= period;
      } else if (d < -0.5 * period) {
        d += period;
      }
    }
    return d;
  }
  // Whether the point (x_w, y, z) of the plane belongs to the solid part (closed set).
  [[nodiscard]] bool solid_at(double y, double z) const { return !(z > z_lo && z < z_hi && y > y_lo && y < y_hi); }

  // The solid face; a contact with a rim or an edge is told apart by resolve().
  [[nodiscard]] BoundaryCategory category() const { return BoundaryCategory::Partition; }
  // The slab |x - x_w| <= r (on a periodic x it may reach past either end).
  [[nodiscard]] ContactRange contact_range(double r) const { return {0, x_w - r, x_w + r}; }
  // The wall's x positions within [0, x_extent]: x_w and, on a ring, its image x_w + period (the
  // wall at x = 0 is also the one at x = K Lx).
  [[nodiscard]] std::vector<double> images(double x_extent) const;
  // The solid part of every image, as up to four boxes each (below the window, above it up to
  // within.z_top and, for a narrow window, beside it), centred on the plane.
  void append_solid(const SolidBounds& within, std::vector<SolidBox>& out) const;

  // Time from k.t until the sphere first touches the wall (the image of the wall nearest the
  // centre now, on a periodic x: the engine asks only from the cell layers next to the wall); kNever
  // if it does not. Never negative.
  [[nodiscard]] double contact_time(const Kinematics& k, double r, double g) const;
  // Distance of the centre from the solid part, minus r (negative: overlapping). For the checker.
  [[nodiscard]] double clearance(const Kinematics& k, double r) const;
  // The feature nearest to the centre and the unit normal from it to the centre.
  struct Nearest {
    WallFeature feature;
    double nx, ny, nz;
    double distance;
  };
  [[nodiscard]] Nearest nearest(const Kinematics& k) const;
  // InelasticWall along the contact normal (WallContact: the TC model, and the lift of a sphere
  // that gravity presses onto a rim); the rule is not applied to a sphere already leaving. Returns
  // the feature touched (for the event statistics).
  WallFeature collide(Kinematics& k, WallContact& c) const;
  WallFeature collide(Kinematics& k) const {
    WallContact plain;
    return collide(k, plain);
  }
  // collide() for the Container: the category of the feature touched.
  BoundaryCategory resolve(Kinematics& k, WallContact& c) const {
    switch (collide(k, c)) {
      case WallFeature::Rim:
        return BoundaryCategory::Rim;
      case WallFeature::Edge:
        return BoundaryCategory::WindowEdge;
      case WallFeature::Face:
        break;
    }
    return BoundaryCategory::Partition;
  }
};

// The earliest t >= 0 at which f(t) = (X0 + ux t)^2 + (Z0 + uz t - g t^2 / 2)^2 - r^2 reaches 0
// while not increasing (contact of a sphere with a line along y through (x_w, z_rim), with
// X0 = x - x_w, Z0 = z - z_rim); kNever if never. g >= 0. A centre within r of the line by
// round-off counts as in contact when approaching, and finds the next genuine contact when leaving.
[[nodiscard]] double line_contact_time_under_gravity(double X0, double Z0, double ux, double uz, double g, double r);

}  // namespace granclock::md
