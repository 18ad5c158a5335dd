#pragma once
// The cell grid of the neighbour search. Cells are at least one interaction range (sigma) wide, so
// a sphere can only touch spheres in its own and the adjacent cells.
//
// Layers: the grid is a stack of z layers, each a whole number of base layers thick (the base
// layer is the thinnest cell side >= sigma that divides the covered height), and each cut in x and
// y by its *plane*: the base partition (cells >= sigma) or a coarser one whose cells are k base
// cells wide and whose layers are k base layers thick. A driven gas is dense at the floor and
// dilute above; a layer plan (GridPlan.hpp) gives the dense layers small cells and the dilute ones
// large cells, so a sphere far above the floor crosses fewer cell faces per collision. Spheres in
// adjacent layers of different planes are neighbours when their cells come within sigma of each
// other (a symmetric relation, tabulated once per pair of planes).
//
// z is unbounded when it is not periodic: the layers cover [0, height) and beyond that the top
// block (the trailing run of >= 3 layers of the same plane and thickness) repeats (unwrapped layer
// u >= layers() is stored in the top block's layer (u - layers()) mod its length), so a sphere may
// fly arbitrarily high and two spheres above the grid still find each other in adjacent (wrapped)
// cells; they merely share cells with lower ones. Each sphere keeps its unwrapped integer cell
// coordinates (x, y in its layer's plane), which define its transit planes.
//
// Storage: every cell (and an empty ghost cell beyond either end of a bounded x or y) owns one block of 4, 8, 16, ...
// words: its occupant count, then `capacity` slots of sphere indices (no linked lists; count and first slots share a
// cache line, and the three cells of a row of a neighbourhood are adjacent in memory). A neighbour scan first *gathers*
// the occupants of its cells into one buffer by copying whole slot blocks, with no branch per cell (most cells of a
// dilute gas are empty, and a loop per cell would mispredict its exit on every one of them), then loops once over the
// buffer. A cell that overflows doubles the block size of all (rare: a deterministic function of the state).
// The words are 16-bit when the sphere indices fit (up to 65535 spheres), else 32-bit: the blocks are read on every
// scan, at random, and half the bytes is about a third fewer L1 misses in the gathers of a driven layer.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>
#if defined(__x86_64__)
#include <emmintrin.h>
#endif

namespace granclock::md {

class CellGrid {
 public:
  // The most cells one neighbourhood (or one set of entering cells) can name: the layer plan's
  // largest coarsening (GridPlan.hpp) keeps it below this; the constructor checks.
  static constexpr int kMaxCells = 192;
  // Cells named by a neighbour query, and the axes along which minimum images are needed (bit a:
  // a periodic axis along which the cells wrap, or with fewer than 5 cells).
  struct CellSet {
    int n = 0;
    int images = 0;
  };

  CellGrid() = default;
  // extent: box lengths (z: the periodic length, or the covered height when not periodic).
  // layer_factors: the thickness of each layer in base layers (its plane's cells are as many base
  // cells wide); empty = every layer one base layer (a uniform grid). Ignored on a periodic z.
  CellGrid(std::array<double, 3> extent, std::array<bool, 3> periodic, double min_cell, std::size_t particles,
           const std::vector<int>& layer_factors = {}, int x_multiple = 1);

  // x, y: cells of the base plane; z: stored layers.
  [[nodiscard]] int cells(int axis) const { return axis == 2 ? static_cast<int>(layers_.size()) : base_n_[axis]; }
  // Cells along x or y (axis 0, 1) in the plane of (unwrapped) layer l.
  [[nodiscard]] int cells_in(int axis, int l) const { return layer(l).n[axis]; }
  [[nodiscard]] int base_cells(int axis) const { return base_n_[axis]; }
  [[nodiscard]] double base_height() const { return base_z_; }  // thickness of a base layer
  [[nodiscard]] std::size_t planes() const { return planes_.size(); }
  [[nodiscard]] int plane_of(int l) const { return layer(l).plane; }
  [[nodiscard]] int layer_factor(int l) const { return layer(l).factor; }
  [[nodiscard]] bool periodic(int axis) const { return periodic_[axis]; }
  [[nodiscard]] bool any_periodic() const { return periodic_[0] || periodic_[1] || periodic_[2]; }
  [[nodiscard]] double extent(int axis) const { return L_[axis]; }
  [[nodiscard]] std::size_t cell_count() const { return cells_; }
  [[nodiscard]] std::uint32_t capacity() const { return cap_; }

