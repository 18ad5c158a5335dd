#include "md/observables/Observables.hpp"

#include <cmath>
#include <limits>

namespace granclock::md {

void CrossingTally::add(const Crossing& c, double Lx) {
  // The crossing lies on the wall at x = k Lx (up to round-off); on a ring x = K Lx is wall 0.
  int wall = static_cast<int>(std::lround(c.x / Lx));
  if (wall >= K) wall -= K;
  if (wall < 0) wall += K;
  // Towards +x: from the compartment below the wall to the one above it (mod K on a ring).
  const int direction = c.to == (c.from + 1) % K && c.from == (wall + K - 1) % K ? 0 : 1;
  ++n[(static_cast<std::size_t>(wall) * 2 + static_cast<std::size_t>(direction)) * 2 +
      static_cast<std::size_t>(c.species)];
  ++rows;
}

std::uint64_t CrossingTally::total(int species) const {
  std::uint64_t s = 0;
  for (auto k = static_cast<std::size_t>(species); k < n.size(); k += 2) s += n[k];
  return s;
}

void ProfileAccumulator::add_sample(const Simulation& sim) {
  for (std::uint32_t i = 0; i < sim.size(); ++i) {
    const Kinematics k = sim.state(i);
    const auto bin = static_cast<std::size_t>(std::max(0.0, std::floor(k.z / dz)));
    if (bin >= bins()) {
      count.resize(index(bin + 1, K, 0, 0), 0.0);
      mv2.resize(count.size(), 0.0);
    }
    const std::size_t at = index(bin, K, sim.compartment(i), sim.species(i));
    count[at] += 1.0;
    mv2[at] += sim.mass(i) * (k.vx * k.vx + k.vy * k.vy + k.vz * k.vz);
  }
  ++samples;
}

double ProfileAccumulator::density(std::size_t bin, int compartment, int species, double area) const {
  if (samples == 0) return 0.0;
  return count[index(bin, K, compartment, species)] / (static_cast<double>(samples) * area * dz);
}

double ProfileAccumulator::temperature(std::size_t bin, int compartment, int species) const {
  const std::size_t at = index(bin, K, compartment, species);
  return count[at] > 0.0 ? mv2[at] / (3.0 * count[at]) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace granclock::md
