#include "md/PairScan.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define GRANCLOCK_HAVE_AVX2_SCAN 1
#endif

namespace granclock::md {

#ifdef GRANCLOCK_HAVE_AVX2_SCAN

bool cpu_has_avx2() {
  return __builtin_cpu_supports("avx2") != 0;
}

// AVX2 only, no FMA: every lane does the scalar step's operations in the scalar step's order, so
// its rejections are exactly the scalar ones. The rejection uses the best contact as it was at the
// start of the group of four; a contact found within the group only makes the test stricter
// (q = c / best + b grows with 1 / best for c > 0), so a lane rejected with the older best is
// rejected by the scalar step too, and every lane not rejected is re-decided by the scalar step,
// in order.
__attribute__((target("avx2"))) PairBest scan_pairs_avx2(const PairScan& scan, const Kinematics* kin,
                                                         const std::uint32_t* cand, std::size_t m, std::uint32_t self) {
  PairScan s = scan;  // a copy of its own, which the compiler can keep in registers
  const __m256d now = _mm256_set1_pd(s.now), g = _mm256_set1_pd(s.g), half_g = _mm256_set1_pd(0.5 * s.g);
  const __m256d kx = _mm256_set1_pd(s.k.x), ky = _mm256_set1_pd(s.k.y), kz = _mm256_set1_pd(s.k.z);
  const __m256d kvx = _mm256_set1_pd(s.k.vx), kvy = _mm256_set1_pd(s.k.vy), kvz = _mm256_set1_pd(s.k.vz);
  const __m256d sigma2 = _mm256_set1_pd(s.sigma2), zero = _mm256_setzero_pd();
  std::size_t jj = 0;
  for (; jj + 4 <= m; jj += 4) {
    const Kinematics* o[4] = {&kin[cand[jj]], &kin[cand[jj + 1]], &kin[cand[jj + 2]], &kin[cand[jj + 3]]};
    // Records {x, y, z, t, vx, vy, vz, pad}: two aligned loads each, transposed to lanes.
    const __m256d p0 = _mm256_load_pd(&o[0]->x), p1 = _mm256_load_pd(&o[1]->x);
    const __m256d p2 = _mm256_load_pd(&o[2]->x), p3 = _mm256_load_pd(&o[3]->x);
    const __m256d u0 = _mm256_load_pd(&o[0]->vx), u1 = _mm256_load_pd(&o[1]->vx);
    const __m256d u2 = _mm256_load_pd(&o[2]->vx), u3 = _mm256_load_pd(&o[3]->vx);
    const __m256d xz01 = _mm256_unpacklo_pd(p0, p1), yt01 = _mm256_unpackhi_pd(p0, p1);
    const __m256d xz23 = _mm256_unpacklo_pd(p2, p3), yt23 = _mm256_unpackhi_pd(p2, p3);
    const __m256d X = _mm256_permute2f128_pd(xz01, xz23, 0x20), Z = _mm256_permute2f128_pd(xz01, xz23, 0x31);
    const __m256d Y = _mm256_permute2f128_pd(yt01, yt23, 0x20), T = _mm256_permute2f128_pd(yt01, yt23, 0x31);
    const __m256d vxz01 = _mm256_unpacklo_pd(u0, u1), vy01 = _mm256_unpackhi_pd(u0, u1);
    const __m256d vxz23 = _mm256_unpacklo_pd(u2, u3), vy23 = _mm256_unpackhi_pd(u2, u3);
    const __m256d VX = _mm256_permute2f128_pd(vxz01, vxz23, 0x20), VZ = _mm256_permute2f128_pd(vxz01, vxz23, 0x31);
    const __m256d VY = _mm256_permute2f128_pd(vy01, vy23, 0x20);

    const __m256d dtj = _mm256_sub_pd(now, T);
    const __m256d rx = _mm256_sub_pd(_mm256_add_pd(X, _mm256_mul_pd(VX, dtj)), kx);
    const __m256d ry = _mm256_sub_pd(_mm256_add_pd(Y, _mm256_mul_pd(VY, dtj)), ky);
    const __m256d rz =
        _mm256_sub_pd(_mm256_add_pd(Z, _mm256_mul_pd(_mm256_sub_pd(VZ, _mm256_mul_pd(half_g, dtj)), dtj)), kz);
    const __m256d vx = _mm256_sub_pd(VX, kvx), vy = _mm256_sub_pd(VY, kvy);
    const __m256d vz = _mm256_sub_pd(_mm256_sub_pd(VZ, _mm256_mul_pd(g, dtj)), kvz);
    const __m256d b = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(rx, vx), _mm256_mul_pd(ry, vy)), _mm256_mul_pd(rz, vz));
    const __m256d cc = _mm256_sub_pd(
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(rx, rx), _mm256_mul_pd(ry, ry)), _mm256_mul_pd(rz, rz)), sigma2);
    const __m256d v2 =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy)), _mm256_mul_pd(vz, vz));
    const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(b, b), _mm256_mul_pd(v2, cc));
    const __m256d q = _mm256_add_pd(_mm256_mul_pd(cc, _mm256_set1_pd(s.inv_best)), b);
    const __m256d near =
        _mm256_or_pd(_mm256_cmp_pd(q, zero, _CMP_LT_OQ), _mm256_cmp_pd(_mm256_mul_pd(q, q), disc, _CMP_LT_OQ));
    const __m256d keep =
        _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(b, zero, _CMP_LT_OQ), _mm256_cmp_pd(disc, zero, _CMP_GE_OQ)), near);
    int lanes = _mm256_movemask_pd(keep);
    while (lanes != 0) {  // rare: candidates that may beat the current best, in order
      const int l = __builtin_ctz(static_cast<unsigned>(lanes));
      lanes &= lanes - 1;
      const std::uint32_t j = cand[jj + static_cast<std::size_t>(l)];
      if (j != self) s.consider<0>(*o[l], j);
    }
  }
  scan_pairs_scalar<0>(s, kin, cand + jj, m - jj, self);
  return {s.best_dt, s.inv_best, s.best_j};
}

#else

bool cpu_has_avx2() {
  return false;
}
PairBest scan_pairs_avx2(const PairScan& scan, const Kinematics* kin, const std::uint32_t* cand, std::size_t m,
                         std::uint32_t self) {
  PairScan s = scan;
  scan_pairs_scalar<0>(s, kin, cand, m, self);
  return {s.best_dt, s.inv_best, s.best_j};
}

#endif

}  // namespace granclock::md