  // The faces of cell c along an axis (unwrapped layer c[2]; above the stored layers the top
  // block's thickness continues), and whether a sphere in it may cross each: always on periodic
  // axes and upwards on the unbounded z; not out of the outer cells of a bounded axis or below z = 0.
  struct Faces {
    double lo, hi;
    bool down, up;
  };
  [[nodiscard]] Faces faces(int axis, const std::array<int, 3>& c) const {
    const int nl = static_cast<int>(layers_.size());
    if (axis == 2) {
      const bool per = periodic_[2];
      if (c[2] < nl) {
        const Layer& s = layers_[static_cast<std::size_t>(c[2])];
        return {s.lo, s.lo + s.h, per || c[2] > 0, true};
      }
      const double lo = top_z_ + (c[2] - nl) * top_h_;
      return {lo, lo + top_h_, true, true};
    }
    const Layer& s = layer(c[2]);
    const double lo = c[axis] * s.a[axis];
    const bool per = periodic_[axis];
    return {lo, lo + s.a[axis], per || c[axis] > 0, per || c[axis] < s.n[axis] - 1};
  }
  [[nodiscard]] double cell_lo(int axis, const std::array<int, 3>& c) const { return faces(axis, c).lo; }
  [[nodiscard]] double cell_hi(int axis, const std::array<int, 3>& c) const { return faces(axis, c).hi; }

  // The (unwrapped) layer holding height z; clamped into the grid for z < 0 (and on a periodic z).
  [[nodiscard]] int layer_at(double z) const {
    if (periodic_[2]) return clamp(static_cast<int>(std::floor(z * inv_base_z_)), static_cast<int>(layers_.size()));
    if (z < top_z_) {
      const int b = static_cast<int>(std::floor(z * inv_base_z_));
      return b <= 0 ? 0 : layer_of_base_[static_cast<std::size_t>(std::min(b, base_layers_ - 1))];
    }
    return static_cast<int>(layers_.size()) + static_cast<int>(std::floor((z - top_z_) * inv_top_h_));
  }
  // The cell coordinate holding q along x or y (axis 0, 1) in the plane of layer l; clamped.
  [[nodiscard]] int coordinate(int axis, double q, int l) const {
    const Plane& p = plane(l);
    return clamp(static_cast<int>(std::floor(q * p.inv_a[axis])), p.n[axis]);
  }
  [[nodiscard]] std::array<int, 3> locate(double x, double y, double z) const {
    const int l = layer_at(z);
    return {coordinate(0, x, l), coordinate(1, y, l), l};
  }
  [[nodiscard]] std::uint32_t linear(const std::array<int, 3>& c) const {
    const Layer& s = layers_[static_cast<std::size_t>(stored(c[2]))];
    return s.base + planes_[static_cast<std::size_t>(s.plane)].index(c[0], c[1]);
  }

  void insert(std::uint32_t i, std::array<int, 3> c) {
    const int st = stored(c[2]);
    const Layer& layer = layers_[static_cast<std::size_t>(st)];
    const std::uint32_t cell = layer.base + planes_[static_cast<std::size_t>(layer.plane)].index(c[0], c[1]);
    const std::uint32_t s = narrow_ ? push(narrow_blocks_, cell, i) : push(wide_blocks_, cell, i);
    member_[i] = Membership{c, cell, s, static_cast<std::uint16_t>(st), static_cast<std::uint16_t>(layer.plane)};
  }
  void remove(std::uint32_t i) {
    const Membership& m = member_[i];
    const std::uint32_t moved = narrow_ ? pop(narrow_blocks_, m.cell, m.slot) : pop(wide_blocks_, m.cell, m.slot);
    member_[moved].slot = m.slot;
  }
  void clear() {
    for (std::size_t c = 0; c < cells_; ++c) {
      if (narrow_) {
        narrow_blocks_[c * stride_] = 0;
      } else {
        wide_blocks_[c * stride_] = 0;
      }
    }
  }

