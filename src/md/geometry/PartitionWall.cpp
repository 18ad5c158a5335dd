#include "md/geometry/PartitionWall.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "md/rules/WallRules.hpp"

namespace granclock::md {

namespace {

// The rim quartic and its first two derivatives, evaluated from the motion itself.
struct RimDistance {
  double X0, Z0, ux, uz, g, r2;
  [[nodiscard]] double X(double t) const { return X0 + ux * t; }
  [[nodiscard]] double Z(double t) const { return Z0 + (uz - 0.5 * g * t) * t; }  // as free_flight moves z
  [[nodiscard]] double W(double t) const { return uz - g * t; }                   // dZ/dt
  [[nodiscard]] double f(double t) const {
    const double x = X(t), z = Z(t);
    return x * x + z * z - r2;
  }
  [[nodiscard]] double d1(double t) const { return 2.0 * (X(t) * ux + Z(t) * W(t)); }
  [[nodiscard]] double d2(double t) const {
    const double w = W(t);
    return 2.0 * (ux * ux + w * w - g * Z(t));
  }
};

// The sign change of h on [a, b] (h(a) and h(b) on opposite sides of 0, h monotone), to adjacent
// doubles: returns the first point of the bracket with b's side.
template <class H>
double bisect(const H& h, double a, double b) {
  const bool a_positive = h(a) > 0.0;
  for (int it = 0; it < 2200; ++it) {
    const double m = a + 0.5 * (b - a);
    if (m <= a || m >= b) break;
    if ((h(m) > 0.0) == a_positive) {
      a = m;
    } else {
      b = m;
    }
  }
  return b;
}

// Sorted break points: the ends of an interval and, inside each piece between consecutive points,
// the sign change of a function monotone on that piece. At most 9: lo, the apex and hi; a root of
// f'' on either side of the apex (f''' = -6 g (uz - g t)); a root of f' in each of those 4 pieces.
struct Breaks {
  std::array<double, 9> t{};
  int n = 0;
  void push(double v) {
    if (n == static_cast<int>(t.size())) throw std::logic_error("PartitionWall: more rim break points than possible");
    t[static_cast<std::size_t>(n++)] = v;
  }
  template <class H>
  [[nodiscard]] Breaks refined(const H& h) const {
    Breaks out;
    out.push(t[0]);
    for (int k = 0; k + 1 < n; ++k) {
      const double a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>(k) + 1];
      if ((h(a) > 0.0) != (h(b) > 0.0)) out.push(bisect(h, a, b));
      out.push(b);
    }
    return out;
  }
};

// The first contact on [lo, hi] (g > 0): the quartic is monotone between the roots of its first
// derivative, which is monotone between the roots of the second, which is monotone on either side
// of the apex (the third derivative is -6 g (uz - g t)).
double first_contact_in(const RimDistance& q, double lo, double hi) {
  if (!(lo <= hi)) return kNever;
  Breaks b;
  b.push(lo);
  const double apex = q.uz / q.g;
  if (apex > lo && apex < hi) b.push(apex);
  b.push(hi);
  b = b.refined([&](double t) { return q.d2(t); });
  b = b.refined([&](double t) { return q.d1(t); });
  for (int k = 0; k + 1 < b.n; ++k) {
    const double a = b.t[static_cast<std::size_t>(k)], e = b.t[static_cast<std::size_t>(k) + 1];
    const double fa = q.f(a);
    if (fa <= 0.0) {
      // In contact at a: a contact if the gap is closing there, or if it is not opening (by
      // rounding) while gravity presses the sphere on (PartitionWall::collide then lifts it off);
      // else leaving: look further on.
      if (q.d1(a) < 0.0 || (q.f(e) < fa && q.d2(a) < 0.0)) return a;
      continue;
    }
    if (q.f(e) <= 0.0) return bisect([&](double t) { return q.f(t); }, a, e);
  }
  return kNever;
}

// Times at which a parabola z(t) = Z0 + uz t - g t^2 / 2 (g > 0) is at or above `level`: an
// interval [t1, t2] (t1 > t2 when never).
std::array<double, 2> above(double Z0, double uz, double g, double level) {
  const double d = Z0 - level;
  if (d >= 0.0) return {0.0, gap_closing_time(d, uz, -g)};
  const double disc = uz * uz + 2.0 * g * d;
  if (uz <= 0.0 || disc < 0.0) return {1.0, 0.0};
  const double s = std::sqrt(disc);
  return {-2.0 * d / (uz + s), (uz + s) / g};
}

}  // namespace

double line_contact_time_under_gravity(double X0, double Z0, double ux, double uz, double g, double r) {
  if (g == 0.0) return pair_contact_time(X0, 0.0, Z0, ux, 0.0, uz, r * r);
  // A contact needs |X| <= r (x moves uniformly) and -r <= Z <= r. The search intervals are
  // widened by a margin (the root itself is decided by the quartic, not by these bounds).
  double lo = 0.0, hi = kNever;
  if (ux == 0.0) {
    if (std::abs(X0) > r) return kNever;
  } else {
    const double ta = (-r - X0) / ux, tb = (r - X0) / ux;
    lo = std::min(ta, tb), hi = std::max(ta, tb);
  }
  const std::array<double, 2> low = above(Z0, uz, g, -r);  // Z >= -r
  lo = std::max(lo, low[0]);
  hi = std::min(hi, low[1]);
  const double margin = 1e-9 * (1.0 + std::abs(hi));
  lo = std::max(0.0, lo - margin);
  hi += margin;
  if (!(lo <= hi)) return kNever;
  const RimDistance q{X0, Z0, ux, uz, g, r * r};
  const std::array<double, 2> high = above(Z0, uz, g, r);  // Z >= r: no contact inside (shrunk by the margin)
  const double h1 = high[0] + margin, h2 = high[1] - margin;
  if (h1 < h2 && h1 < hi && h2 > lo) {
    const double t = first_contact_in(q, lo, std::max(lo, h1));
    if (t != kNever) return t;
    return first_contact_in(q, std::min(hi, h2), hi);
  }
  return first_contact_in(q, lo, hi);
}

