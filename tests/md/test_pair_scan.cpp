// The pair scan kernel: the AVX2 and AVX-512 loops give the scalar loop's result (earliest contact
// and partner) on random candidate lists, with ties, overlaps, receding pairs, a best already set
// and lists of every length modulo eight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "md/PairScan.hpp"

namespace granclock::md {
namespace {

void expect_scalar_results(ScanKernel kernel) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-4.0, 4.0), vel(-2.0, 2.0), age(0.0, 0.3);
  int contacts = 0, ties = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::size_t n = 1 + trial % 23;
    std::vector<Kinematics> kin(n + 1);
    const double now = 1.0;
    for (auto& o : kin) o = Kinematics{pos(rng), pos(rng), pos(rng), now - age(rng), vel(rng), vel(rng), vel(rng), 0.0};
    if (trial % 5 == 0 && n >= 3) kin[2] = kin[1];  // an exact duplicate: equal contact times, the first must win
    kin[n] = Kinematics{0.0, 0.0, 0.0, now, 0.3, -0.2, 0.1, 0.0};  // the scanning sphere
    std::vector<std::uint32_t> cand;
    for (std::uint32_t j = 0; j <= n; ++j) cand.push_back(j);  // includes itself (must be skipped) ...
    std::rotate(cand.begin(), cand.begin() + trial % static_cast<int>(n + 1), cand.end());  // ... anywhere
    PairScan s{kin[n], now, trial % 2 == 0 ? 1.0 : 0.0, 4.0};
    if (trial % 3 == 0) {  // a contact already known
      s.best_dt = 0.5;
      s.inv_best = 2.0;
    }
    PairScan a = s;
    scan_pairs_scalar<0>(a, kin.data(), cand.data(), cand.size(), static_cast<std::uint32_t>(n));
    const auto self = static_cast<std::uint32_t>(n);
    const PairBest b = kernel == ScanKernel::Avx512 ? scan_pairs_avx512(s, kin.data(), cand.data(), cand.size(), self)
                                                    : scan_pairs_avx2(s, kin.data(), cand.data(), cand.size(), self);
    ASSERT_EQ(a.best_j, b.j) << "trial " << trial;
    ASSERT_EQ(a.best_dt, b.dt) << "trial " << trial;
    ASSERT_EQ(a.inv_best, b.inv) << "trial " << trial;
    contacts += a.best_j >= 0 ? 1 : 0;
    ties += trial % 5 == 0 && a.best_j == 1 ? 1 : 0;
  }
  EXPECT_GT(contacts, 1000);  // the lists do hold contacts to find
  EXPECT_GT(ties, 10);        // and duplicates that tie
}

TEST(PairScan, Avx2LoopGivesTheScalarResult) {
  if (!cpu_has_avx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  expect_scalar_results(ScanKernel::Avx2);
}

TEST(PairScan, Avx512LoopGivesTheScalarResult) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  expect_scalar_results(ScanKernel::Avx512);
}

// With minimum images (a periodic axis): candidates spread over a box of side 9 whose images are
// the nearer ones about half the time, for every combination of image axes; the vector loop must
// give the scalar loop's result bit for bit.
TEST(PairScan, Avx512LoopWithMinimumImagesGivesTheScalarResult) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  std::mt19937_64 rng(11);
  const double L = 9.0;
  std::uniform_real_distribution<double> pos(0.0, L), vel(-2.0, 2.0), age(0.0, 0.3);
  int contacts = 0, through_image = 0;
  for (int trial = 0; trial < 8000; ++trial) {
    const int images = 1 + trial % 7;
    const std::size_t n = 1 + trial % 29;
    std::vector<Kinematics> kin(n + 1);
    const double now = 1.0;
    for (auto& o : kin) o = Kinematics{pos(rng), pos(rng), pos(rng), now - age(rng), vel(rng), vel(rng), vel(rng), 0.0};
    kin[n] = Kinematics{0.5, 0.5, 0.5, now, 0.3, -0.2, 0.1, 0.0};  // near a corner: images matter
    std::vector<std::uint32_t> cand;
    for (std::uint32_t j = 0; j <= n; ++j) cand.push_back(j);
    std::rotate(cand.begin(), cand.begin() + trial % static_cast<int>(n + 1), cand.end());
    PairScan s{kin[n], now, trial % 2 == 0 ? 1.0 : 0.0, 4.0};
    s.Lx = s.Ly = s.Lz = L;
    s.hx = s.hy = s.hz = 0.5 * L;
    PairScan a = s;
    const auto self = static_cast<std::uint32_t>(n);
    with_scan_images(images,
                     [&]<int kImages>() { scan_pairs_scalar<kImages>(a, kin.data(), cand.data(), cand.size(), self); });
    const PairBest b = scan_pairs_avx512(s, kin.data(), cand.data(), cand.size(), self, images);
    ASSERT_EQ(a.best_j, b.j) << "trial " << trial;
    ASSERT_EQ(a.best_dt, b.dt) << "trial " << trial;
    ASSERT_EQ(a.inv_best, b.inv) << "trial " << trial;
    if (a.best_j >= 0) {
      ++contacts;
      PairScan plain = s;  // the same list without images: a different partner or time means an image won
      scan_pairs_scalar<0>(plain, kin.data(), cand.data(), cand.size(), self);
      through_image += plain.best_j != a.best_j || plain.best_dt != a.best_dt ? 1 : 0;
    }
  }
  EXPECT_GT(contacts, 1000);
  EXPECT_GT(through_image, 300);  // the images were needed: the test can tell a kernel that ignores them
}

}  // namespace
}  // namespace granclock::md
