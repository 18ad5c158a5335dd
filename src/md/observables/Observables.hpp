#pragma once
// The MD observables of docs/MODEL.md §4 beyond the counts: window crossings tallied per wall,
// direction and species, and time-averaged profiles n_i(z), T_i(z) per compartment and species.
// Plain accumulators (no I/O): `granclock md` feeds them, writes them out and checkpoints them,
// so a resumed run continues with the sums of the run that went on.
#include <cstdint>
#include <vector>

#include "md/MdSystem.hpp"

namespace granclock::md {

// Crossings per wall, direction and species. Walls are numbered by their position x = k Lx,
// k = 0 .. K-1 (a ring: k = 0 is also x = K Lx; a line has walls k = 1 .. K-1 only). Direction 0
// is towards +x, 1 towards -x.
struct CrossingTally {
  int K = 0;
  std::vector<std::uint64_t> n;  // [(wall * 2 + direction) * 2 + species]
  std::uint64_t rows = 0;        // crossings recorded (the rows of crossings.csv)

  explicit CrossingTally(int k = 0) : K(k), n(static_cast<std::size_t>(4 * k), 0) {}
  // The wall of a crossing at x (compartment length Lx) and its direction (from -> to).
  void add(const Crossing& c, double Lx);
  [[nodiscard]] std::uint64_t count(int wall, int direction, int species) const {
    return n[(static_cast<std::size_t>(wall) * 2 + static_cast<std::size_t>(direction)) * 2 +
             static_cast<std::size_t>(species)];
  }
  [[nodiscard]] std::uint64_t total(int species) const;
};

// Histograms in z bins of width dz, per compartment and species: the number of sphere centres
// and the sum of m v^2, summed over samples. n_i(z) = count / (samples Omega dz), T_i(z) = sum m v^2
// / (3 count). The bins grow upwards as spheres are seen higher (deterministically).
struct ProfileAccumulator {
  int K = 0;
  double dz = 1.0;
  std::uint64_t samples = 0;
  std::vector<double> count;  // [(bin * K + compartment) * 2 + species]
  std::vector<double> mv2;    // same layout

  ProfileAccumulator() = default;
  ProfileAccumulator(int k, double bin) : K(k), dz(bin) {}
  [[nodiscard]] std::size_t bins() const { return count.size() / (2 * static_cast<std::size_t>(K)); }
  void add_sample(const Simulation& sim);
  [[nodiscard]] double density(std::size_t bin, int compartment, int species, double area) const;
  [[nodiscard]] double temperature(std::size_t bin, int compartment, int species) const;  // NaN if empty
  [[nodiscard]] static std::size_t index(std::size_t bin, int K, int compartment, int species) {
    return (bin * static_cast<std::size_t>(K) + static_cast<std::size_t>(compartment)) * 2 +
           static_cast<std::size_t>(species);
  }
};

}  // namespace granclock::md
