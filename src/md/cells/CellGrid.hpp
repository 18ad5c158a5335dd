#pragma once
// The cell grid of the neighbour search. Cells are at least one interaction range (sigma) wide, so
// a sphere can only touch spheres in its own and the 26 adjacent cells; sizing them from the range
// (not from the mean occupancy) keeps the dense layer at the floor cheap.
//
// z is unbounded when it is not periodic: the grid covers [0, height) and wraps beyond it (cell
// layer iz is stored at iz mod nz), so a sphere may fly arbitrarily high and two spheres above the
// grid still find each other in adjacent (wrapped) cells; they merely share cells with low ones.
// Each sphere keeps its unwrapped integer cell coordinates, which define its transit planes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace granclock::md {

class CellGrid {
 public:
  CellGrid() = default;
  // extent: box lengths (z: the periodic length, or the covered height when not periodic).
  CellGrid(std::array<double, 3> extent, std::array<bool, 3> periodic, double min_cell, std::size_t particles);

  [[nodiscard]] int cells(int axis) const { return n_[axis]; }
  [[nodiscard]] double cell_size(int axis) const { return a_[axis]; }
  [[nodiscard]] bool periodic(int axis) const { return periodic_[axis]; }
  [[nodiscard]] double extent(int axis) const { return L_[axis]; }
  [[nodiscard]] std::size_t cell_count() const { return head_.size(); }

  // The (unwrapped) cell coordinate holding coordinate q along an axis; clamped into the grid on
  // bounded axes and for z < 0.
  [[nodiscard]] int coordinate(int axis, double q) const {
    int c = static_cast<int>(std::floor(q * inv_a_[axis]));
    if (axis < 2 || periodic_[axis]) {
      if (c < 0) c = 0;
      if (c >= n_[axis]) c = n_[axis] - 1;
    } else if (c < 0) {
      c = 0;
    }
    return c;
  }
  [[nodiscard]] std::uint32_t linear(int cx, int cy, int cz) const {
    int wz = cz % n_[2];
    if (wz < 0) wz += n_[2];
    return linear_wrapped(cx, cy, wz);
  }
  // Linear index of in-range (already wrapped) coordinates.
  [[nodiscard]] std::uint32_t linear_wrapped(int cx, int cy, int wz) const {
    return static_cast<std::uint32_t>((wz * n_[1] + cy) * n_[0] + cx);
  }

  void insert(std::uint32_t i, std::array<int, 3> c) {
    coord_[i] = c;
    const std::uint32_t cell = linear(c[0], c[1], c[2]);
    cell_[i] = cell;
    const std::int32_t h = head_[cell];
    next_[i] = h;
    prev_[i] = -1;
    if (h >= 0) prev_[h] = static_cast<std::int32_t>(i);
    head_[cell] = static_cast<std::int32_t>(i);
  }
  void clear() { std::fill(head_.begin(), head_.end(), -1); }
  void remove(std::uint32_t i) {
    const std::int32_t p = prev_[i], n = next_[i];
    if (p >= 0)
      next_[p] = n;
    else
      head_[cell_[i]] = n;
    if (n >= 0) prev_[n] = p;
  }
  [[nodiscard]] const std::array<int, 3>& coord(std::uint32_t i) const { return coord_[i]; }
  [[nodiscard]] std::uint32_t cell_of(std::uint32_t i) const { return cell_[i]; }
  [[nodiscard]] std::int32_t head(std::uint32_t cell) const { return head_[cell]; }
  [[nodiscard]] std::int32_t next(std::uint32_t i) const { return next_[i]; }

  // The distinct cells adjacent to (and including) cell coordinate c; returns how many were written.
  int neighbourhood(const std::array<int, 3>& c, std::uint32_t out[27]) const;
  // After a transit along axis in direction dir into cell c: the (up to 9) cells that have just
  // come into the neighbourhood, i.e. the layer c[axis] + dir. Returns how many were written.
  int entering_layer(const std::array<int, 3>& c, int axis, int dir, std::uint32_t out[9]) const;
  // Whether the linked lists agree with the per-sphere cells (checker).
  [[nodiscard]] bool lists_consistent(std::size_t particles) const;

 private:
  std::array<int, 3> n_{1, 1, 1};
  std::array<double, 3> a_{1, 1, 1}, inv_a_{1, 1, 1}, L_{1, 1, 1};
  std::array<bool, 3> periodic_{false, false, false};
  std::vector<std::int32_t> head_;
  std::vector<std::int32_t> next_, prev_;
  std::vector<std::uint32_t> cell_;
  std::vector<std::array<int, 3>> coord_;
};

}  // namespace granclock::md
