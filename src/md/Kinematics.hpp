#pragma once
// Free flight under uniform gravity and the contact-time equations of the engine. Pure functions,
// small enough to inline in the prediction loops and to test one by one.
//
// Robustness (after Bannerman, Lue & Woodcock 2014): every root is taken in the form that does not
// cancel; a gap found negative by round-off is "in contact": approaching gives t = 0, receding gives
// the next genuine contact (or none). No function returns a negative time.
#include <cmath>
#include <limits>

namespace granclock::md {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// Kinematic state of one sphere at its own time stamp t (lazy update): one cache line, because the
// prediction loops read whole records of random neighbours.
struct alignas(64) Kinematics {
  double x = 0, y = 0, z = 0;
  double t = 0;  // time stamp of (x, y, z, vx, vy, vz), in the engine's local time
  double vx = 0, vy = 0, vz = 0;
  double pad = 0;
};

// Advances a state by dt under gravity g along -z.
inline void free_flight(Kinematics& k, double dt, double g) {
  k.x += k.vx * dt;
  k.y += k.vy * dt;
  k.z += (k.vz - 0.5 * g * dt) * dt;
  k.vz -= g * dt;
  k.t += dt;
}

// Earliest t >= 0 at which a gap d(t) = d + u t + a t^2 / 2 closes (reaches 0 while shrinking).
// d >= 0 nominally; d < 0 is treated as contact by round-off (see header comment).
inline double gap_closing_time(double d, double u, double a) {
  if (a == 0.0) {
    if (u >= 0.0) return kNever;
    return d <= 0.0 ? 0.0 : d / -u;
  }
  if (a < 0.0) {  // the gap is pulled shut (a sphere above the floor): it always closes
    if (d <= 0.0 && u < 0.0) return 0.0;
    const double disc = u * u - 2.0 * a * d;
    if (disc < 0.0) return u / -a;  // overlapping by round-off and rising slowly: contact at the apex
    const double s = std::sqrt(disc);
    if (u < 0.0) return 2.0 * d / (s - u);  // d > 0 here; both terms positive
    return (u + s) / -a;
  }
  // a > 0: the gap is pulled open (a sphere below a ceiling); it closes only if approaching fast enough.
  if (u >= 0.0) return kNever;
  if (d <= 0.0) return 0.0;
  const double disc = u * u - 2.0 * a * d;
  if (disc < 0.0) return kNever;
  return 2.0 * d / (std::sqrt(disc) - u);
}

// Time until two spheres touch (|r| = sigma) given their relative position r = r_j - r_i and
// relative velocity v (relative motion under uniform gravity is linear). kNever if they do not.
inline double pair_contact_time(double rx, double ry, double rz, double vx, double vy, double vz, double sigma2) {
  const double b = rx * vx + ry * vy + rz * vz;
  if (b >= 0.0) return kNever;  // receding (or at rest): never, even when overlapping by round-off
  const double c = rx * rx + ry * ry + rz * rz - sigma2;
  if (c <= 0.0) return 0.0;  // overlapping by round-off and approaching: collide now
  const double v2 = vx * vx + vy * vy + vz * vz;
  const double disc = b * b - v2 * c;
  if (disc < 0.0) return kNever;
  return c / (std::sqrt(disc) - b);  // the cancellation-free smaller root
}

}  // namespace granclock::md
