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

bool cpu_has_avx512() {
  return __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512vl") != 0;
}

namespace {

// GCC 12 reports the _mm512_undefined_pd() inside its own unpack intrinsics as maybe uninitialised
// (a false positive: every lane of the result is defined by the operands).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// One group of eight candidates kin[j[0..8)] (all valid records; `valid` marks the real
// candidates): the AVX2 loop's operations, eight lanes wide, in the same order (no FMA), so every
// lane's b, cc and disc are the scalar step's values; `keep` marks the lanes that may beat the
// best contact as it was at the start of the group (a lane it rejects, the scalar step rejects).
struct Avx512Group {
  __m512d b, cc, disc;
  __mmask8 keep;
};
struct Avx512Lanes {
  __m512d now, g, half_g, kx, ky, kz, kvx, kvy, kvz, sigma2, zero;
  __m512d L[3], h[3], minus_h[3];  // box lengths and half lengths, for the axes with minimum images
  // The minimum image along one axis, as PairScan::consider makes it: r + (r < -h ? L : 0), then
  // r - (r > h ? L : 0) (the same additions, so the same rounding, as the scalar step).
  [[nodiscard]] __attribute__((target("avx512f,avx512vl"))) __m512d image(__m512d r, int a) const {
    r = _mm512_add_pd(r, _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(r, minus_h[a], _CMP_LT_OQ), L[a]));
    return _mm512_sub_pd(r, _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(r, h[a], _CMP_GT_OQ), L[a]));
  }
  template <int kImages>
  [[nodiscard]] __attribute__((target("avx512f,avx512vl"))) Avx512Group group(const Kinematics* kin,
                                                                              const std::uint32_t* j, __m512d inv_best,
                                                                              __mmask8 valid) const {
    // Records {x, y, z, t, vx, vy, vz, pad}: one load each, transposed to lanes in three stages.
    const __m512d r0 = _mm512_load_pd(&kin[j[0]].x), r1 = _mm512_load_pd(&kin[j[1]].x);
    const __m512d r2 = _mm512_load_pd(&kin[j[2]].x), r3 = _mm512_load_pd(&kin[j[3]].x);
    const __m512d r4 = _mm512_load_pd(&kin[j[4]].x), r5 = _mm512_load_pd(&kin[j[5]].x);
    const __m512d r6 = _mm512_load_pd(&kin[j[6]].x), r7 = _mm512_load_pd(&kin[j[7]].x);
    // Per 128-bit lane k, records a, b: lo = (a[2k], b[2k]), hi = (a[2k+1], b[2k+1]).
    const __m512d l01 = _mm512_unpacklo_pd(r0, r1), h01 = _mm512_unpackhi_pd(r0, r1);  // {x z vx vz}, {y t vy -}
    const __m512d l23 = _mm512_unpacklo_pd(r2, r3), h23 = _mm512_unpackhi_pd(r2, r3);
    const __m512d l45 = _mm512_unpacklo_pd(r4, r5), h45 = _mm512_unpackhi_pd(r4, r5);
    const __m512d l67 = _mm512_unpacklo_pd(r6, r7), h67 = _mm512_unpackhi_pd(r6, r7);
    constexpr int kEven = _MM_SHUFFLE(2, 0, 2, 0), kOdd = _MM_SHUFFLE(3, 1, 3, 1);
    const __m512d xv03 = _mm512_shuffle_f64x2(l01, l23, kEven), zw03 = _mm512_shuffle_f64x2(l01, l23, kOdd);
    const __m512d xv47 = _mm512_shuffle_f64x2(l45, l67, kEven), zw47 = _mm512_shuffle_f64x2(l45, l67, kOdd);
    const __m512d yv03 = _mm512_shuffle_f64x2(h01, h23, kEven), tp03 = _mm512_shuffle_f64x2(h01, h23, kOdd);
    const __m512d yv47 = _mm512_shuffle_f64x2(h45, h67, kEven), tp47 = _mm512_shuffle_f64x2(h45, h67, kOdd);
    const __m512d X = _mm512_shuffle_f64x2(xv03, xv47, kEven), VX = _mm512_shuffle_f64x2(xv03, xv47, kOdd);
    const __m512d Z = _mm512_shuffle_f64x2(zw03, zw47, kEven), VZ = _mm512_shuffle_f64x2(zw03, zw47, kOdd);
    const __m512d Y = _mm512_shuffle_f64x2(yv03, yv47, kEven), VY = _mm512_shuffle_f64x2(yv03, yv47, kOdd);
    const __m512d T = _mm512_shuffle_f64x2(tp03, tp47, kEven);

    const __m512d dtj = _mm512_sub_pd(now, T);
    __m512d rx = _mm512_sub_pd(_mm512_add_pd(X, _mm512_mul_pd(VX, dtj)), kx);
    __m512d ry = _mm512_sub_pd(_mm512_add_pd(Y, _mm512_mul_pd(VY, dtj)), ky);
    __m512d rz = _mm512_sub_pd(_mm512_add_pd(Z, _mm512_mul_pd(_mm512_sub_pd(VZ, _mm512_mul_pd(half_g, dtj)), dtj)), kz);
    if constexpr ((kImages & 1) != 0) rx = image(rx, 0);
    if constexpr ((kImages & 2) != 0) ry = image(ry, 1);
    if constexpr ((kImages & 4) != 0) rz = image(rz, 2);
    const __m512d vx = _mm512_sub_pd(VX, kvx), vy = _mm512_sub_pd(VY, kvy);
    const __m512d vz = _mm512_sub_pd(_mm512_sub_pd(VZ, _mm512_mul_pd(g, dtj)), kvz);
    const __m512d b = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(rx, vx), _mm512_mul_pd(ry, vy)), _mm512_mul_pd(rz, vz));
    const __m512d cc = _mm512_sub_pd(
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(rx, rx), _mm512_mul_pd(ry, ry)), _mm512_mul_pd(rz, rz)), sigma2);
    const __m512d v2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(vx, vx), _mm512_mul_pd(vy, vy)), _mm512_mul_pd(vz, vz));
    const __m512d disc = _mm512_sub_pd(_mm512_mul_pd(b, b), _mm512_mul_pd(v2, cc));
    const __m512d q = _mm512_add_pd(_mm512_mul_pd(cc, inv_best), b);
    // Masked compares: each narrows the lanes still in question.
    __mmask8 k = _mm512_mask_cmp_pd_mask(valid, b, zero, _CMP_LT_OQ);
    k = _mm512_mask_cmp_pd_mask(k, disc, zero, _CMP_GE_OQ);
    k = _mm512_mask_cmp_pd_mask(k, q, zero, _CMP_LT_OQ) |
        _mm512_mask_cmp_pd_mask(k, _mm512_mul_pd(q, q), disc, _CMP_LT_OQ);
    return {b, cc, disc, k};
  }
};

