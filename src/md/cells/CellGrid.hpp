#pragma once
// The cell grid of the neighbour search. Cells are at least one interaction range (sigma) wide, so
// a sphere can only touch spheres in its own and the 26 adjacent cells; sizing them from the range
// (not from the mean occupancy) keeps the dense layer at the floor cheap.
//
// z is unbounded when it is not periodic: the grid covers [0, height) and wraps beyond it (cell
// layer iz is stored at iz mod nz), so a sphere may fly arbitrarily high and two spheres above the
// grid still find each other in adjacent (wrapped) cells; they merely share cells with low ones.
// Each sphere keeps its unwrapped integer cell coordinates, which define its transit planes.
//
// Storage: every cell owns one block of 4, 8, 16, ... words: its occupant count, then `capacity`
// slots of sphere indices (no linked lists; count and first slots share a cache line, and the
// three cells of a row of a neighbourhood are adjacent in memory). A neighbour scan first
// *gathers* the occupants of its cells into one buffer by copying whole slot blocks, with no
// branch per cell (most cells of a dilute gas are empty, and a loop per cell would mispredict its
// exit on every one of them), then loops once over the buffer. A cell that overflows doubles the
// block size of all (rare: a deterministic function of the state).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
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
  [[nodiscard]] bool any_periodic() const { return periodic_[0] || periodic_[1] || periodic_[2]; }
  [[nodiscard]] double extent(int axis) const { return L_[axis]; }
  [[nodiscard]] std::size_t cell_count() const { return cells_; }
  [[nodiscard]] std::uint32_t capacity() const { return cap_; }

  // Whether a sphere in (unwrapped) layer c may cross into layer c + dir: always on periodic axes
  // and upwards on the unbounded z; not out of the outer cells of a bounded axis or below z = 0.
  [[nodiscard]] bool can_leave(int axis, int c, int dir) const {
    if (periodic_[axis]) return true;
    if (dir < 0) return c > 0;
    return axis == 2 || c < n_[axis] - 1;
  }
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
    int wz = cz < n_[2] ? cz : cz % n_[2];
    if (wz < 0) wz += n_[2];
    return linear_wrapped(cx, cy, wz);
  }
  // Linear index of in-range (already wrapped) coordinates.
  [[nodiscard]] std::uint32_t linear_wrapped(int cx, int cy, int wz) const {
    return static_cast<std::uint32_t>((wz * n_[1] + cy) * n_[0] + cx);
  }

  void insert(std::uint32_t i, std::array<int, 3> c) {
    const std::uint32_t cell = linear(c[0], c[1], c[2]);
    if (block(cell)[0] == cap_) grow();
    std::uint32_t* b = block(cell);
    const std::uint32_t s = b[0]++;
    b[1 + s] = i;
    member_[i] = Membership{c, cell, s};
  }
  void remove(std::uint32_t i) {
    const Membership& m = member_[i];
    std::uint32_t* b = block(m.cell);
    const std::uint32_t last = --b[0];
    const std::uint32_t moved = b[1 + last];
    b[1 + m.slot] = moved;  // the last occupant fills the hole (moved == i when i was last)
    member_[moved].slot = m.slot;
  }
  void clear() {
    for (std::size_t c = 0; c < cells_; ++c) blocks_[c * stride_] = 0;
  }

  [[nodiscard]] const std::array<int, 3>& coord(std::uint32_t i) const { return member_[i].coord; }
  [[nodiscard]] std::uint32_t cell_of(std::uint32_t i) const { return member_[i].cell; }
  [[nodiscard]] std::uint32_t occupancy(std::uint32_t cell) const { return block(cell)[0]; }
  [[nodiscard]] const std::uint32_t* occupants(std::uint32_t cell) const { return block(cell) + 1; }

  // The occupants of the given cells, concatenated into out; returns how many. out must hold
  // gather_bound(nc) entries: slots are copied four at a time (reading into the next block or the
  // padding at the end) and may write up to three entries past the returned count.
  std::size_t gather(const std::uint32_t* cells, int nc, std::uint32_t* out) const {
    // Locals: stores through `out` could alias the members, which would be reloaded per cell.
    const std::uint32_t* const blocks = blocks_.data();
    const std::size_t stride = stride_;
    std::size_t w = 0;
    for (int k = 0; k < nc; ++k) {
      const std::uint32_t* b = blocks + cells[k] * stride;
      const std::uint32_t m = b[0];
      std::memcpy(out + w, b + 1, 4 * sizeof(std::uint32_t));  // the common case: at most 3 occupants
      for (std::uint32_t s = 4; s < m; s += 4) std::memcpy(out + w + s, b + 1 + s, 4 * sizeof(std::uint32_t));
      w += m;
    }
    return w;
  }
  [[nodiscard]] std::size_t gather_bound(int nc) const { return static_cast<std::size_t>(nc) * cap_ + 4; }

  // The distinct cells adjacent to (and including) cell coordinate c; returns how many were written.
  int neighbourhood(const std::array<int, 3>& c, std::uint32_t out[27]) const;
  // After a transit along axis in direction dir into cell c: the (up to 9) cells that have just
  // come into the neighbourhood, i.e. the layer c[axis] + dir. Returns how many were written.
  int entering_layer(const std::array<int, 3>& c, int axis, int dir, std::uint32_t out[9]) const;
  // Whether the slot blocks agree with the per-sphere cells (checker).
  [[nodiscard]] bool lists_consistent(std::size_t particles) const;

 private:
  // Cells whose 27 neighbours need no wrapping or cutting: their neighbourhoods are fixed offsets.
  [[nodiscard]] bool interior(const std::array<int, 3>& c) const {
    return c[0] >= 1 && c[0] <= n_[0] - 2 && c[1] >= 1 && c[1] <= n_[1] - 2 && c[2] >= 1 && c[2] <= n_[2] - 2;
  }
  // Bottom layer of a non-periodic z (the floor of the cell, where a driven gas is densest): the
  // 18 neighbours of layers 0 and 1 are fixed offsets too when x and y are interior.
  [[nodiscard]] bool interior_floor(const std::array<int, 3>& c) const {
    return c[2] == 0 && !periodic_[2] && n_[2] >= 2 && c[0] >= 1 && c[0] <= n_[0] - 2 && c[1] >= 1 && c[1] <= n_[1] - 2;
  }
  int neighbourhood_general(const std::array<int, 3>& c, std::uint32_t out[27]) const;
  int entering_layer_general(const std::array<int, 3>& c, int axis, int dir, std::uint32_t out[9]) const;
  void grow();
  [[nodiscard]] std::uint32_t* block(std::uint32_t cell) { return &blocks_[static_cast<std::size_t>(cell) * stride_]; }
  [[nodiscard]] const std::uint32_t* block(std::uint32_t cell) const {
    return &blocks_[static_cast<std::size_t>(cell) * stride_];
  }

  std::array<int, 3> n_{1, 1, 1};
  std::array<double, 3> a_{1, 1, 1}, inv_a_{1, 1, 1}, L_{1, 1, 1};
  std::array<bool, 3> periodic_{false, false, false};
  std::size_t cells_ = 0;
  std::uint32_t stride_ = 4;           // words per cell block: a power of two, at least 4
  std::uint32_t cap_ = 3;              // slots per cell: stride_ - 1
  std::vector<std::uint32_t> blocks_;  // [cell * stride_]: count, then cap_ slots; padded by 4 words
  struct Membership {
    std::array<int, 3> coord;  // unwrapped cell coordinates (they define the transit planes)
    std::uint32_t cell;        // linear (wrapped) cell
    std::uint32_t slot;        // slot within the cell's block
  };
  std::vector<Membership> member_;                        // per sphere
  std::array<std::int32_t, 27> offset27_{};               // interior neighbourhood, in scan order
  std::array<std::array<std::int32_t, 9>, 6> offset9_{};  // interior entering layers, [2 axis + (dir > 0)]
};

}  // namespace granclock::md