double PartitionWall::contact_time(const Kinematics& k, double r, double g) const {
  const double dx = offset(k.x);
  double best = kNever;
  // The face on the centre's side, where the contact point is on the solid part.
  for (const double s : {1.0, -1.0}) {
    if (s * dx < 0.0) continue;
    const double t = gap_closing_time(s * dx - r, s * k.vx, 0.0);
    if (t < best && solid_at(k.y + k.vy * t, k.z + (k.vz - 0.5 * g * t) * t)) best = t;
  }
  // The rims, lines along y (for a narrow window their extensions beyond the window are solid).
  for (const double z_rim : {z_lo, z_hi})
    best = std::min(best, line_contact_time_under_gravity(dx, k.z - z_rim, k.vx, k.vz, g, r));
  // The vertical edges of a narrow window, lines along z: relative motion in (x, y) is uniform.
  if (narrow) {
    for (const double y_e : {y_lo, y_hi})
      best = std::min(best, pair_contact_time(dx, k.y - y_e, 0.0, k.vx, k.vy, 0.0, r * r));
  }
  return best;
}

PartitionWall::Nearest PartitionWall::nearest(const Kinematics& k) const {
  const double dx = offset(k.x);
  if (solid_at(k.y, k.z)) return {WallFeature::Face, dx >= 0.0 ? 1.0 : -1.0, 0.0, 0.0, std::abs(dx)};
  Nearest best{WallFeature::Rim, 0.0, 0.0, 0.0, kNever};
  const auto consider = [&](WallFeature f, double d_other, bool along_z) {
    const double d = std::hypot(dx, d_other);
    if (d >= best.distance) return;
    best = along_z ? Nearest{f, dx / d, 0.0, d_other / d, d} : Nearest{f, dx / d, d_other / d, 0.0, d};
  };
  consider(WallFeature::Rim, k.z - z_lo, true);
  consider(WallFeature::Rim, k.z - z_hi, true);
  if (narrow) {
    consider(WallFeature::Edge, k.y - y_lo, false);
    consider(WallFeature::Edge, k.y - y_hi, false);
  }
  if (best.distance == 0.0) best.nx = 1.0;  // a centre on a line (never in a valid state): any normal
  return best;
}

std::vector<double> PartitionWall::images(double x_extent) const {
  std::vector<double> xs{x_w};
  if (period > 0.0 && x_w + period <= x_extent) xs.push_back(x_w + period);
  return xs;
}

void PartitionWall::append_solid(const SolidBounds& within, std::vector<SolidBox>& out) const {
  const double Y = within.extent[1];
  const double top = within.z_top;
  const double slot_lo = std::min(z_lo, top);
  const double slot_hi = std::min(z_hi, top);
  const double y0 = std::clamp(y_lo, 0.0, Y);
  const double y1 = std::clamp(y_hi, 0.0, Y);
  for (const double x : images(within.extent[0])) {
    const double a = x - 0.5 * within.thickness;
    const double b = x + 0.5 * within.thickness;
    const auto add = [&](double ylo, double zlo, double yhi, double zhi) {
      if (ylo < yhi && zlo < zhi) out.push_back({BoundaryCategory::Partition, x, {a, ylo, zlo}, {b, yhi, zhi}});
    };
    add(0.0, 0.0, Y, slot_lo);
    add(0.0, slot_hi, Y, top);
    add(0.0, slot_lo, y0, slot_hi);
    add(y1, slot_lo, Y, slot_hi);
  }
}

double PartitionWall::clearance(const Kinematics& k, double r) const {
  return nearest(k).distance - r;
}

WallFeature PartitionWall::collide(Kinematics& k, WallContact& c) const {
  const Nearest n = nearest(k);
  const double u = k.vx * n.nx + k.vy * n.ny + k.vz * n.nz;  // along the normal into the gas
  double u_out = u < 0.0 ? InelasticWall{c.elastic ? 1.0 : e_w}.rebound(u) : u;
  if (n.feature == WallFeature::Rim) {
    // The normal acceleration of the distance from the rim line: centripetal from the motion
    // round it (x, z), gravity along the normal. Negative for a sphere that gravity holds on the
    // rim, which then is lifted off (WallContact::lift). Faces (gravity along them) and edges
    // (vertical lines) never hold a sphere.
    const double v_round2 = std::max(0.0, k.vx * k.vx + k.vz * k.vz - u * u);
    u_out = c.lift(u_out, v_round2 / n.distance - c.g * n.nz, c.radius - n.distance);
  }
  const double du = u_out - u;
  k.vx += du * n.nx;
  k.vy += du * n.ny;
  k.vz += du * n.nz;
  return n.feature;
}

}  // namespace granclock::md