  [[nodiscard]] const std::array<int, 3>& coord(std::uint32_t i) const { return member_[i].coord; }
  [[nodiscard]] int plane_of_sphere(std::uint32_t i) const { return member_[i].plane; }
  // faces(axis, coord(i)), from what sphere i's membership already holds (a transit's hot path).
  [[nodiscard]] Faces faces_of(int axis, std::uint32_t i) const {
    const Membership& m = member_[i];
    if (axis == 2) {
      if (m.coord[2] < static_cast<int>(layers_.size())) {
        const Layer& s = layers_[m.stored];
        return {s.lo, s.lo + s.h, periodic_[2] || m.coord[2] > 0, true};
      }
      return faces(2, m.coord);
    }
    const Plane& p = planes_[m.plane];
    const double lo = m.coord[axis] * p.a[axis];
    const bool per = periodic_[axis];
    return {lo, lo + p.a[axis], per || m.coord[axis] > 0, per || m.coord[axis] < p.n[axis] - 1};
  }
  [[nodiscard]] std::uint32_t cell_of(std::uint32_t i) const { return member_[i].cell; }
  [[nodiscard]] std::uint32_t occupancy(std::uint32_t cell) const {
    return narrow_ ? narrow_blocks_[at(cell)] : wide_blocks_[at(cell)];
  }
  // Occupant s (< occupancy) of a cell.
  [[nodiscard]] std::uint32_t occupant(std::uint32_t cell, std::uint32_t s) const {
    return narrow_ ? narrow_blocks_[at(cell) + 1 + s] : wide_blocks_[at(cell) + 1 + s];
  }
  // Whether the slots are 16-bit (at most 65535 spheres).
  [[nodiscard]] bool narrow_slots() const { return narrow_; }

  // The occupants of the given cells, concatenated into out; returns how many. out must hold
  // gather_bound(nc) entries: slots are copied four at a time (reading into the next block or the
  // padding at the end) and may write up to three entries past the returned count.
  std::size_t gather(const std::uint32_t* cells, int nc, std::uint32_t* out) const {
    return narrow_ ? gather_from(narrow_blocks_.data(), stride_, cells, nc, out)
                   : gather_from(wide_blocks_.data(), stride_, cells, nc, out);
  }
  [[nodiscard]] std::size_t gather_bound(int nc) const { return static_cast<std::size_t>(nc) * cap_ + 4; }

  // The distinct cells adjacent to (and including) cell c. out holds kMaxCells.
  CellSet neighbourhood(const std::array<int, 3>& c, std::uint32_t* out) const;
  // After a transit from cell `from` to cell `to` (one step along `axis`; a z step into a layer of
  // another plane re-locates x and y): the cells of the new neighbourhood that were not in the old
  // one. out holds kMaxCells.
  CellSet entering(const std::array<int, 3>& from, const std::array<int, 3>& to, int axis, int dir,
                   std::uint32_t* out) const;
  // Whether the slot blocks agree with the per-sphere cells (checker).
  [[nodiscard]] bool lists_consistent(std::size_t particles) const;

