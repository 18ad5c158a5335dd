#pragma once
// Stable hashes for sweep run ids and derived seeds. Both are fixed forever: changing them would
// rename every run directory of every existing sweep and change every derived seed.
#include <cstdint>
#include <string>
#include <string_view>

namespace granclock::sweep {

// FNV-1a, 64 bit (offset basis 0xcbf29ce484222325, prime 0x100000001b3), over the bytes of text.
[[nodiscard]] std::uint64_t fnv1a64(std::string_view text);
// The SplitMix64 finaliser applied to x + 0x9e3779b97f4a7c15 (the first output of a SplitMix64
// generator whose state is x): a bijection that spreads nearby inputs over all 64 bits.
[[nodiscard]] std::uint64_t splitmix64(std::uint64_t x);
// 16 lower-case hex digits.
[[nodiscard]] std::string hex16(std::uint64_t x);

}  // namespace granclock::sweep
