#include "flux/CompartmentGraph.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/ConfigKeys.hpp"

namespace granclock::flux {

CompartmentGraph::CompartmentGraph(int K, bool cyclic) : K_(K), cyclic_(cyclic), degree_(K > 0 ? K : 0, 0) {
  // cell.K = 1 is an MD probe (a compartment whose window opens onto itself): no exchange to model.
  if (K < 2)
    throw ConfigError(fmt::format(
        "config key 'cell.K': the flux model needs two compartments or more (got {}; allowed: [2, 1000])", K));
  const int n = cyclic ? K : K - 1;
  for (int k = 0; k < n; ++k) {
    windows_.push_back({k, (k + 1) % K});
    ++degree_[k];
    ++degree_[(k + 1) % K];
  }
}

std::vector<double> CompartmentGraph::laplacian_eigenvalues() const {
  std::vector<double> ev(K_);
  for (int j = 0; j < K_; ++j)
    ev[j] = cyclic_ ? 2 - 2 * std::cos(2 * std::numbers::pi * j / K_) : 2 - 2 * std::cos(std::numbers::pi * j / K_);
  return ev;
}

}  // namespace granclock::flux
