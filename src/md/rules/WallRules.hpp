#pragma once
// Sphere-wall collision rules. u is the sphere's velocity along the wall normal (pointing into the
// gas), negative when the sphere arrives; each rule returns the velocity it leaves with.
namespace granclock::md {

// A fixed inelastic wall: the normal velocity is reversed and scaled by e_w.
struct InelasticWall {
  double e_w = 1.0;
  [[nodiscard]] double rebound(double u) const { return -e_w * u; }
};

// The saw-tooth floor of MODEL.md §3: a plate kept at z = 0 that moves up with speed V at every
// impact, u' = -e_w u + (1 + e_w) V (the inelastic rule in the plate's frame).
struct SawtoothFloor {
  double e_w = 1.0;
  double V = 0.0;
  [[nodiscard]] double rebound(double u) const { return -e_w * u + (1.0 + e_w) * V; }
};

}  // namespace granclock::md
