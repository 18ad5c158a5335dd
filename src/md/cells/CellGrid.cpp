#include "md/cells/CellGrid.hpp"

#include <algorithm>
#include <stdexcept>

namespace granclock::md {

CellGrid::CellGrid(std::array<double, 3> extent, std::array<bool, 3> periodic, double min_cell,
                   std::size_t particles)
    : L_(extent), periodic_(periodic) {
  std::size_t total = 1;
  for (int d = 0; d < 3; ++d) {
    n_[d] = std::max(1, static_cast<int>(std::floor(extent[d] / min_cell)));
    // Periodic axes and the wrapped z need three distinct layers so that the 27 neighbours of a
    // cell are distinct and the minimum image is unique.
    if ((periodic[d] || d == 2) && n_[d] < 3) {
      if (periodic[d]) throw std::invalid_argument("periodic box shorter than three sphere diameters");
      n_[d] = 3;
    }
    a_[d] = periodic[d] || d < 2 ? extent[d] / n_[d] : min_cell;
    if (d == 2 && !periodic[d]) a_[d] = std::max(min_cell, extent[d] / n_[d]);
    inv_a_[d] = 1.0 / a_[d];
    total *= static_cast<std::size_t>(n_[d]);
  }
  head_.assign(total, -1);
  next_.assign(particles, -1);
  prev_.assign(particles, -1);
  cell_.assign(particles, 0);
  coord_.assign(particles, {0, 0, 0});
}

int CellGrid::neighbourhood(const std::array<int, 3>& c, std::uint32_t out[27]) const {
  int xs[3], ys[3], zs[3];
  int nx = 0, ny = 0, nz = 0;
  for (int d = -1; d <= 1; ++d) {
    int x = c[0] + d;
    if (periodic_[0]) x = (x + n_[0]) % n_[0];
    if (x >= 0 && x < n_[0]) xs[nx++] = x;
    int y = c[1] + d;
    if (periodic_[1]) y = (y + n_[1]) % n_[1];
    if (y >= 0 && y < n_[1]) ys[ny++] = y;
    int z = c[2] + d;
    if (periodic_[2]) z = (z + n_[2]) % n_[2];
    if (z >= 0 && (!periodic_[2] || z < n_[2])) zs[nz++] = z;  // unbounded z wraps in linear()
  }
  int k = 0;
  for (int iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix) out[k++] = linear(xs[ix], ys[iy], zs[iz]);
  return k;
}

bool CellGrid::lists_consistent(std::size_t particles) const {
  std::vector<char> seen(particles, 0);
  for (std::uint32_t cell = 0; cell < head_.size(); ++cell)
    for (std::int32_t i = head_[cell]; i >= 0; i = next_[i]) {
      if (static_cast<std::size_t>(i) >= particles || seen[i] || cell_[i] != cell) return false;
      seen[i] = 1;
    }
  return std::all_of(seen.begin(), seen.end(), [](char s) { return s != 0; });
}

}  // namespace granclock::md