 private:
  struct Plane {
    std::array<int, 2> n{1, 1};
    std::array<double, 2> a{1, 1}, inv_a{1, 1};
    std::array<std::int32_t, 27> offset27{};               // regular neighbourhood, in scan order
    std::array<std::array<std::int32_t, 9>, 6> offset9{};  // regular entering layers, [2 axis + (dir > 0)]
    int images = 0;  // bit a: periodic axis a with fewer than 5 cells (images even without wrapping)
    // A bounded axis has an empty ghost cell at either end, so that its outer cells take the
    // regular (fixed offset) path too; a layer stores row * rows cells.
    std::array<int, 2> pad{0, 0};
    int row = 1;
    std::uint32_t size = 1;
    [[nodiscard]] std::uint32_t index(int cx, int cy) const {
      return static_cast<std::uint32_t>((cy + pad[1]) * row + cx + pad[0]);
    }
  };
  static constexpr std::uint8_t kAbsent = 0, kSame = 1, kOther = 2;
  struct Layer {
    double lo = 0.0;
    double h = 1.0;          // thickness (factor base layers)
    std::uint32_t base = 0;  // linear index of its first cell
    int plane = 0;
    int factor = 1;  // thickness in base layers
    // The layers below, itself, above: kAbsent (below the floor), kSame (stored next to it, same
    // plane: fixed offsets) or kOther (another plane, or wrapped storage: the reach tables).
    std::array<std::uint8_t, 3> around{kAbsent, kSame, kAbsent};
    bool offsets = false;               // `around` applies (not a periodic z's wrapping layer)
    bool regular = false;               // all three kSame
    std::array<int, 2> n{1, 1};         // its plane's cells and cell sides along x and y (copied:
    std::array<double, 2> a{1.0, 1.0};  // a transit reads them, not the plane)
  };
  // Cells along one axis of plane q within reach of cell c of plane p: c-1..c+1 in the same plane
  // (cut or wrapped), else every cell whose gap to it is below the interaction range (built for
  // p < q and transposed for q > p, so that the relation is symmetric whatever the round-off).
  // `images`: one of them is a periodic image, or the axis is periodic with fewer than 5 cells.
  static constexpr int kMaxReach = 10;
  struct Reach {
    std::array<std::int16_t, kMaxReach> v{};
    std::uint8_t n = 0;
    std::uint8_t images = 0;
  };
  static int clamp(int c, int n) { return c < 0 ? 0 : (c >= n ? n - 1 : c); }
  [[nodiscard]] int stored(int l) const {
    const int nl = static_cast<int>(layers_.size());
    if (l < nl) return l;
    return top_first_ + (l - nl) % (nl - top_first_);
  }
  [[nodiscard]] const Reach& reach_gain(int axis, int l, int c, int dir, int lq) const {
    const std::size_t np = planes_.size();
    return reach_gain_[(static_cast<std::size_t>(axis) * np + static_cast<std::size_t>(plane_of(l))) * np +
                       static_cast<std::size_t>(plane_of(lq))][2 * static_cast<std::size_t>(c) + (dir > 0 ? 1 : 0)];
  }
  [[nodiscard]] const Layer& layer(int l) const { return layers_[static_cast<std::size_t>(stored(l))]; }
  [[nodiscard]] const Plane& plane(int l) const { return planes_[static_cast<std::size_t>(layer(l).plane)]; }
  [[nodiscard]] double layer_lo(int l) const {
    const int nl = static_cast<int>(layers_.size());
    if (l < nl) return layers_[static_cast<std::size_t>(l)].lo;
    return top_z_ + (l - nl) * top_h_;
  }
  [[nodiscard]] static bool interior_xy(const Plane& p, const std::array<int, 3>& c) {
    return (p.pad[0] != 0 || (c[0] >= 1 && c[0] <= p.n[0] - 2)) && (p.pad[1] != 0 || (c[1] >= 1 && c[1] <= p.n[1] - 2));
  }
  // The layers around unwrapped layer l that exist: written as unwrapped labels (periodic z: in
  // range); returns how many.
  int layers_around(int l, int out[3], bool& wrapped) const;
  // The cells along axis (0, 1) of the plane of layer lq within reach of coordinate c of the plane
  // of layer lp.
  [[nodiscard]] const Reach& reach(int axis, int lp, int c, int lq) const {
    const std::size_t np = planes_.size();
    return reach_[(static_cast<std::size_t>(axis) * np + static_cast<std::size_t>(plane_of(lp))) * np +
                  static_cast<std::size_t>(plane_of(lq))][static_cast<std::size_t>(c)];
  }
  CellSet neighbourhood_general(const std::array<int, 3>& c, std::uint32_t* out) const;
  // Appends the cells xs x ys (y outer) of layer l.
  void emit_reach(int l, const Reach& xs, const Reach& ys, std::uint32_t* out, CellSet& set) const;
  CellSet entering_general(const std::array<int, 3>& from, const std::array<int, 3>& to, int axis, int dir,
                           std::uint32_t* out) const;
  void build_reach(double sigma);
  // The plane of n[0] x n[1] cells over the x-y extent: cell sides, padding, neighbour offsets.
  [[nodiscard]] Plane make_plane(std::array<int, 2> m) const;
  int plane_for(int factor, int x_multiple);  // the plane of layers of this factor (made once)
  void stack_layers(const std::vector<int>& factors, int x_multiple);
  void classify_layers();  // each layer's neighbours along z: same plane, another, or none
  // Slot blocks of either width: add sphere i to a cell (returns its slot), take the occupant of a
  // slot out (the last occupant fills the hole; returns it, i itself when it was last).
  template <class Word>
  std::uint32_t push(std::vector<Word>& blocks, std::uint32_t cell, std::uint32_t i) {
    if (blocks[at(cell)] == cap_) grow(blocks);
    Word* b = &blocks[at(cell)];
    const std::uint32_t s = b[0]++;
    b[1 + s] = static_cast<Word>(i);
    return s;
  }
  template <class Word>
  std::uint32_t pop(std::vector<Word>& blocks, std::uint32_t cell, std::uint32_t slot) {
    Word* b = &blocks[at(cell)];
    const std::uint32_t last = --b[0];
    const Word moved = b[1 + last];
    b[1 + slot] = moved;
    return moved;
  }
  template <class Word>
  void grow(std::vector<Word>& blocks);
  [[nodiscard]] std::size_t at(std::uint32_t cell) const { return static_cast<std::size_t>(cell) * stride_; }
  // Four slots into four indices (the 16-bit ones widened).
  static void copy4(const std::uint32_t* from, std::uint32_t* to) { std::memcpy(to, from, 4 * sizeof(std::uint32_t)); }
  static void copy4(const std::uint16_t* from, std::uint32_t* to) {
#if defined(__x86_64__)
    const __m128i v = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(from));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(to), _mm_unpacklo_epi16(v, _mm_setzero_si128()));
#else
    for (int k = 0; k < 4; ++k) to[k] = from[k];
#endif
  }
  template <class Word>
  static std::size_t gather_from(const Word* blocks, std::size_t stride, const std::uint32_t* cells, int nc,
                                 std::uint32_t* out) {
    std::size_t w = 0;
    for (int k = 0; k < nc; ++k) {
      const Word* b = blocks + cells[k] * stride;
      const std::uint32_t m = b[0];
      copy4(b + 1, out + w);  // the common case: at most 3 occupants
      for (std::uint32_t s = 4; s < m; s += 4) copy4(b + 1 + s, out + w + s);
      w += m;
    }
    return w;
  }

  std::array<double, 3> L_{1, 1, 1};
  std::array<bool, 3> periodic_{false, false, false};
  std::array<int, 2> base_n_{1, 1};
  double base_z_ = 1.0, inv_base_z_ = 1.0;
  int base_layers_ = 1;             // base layers covered by the stored layers (below top_z_)
  std::vector<int> layer_of_base_;  // stored layer of each base layer
  double top_z_ = 0.0;              // top of the stored layers
  double top_h_ = 1.0, inv_top_h_ = 1.0;
  int top_first_ = 0;  // first stored layer of the repeating top block
  std::vector<Plane> planes_;
  std::vector<Layer> layers_;
  std::vector<std::vector<Reach>> reach_;  // [(axis * planes + p) * planes + q][c]
  // What a step along the axis adds: reach(c) minus reach(c - dir), [same index][2 c + (dir > 0)].
  std::vector<std::vector<Reach>> reach_gain_;
  int z_images_ = 0;  // 4 on a periodic z of fewer than 5 layers
  std::size_t cells_ = 0;
  std::uint32_t stride_ = 4;  // words per cell block: a power of two, at least 4
  std::uint32_t cap_ = 3;     // slots per cell: stride_ - 1
  // [cell * stride_]: count, then cap_ slots; padded by 4 words. One of the two is used.
  bool narrow_ = true;
  std::vector<std::uint16_t> narrow_blocks_;
  std::vector<std::uint32_t> wide_blocks_;
  struct Membership {
    std::array<int, 3> coord;  // unwrapped cell coordinates (they define the transit planes)
    std::uint32_t cell;        // linear (wrapped) cell
    std::uint32_t slot;        // slot within the cell's block
    std::uint16_t stored;      // stored layer
    std::uint16_t plane;       // its plane
  };
  std::vector<Membership> member_;  // per sphere
};

}  // namespace granclock::md
