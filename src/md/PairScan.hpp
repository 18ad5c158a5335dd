#pragma once
// The inner loop of the neighbour scan: the earliest contact of one sphere with a list of
// candidate spheres, before the best contact found so far. A scalar loop (the reference, with the
// minimum-image corrections a periodic axis needs) and an AVX2 loop for the case without images,
// which tests four candidates at a time and re-decides every candidate it cannot reject with the
// scalar step, in order: its result is the scalar result, bit for bit. An AVX-512 loop does the
// same eight at a time, with or without images (the coarse cells of the cyclic cell wrap often).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "md/Kinematics.hpp"

namespace granclock::md {

struct PairScan {
  const Kinematics& k;  // the scanning sphere, at time `now`
  double now = 0, g = 0, sigma2 = 4;
  // Minimum images: box lengths and half lengths (only the axes named by kImages are used).
  double Lx = 0, Ly = 0, Lz = 0, hx = 0, hy = 0, hz = 0;
  double best_dt = kNever;  // relative to now
  double inv_best = 0.0;    // 1 / best_dt (0 while there is no contact)
  std::int64_t best_j = -1;

  // One candidate j (state o at its own time stamp). kImages: bit a set = minimum-image
  // correction along axis a.
  template <int kImages>
  [[gnu::always_inline]] void consider(const Kinematics& o, std::uint32_t j) {
    const double dtj = now - o.t;
    double rx = o.x + o.vx * dtj - k.x;
    double ry = o.y + o.vy * dtj - k.y;
    double rz = o.z + (o.vz - 0.5 * g * dtj) * dtj - k.z;
    if constexpr ((kImages & 1) != 0) {
      rx += rx < -hx ? Lx : 0.0;
      rx -= rx > hx ? Lx : 0.0;
    }
    if constexpr ((kImages & 2) != 0) {
      ry += ry < -hy ? Ly : 0.0;
      ry -= ry > hy ? Ly : 0.0;
    }
    if constexpr ((kImages & 4) != 0) {
      rz += rz < -hz ? Lz : 0.0;
      rz -= rz > hz ? Lz : 0.0;
    }
    const double vx = o.vx - k.vx, vy = o.vy - k.vy, vz = o.vz - g * dtj - k.vz;
    const double b = rx * vx + ry * vy + rz * vz;
    const double cc = rx * rx + ry * ry + rz * rz - sigma2;
    const double disc = b * b - (vx * vx + vy * vy + vz * vz) * cc;
    if (passes(b, cc, disc)) take(contact_dt(b, cc, disc), j);
  }

  // The steps of consider() from b = r.v, cc = r.r - sigma^2 and the discriminant on (the vector
  // loops compute those, and contact_dt, for many candidates at once). passes() is
  // pair_contact_time() reorganised so that the common case (no contact before the current best)
  // is decided without sqrt or division and with one well-predicted branch:
  // t = c / (sqrt(disc) - b) < best  <=>  sqrt(disc) > c / best + b = q.
  [[nodiscard, gnu::always_inline]] bool passes(double b, double cc, double disc) const {
    const double q = cc * inv_best + b;
    return (b < 0.0) & (disc >= 0.0) & ((q < 0.0) | (q * q < disc));
  }
  [[nodiscard, gnu::always_inline]] static double contact_dt(double b, double cc, double disc) {
    return cc <= 0.0 ? 0.0 : cc / (std::sqrt(disc) - b);
  }
  [[gnu::always_inline]] void take(double dt, std::uint32_t j) {
    if (dt < best_dt) {
      best_dt = dt;
      inv_best = 1.0 / dt;
      best_j = j;
    }
  }
};

// Candidates kin[cand[0 .. m)], skipping `self`, in order. Inlined into the scan: it is the hot
// loop of the engine.
template <int kImages>
[[gnu::always_inline]] inline void scan_pairs_scalar(PairScan& s, const Kinematics* kin, const std::uint32_t* cand,
                                                     std::size_t m, std::uint32_t self) {
  PairScan l = s;  // a copy of its own, which the compiler can keep in registers
  for (std::size_t jj = 0; jj < m; ++jj) {
    const std::uint32_t j = cand[jj];
    if (j == self) continue;
    l.consider<kImages>(kin[j], j);
  }
  s.best_dt = l.best_dt;
  s.inv_best = l.inv_best;
  s.best_j = l.best_j;
}

// Calls f.template operator()<kImages>() with the mask as a constant: each combination of
// minimum-image axes gets its own instantiation of a scan.
template <typename F>
decltype(auto) with_scan_images(int mask, F&& f) {
  switch (mask) {
    case 0:
      return f.template operator()<0>();
    case 1:
      return f.template operator()<1>();
    case 2:
      return f.template operator()<2>();
    case 3:
      return f.template operator()<3>();
    case 4:
      return f.template operator()<4>();
    case 5:
      return f.template operator()<5>();
    case 6:
      return f.template operator()<6>();
    default:
      return f.template operator()<7>();
  }
}

// The best contact of a scan.
struct PairBest {
  double dt, inv;
  std::int64_t j;
};
// The same as scan_pairs_scalar<0> (no images), four candidates at a time; returns the best
// contact (s is not modified). Call only where cpu_has_avx2() says so.
[[nodiscard]] PairBest scan_pairs_avx2(const PairScan& s, const Kinematics* kin, const std::uint32_t* cand,
                                       std::size_t m, std::uint32_t self);
[[nodiscard]] bool cpu_has_avx2();
// The same as scan_pairs_scalar<images>, eight candidates at a time and the last partial group too
// (masked lanes), minimum images included (bit a of `images`: along axis a, with s.Lx .. s.hz
// set). Call only where cpu_has_avx512() says so (AVX-512 F and VL).
[[nodiscard]] PairBest scan_pairs_avx512(const PairScan& s, const Kinematics* kin, const std::uint32_t* cand,
                                         std::size_t m, std::uint32_t self, int images = 0);
[[nodiscard]] bool cpu_has_avx512();

// Which of the loops above a scan uses; all give the same result, bit for bit.
enum class ScanKernel : std::uint8_t { Scalar, Avx2, Avx512 };
// The widest kernel this CPU runs.
[[nodiscard]] inline ScanKernel widest_scan_kernel() {
  return cpu_has_avx512() ? ScanKernel::Avx512 : cpu_has_avx2() ? ScanKernel::Avx2 : ScanKernel::Scalar;
}

}  // namespace granclock::md
