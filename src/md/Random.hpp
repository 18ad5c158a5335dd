#pragma once
// Counter-based random numbers (Random123 Philox4x64-10): stream s, draw k is a pure function of
// (seed, s, k), so initial conditions do not depend on the order in which they are drawn.
#include <Random123/philox.h>

#include <cmath>
#include <cstdint>
#include <numbers>

namespace granclock::md {

class PhiloxStream {
 public:
  PhiloxStream(std::uint64_t seed, std::uint64_t stream) : key_{{seed, 0x6772616e636c6f63ULL}}, stream_(stream) {}
  std::uint64_t next_u64() {
    if (used_ == 4) {
      r123::Philox4x64::ctr_type ctr{{stream_, block_++, 0, 0}};
      out_ = r123::Philox4x64{}(ctr, key_);
      used_ = 0;
    }
    return out_.v[used_++];
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Standard normal (Box-Muller, both values used).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double rad = std::sqrt(-2.0 * std::log(u1));
    spare_ = rad * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return rad * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  r123::Philox4x64::key_type key_;
  std::uint64_t stream_;
  std::uint64_t block_ = 0;
  r123::Philox4x64::ctr_type out_{};
  int used_ = 4;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace granclock::md
