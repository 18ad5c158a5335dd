#include "md/cells/GridPlan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace granclock::md {

double cell_cost(int k, double n, const GridPlanShape& s) {
  const double a = k * s.base_height;
  const double phi = std::min(0.55, n * std::numbers::pi * s.sigma * s.sigma * s.sigma / 6.0);
  const double chi = (1.0 - 0.5 * phi) / ((1.0 - phi) * (1.0 - phi) * (1.0 - phi));  // Carnahan-Starling
  const double inv_lambda = std::numbers::sqrt2 * std::numbers::pi * n * s.sigma * s.sigma * chi;
  return 1.5 * s.rho / a + 13.5 * n * a * a + 54.0 * n * a * a * a * inv_lambda;
}

int best_factor(double n, const GridPlanShape& s) {
  int best = 1;
  for (int k = 2; k <= s.max_factor; k *= 2)
    if (cell_cost(k, n, s) < s.coarsen_below * cell_cost(best, n, s)) best = k;
  return best;
}

std::vector<int> plan_layers(const std::vector<double>& heights, const GridPlanShape& s,
                             const std::vector<int>& compartment) {
  // Spheres per base layer in the densest compartment, as if that compartment covered the floor.
  const auto K = static_cast<std::size_t>(std::max(1, s.compartments));
  const std::size_t layers = static_cast<std::size_t>(std::max(1, s.base_layers));
  std::vector<double> per(layers * K, 0.0);
  for (std::size_t i = 0; i < heights.size(); ++i) {
    const double b = std::floor(heights[i] / s.base_height);
    const std::size_t c = compartment.empty() ? 0 : std::min(K - 1, static_cast<std::size_t>(compartment[i]));
    if (b >= 0.0 && b < static_cast<double>(layers)) per[static_cast<std::size_t>(b) * K + c] += 1.0;
  }
  std::vector<double> count(layers, 0.0);
  for (std::size_t b = 0; b < layers; ++b)
    for (std::size_t c = 0; c < K; ++c) count[b] = std::max(count[b], static_cast<double>(K) * per[b * K + c]);
  int top = 1;  // the largest power of two <= max_factor
  while (2 * top <= s.max_factor) top *= 2;
  std::vector<int> factors;
  const int nb = static_cast<int>(count.size());
  for (int b = 0; b < nb;) {
    const int below = factors.empty() ? 0 : factors.back();
    const int hi = below == 0 ? top : std::min(top, 2 * below), lo = std::max(1, below / 2);
    int k = hi;               // the last layer may reach above the covered height
    for (; k > lo; k /= 2) {  // the thickest layer whose densest base layer still asks for cells that large
      double c = 0.0;
      for (int j = b; j < std::min(b + k, nb); ++j) c = std::max(c, count[static_cast<std::size_t>(j)]);
      if (best_factor(c / (s.area * s.base_height), s) >= k) break;
    }
    factors.push_back(k);
    b += k;
  }
  return factors;
}

}  // namespace granclock::md
