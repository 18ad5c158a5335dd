#include "md/cells/CellGrid.hpp"

#include <algorithm>
#include <stdexcept>

namespace granclock::md {

CellGrid::CellGrid(std::array<double, 3> extent, std::array<bool, 3> periodic, double min_cell, std::size_t particles)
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
  cells_ = total;
  blocks_.assign(total * stride_ + 4, 0);
  member_.assign(particles, Membership{{0, 0, 0}, 0, 0});
  const std::int32_t sx = 1, sy = n_[0], sz = n_[0] * n_[1];
  int k = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) offset27_[k++] = dz * sz + dy * sy + dx * sx;
  }
  const std::array<std::int32_t, 3> stride{sx, sy, sz};
  for (int axis = 0; axis < 3; ++axis) {
    for (int up = 0; up < 2; ++up) {
      // Layer at +-1 along `axis` (relative to the new cell), the 3 x 3 cells of the other two axes
      // in the order of the general path (z outer, x inner).
      const int dir = up != 0 ? 1 : -1;
      int m = 0;
      for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const std::array<int, 3> d{dx, dy, dz};
            if (d[axis] != dir) continue;
            offset9_[2 * axis + up][m++] = d[0] * stride[0] + d[1] * stride[1] + d[2] * stride[2];
          }
        }
      }
    }
  }
}

void CellGrid::grow() {
  const std::uint32_t stride = 2 * stride_;
  std::vector<std::uint32_t> blocks(cells_ * stride + 4, 0);
  for (std::size_t c = 0; c < cells_; ++c)
    std::copy_n(&blocks_[c * stride_], 1 + blocks_[c * stride_], &blocks[c * stride]);
  blocks_.swap(blocks);
  stride_ = stride;
  cap_ = stride - 1;
}

namespace {
// Coordinates c-1, c, c+1 along one axis, wrapped (periodic or the unbounded, wrapped z) or cut at
// the grid's ends. Returns how many.
inline int axis_neighbours(int c, int n, bool periodic, bool wrap, int out[3]) {
  int k = 0;
  for (int x = c - 1; x <= c + 1; ++x) {
    if (periodic) {
      out[k++] = x < 0 ? x + n : (x >= n ? x - n : x);
    } else if (wrap) {
      if (x >= 0) out[k++] = x % n;
    } else if (x >= 0 && x < n) {
      out[k++] = x;
    }
  }
  return k;
}
}  // namespace

int CellGrid::neighbourhood(const std::array<int, 3>& c, std::uint32_t out[27]) const {
  if (interior(c)) {
    const auto base = static_cast<std::int32_t>(linear_wrapped(c[0], c[1], c[2]));
    for (int k = 0; k < 27; ++k) out[k] = static_cast<std::uint32_t>(base + offset27_[k]);
    return 27;
  }
  if (interior_floor(c)) {  // the dz = 0, +1 part of the offsets, in the same order
    const auto base = static_cast<std::int32_t>(linear_wrapped(c[0], c[1], 0));
    for (int k = 0; k < 18; ++k) out[k] = static_cast<std::uint32_t>(base + offset27_[9 + k]);
    return 18;
  }
  return neighbourhood_general(c, out);
}

int CellGrid::neighbourhood_general(const std::array<int, 3>& c, std::uint32_t out[27]) const {
  int xs[3], ys[3], zs[3];
  const int nx = axis_neighbours(c[0], n_[0], periodic_[0], false, xs);
  const int ny = axis_neighbours(c[1], n_[1], periodic_[1], false, ys);
  const int nz = axis_neighbours(c[2], n_[2], periodic_[2], !periodic_[2], zs);
  int k = 0;
  for (int iz = 0; iz < nz; ++iz) {
    for (int iy = 0; iy < ny; ++iy) {
      const std::uint32_t row = linear_wrapped(0, ys[iy], zs[iz]);
      for (int ix = 0; ix < nx; ++ix) out[k++] = row + static_cast<std::uint32_t>(xs[ix]);
    }
  }
  return k;
}

int CellGrid::entering_layer(const std::array<int, 3>& c, int axis, int dir, std::uint32_t out[9]) const {
  if (interior(c)) {
    const auto base = static_cast<std::int32_t>(linear_wrapped(c[0], c[1], c[2]));
    const auto& off = offset9_[2 * axis + (dir > 0 ? 1 : 0)];
    for (int k = 0; k < 9; ++k) out[k] = static_cast<std::uint32_t>(base + off[k]);
    return 9;
  }
  if (interior_floor(c)) {    // the floor layer: nothing below it; x, y transits see 6 cells
    if (axis == 2) return 0;  // arrived from above: the layer below the floor does not exist
    const auto base = static_cast<std::int32_t>(linear_wrapped(c[0], c[1], 0));
    const auto& off = offset9_[2 * axis + (dir > 0 ? 1 : 0)];
    for (int k = 0; k < 6; ++k) out[k] = static_cast<std::uint32_t>(base + off[3 + k]);  // the dz = 0, +1 rows
    return 6;
  }
  return entering_layer_general(c, axis, dir, out);
}

int CellGrid::entering_layer_general(const std::array<int, 3>& c, int axis, int dir, std::uint32_t out[9]) const {
  // Per axis the wrapped coordinates of the layer: {c + dir} along `axis`, {c - 1, c, c + 1} on the
  // others (cut at the ends of bounded axes, wrapped on periodic ones and on the unbounded z).
  int vals[3][3], count[3];
  for (int a = 0; a < 3; ++a) {
    const int n = n_[a];
    const bool wrap = periodic_[a] || a == 2;
    int k = 0;
    const int from = a == axis ? c[a] + dir : c[a] - 1, to = a == axis ? c[a] + dir : c[a] + 1;
    for (int x = from; x <= to; ++x) {
      if (periodic_[a]) {
        vals[a][k++] = x < 0 ? x + n : (x >= n ? x - n : x);
      } else if (wrap) {  // unbounded z: layers below 0 do not exist, above the grid they wrap
        if (x >= 0) vals[a][k++] = x < n ? x : x % n;
      } else if (x >= 0 && x < n) {
        vals[a][k++] = x;
      }
    }
    count[a] = k;
  }
  int k = 0;
  for (int iz = 0; iz < count[2]; ++iz) {
    for (int iy = 0; iy < count[1]; ++iy) {
      const std::uint32_t row = linear_wrapped(0, vals[1][iy], vals[2][iz]);
      for (int ix = 0; ix < count[0]; ++ix) out[k++] = row + static_cast<std::uint32_t>(vals[0][ix]);
    }
  }
  return k;
}

bool CellGrid::lists_consistent(std::size_t particles) const {
  std::vector<char> seen(particles, 0);
  for (std::uint32_t cell = 0; cell < cells_; ++cell) {
    if (occupancy(cell) > cap_) return false;
    for (std::uint32_t s = 0; s < occupancy(cell); ++s) {
      const std::uint32_t i = occupants(cell)[s];
      if (i >= particles || seen[i] || member_[i].cell != cell || member_[i].slot != s) return false;
      seen[i] = 1;
    }
  }
  return std::all_of(seen.begin(), seen.end(), [](char s) { return s != 0; });
}

}  // namespace granclock::md