// The lanes kept, in order, as the scalar step decides them (passes() with the best as it is now);
// their contact times come from one vector square root and division, which round as the scalar
// ones do.
__attribute__((target("avx512f,avx512vl"))) void redecide(PairScan& s, const Avx512Group& gr, const std::uint32_t* j,
                                                          std::uint32_t self) {
  const __mmask8 ahead = _mm512_mask_cmp_pd_mask(gr.keep, gr.cc, _mm512_setzero_pd(), _CMP_GT_OQ);
  const __m512d root = _mm512_maskz_sqrt_pd(ahead, gr.disc);
  alignas(64) double b[8], cc[8], disc[8], dt[8];
  _mm512_store_pd(dt, _mm512_maskz_div_pd(ahead, gr.cc, _mm512_sub_pd(root, gr.b)));  // 0 where cc <= 0
  _mm512_store_pd(b, gr.b);
  _mm512_store_pd(cc, gr.cc);
  _mm512_store_pd(disc, gr.disc);
  for (unsigned keep = gr.keep; keep != 0; keep &= keep - 1) {
    const int l = __builtin_ctz(keep);
    if (j[l] != self && s.passes(b[l], cc[l], disc[l])) s.take(dt[l], j[l]);
  }
}
#pragma GCC diagnostic pop

// As scan_pairs_avx2, eight candidates at a time, and the last (partial) group too: its missing
// lanes read the scanning sphere's own record and are masked off, so no candidate goes to the
// scalar loop unexamined.
template <int kImages>
__attribute__((target("avx512f,avx512vl"))) PairBest scan_avx512(const PairScan& scan, const Kinematics* kin,
                                                                 const std::uint32_t* cand, std::size_t m,
                                                                 std::uint32_t self) {
  PairScan s = scan;  // a copy of its own, which the compiler can keep in registers
  const Avx512Lanes lanes{_mm512_set1_pd(s.now),
                          _mm512_set1_pd(s.g),
                          _mm512_set1_pd(0.5 * s.g),
                          _mm512_set1_pd(s.k.x),
                          _mm512_set1_pd(s.k.y),
                          _mm512_set1_pd(s.k.z),
                          _mm512_set1_pd(s.k.vx),
                          _mm512_set1_pd(s.k.vy),
                          _mm512_set1_pd(s.k.vz),
                          _mm512_set1_pd(s.sigma2),
                          _mm512_setzero_pd(),
                          {_mm512_set1_pd(s.Lx), _mm512_set1_pd(s.Ly), _mm512_set1_pd(s.Lz)},
                          {_mm512_set1_pd(s.hx), _mm512_set1_pd(s.hy), _mm512_set1_pd(s.hz)},
                          {_mm512_set1_pd(-s.hx), _mm512_set1_pd(-s.hy), _mm512_set1_pd(-s.hz)}};
  std::size_t jj = 0;
  for (; jj + 8 <= m; jj += 8) {
    const Avx512Group gr = lanes.group<kImages>(kin, cand + jj, _mm512_set1_pd(s.inv_best), 0xFF);
    if (gr.keep != 0) redecide(s, gr, cand + jj, self);  // rare: candidates that may beat the current best
  }
  if (jj < m) {
    const auto valid = static_cast<__mmask8>((1U << (m - jj)) - 1U);
    alignas(32) std::uint32_t j[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(j),
                       _mm256_mask_loadu_epi32(_mm256_set1_epi32(static_cast<int>(self)), valid, cand + jj));
    const Avx512Group gr = lanes.group<kImages>(kin, j, _mm512_set1_pd(s.inv_best), valid);
    if (gr.keep != 0) redecide(s, gr, j, self);
  }
  return {s.best_dt, s.inv_best, s.best_j};
}

}  // namespace

PairBest scan_pairs_avx512(const PairScan& scan, const Kinematics* kin, const std::uint32_t* cand, std::size_t m,
                           std::uint32_t self, int images) {
  return with_scan_images(images, [&]<int kImages>() { return scan_avx512<kImages>(scan, kin, cand, m, self); });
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
bool cpu_has_avx512() {
  return false;
}
PairBest scan_pairs_avx512(const PairScan& scan, const Kinematics* kin, const std::uint32_t* cand, std::size_t m,
                           std::uint32_t self, int images) {
  PairScan s = scan;
  with_scan_images(images, [&]<int kImages>() { scan_pairs_scalar<kImages>(s, kin, cand, m, self); });
  return {s.best_dt, s.inv_best, s.best_j};
}

#endif

}  // namespace granclock::md
