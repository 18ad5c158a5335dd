#pragma once
// Shared by the event-queue tests: the brute-force minimum every queue must agree with.
#include <utility>
#include <vector>

namespace granclock::md::testing {

// Earliest key and its index; ties go to the lower index (the engine's tie rule).
inline std::pair<std::size_t, double> brute_min(const std::vector<double>& t) {
  std::size_t w = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] < t[w]) w = i;  // strict: the lower index wins ties
  return {w, t[w]};
}

}  // namespace granclock::md::testing
