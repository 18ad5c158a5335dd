#include "md/cells/CellGrid.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace granclock::md {

namespace {

// n rounded down to a multiple of x_multiple, then up to at_least.
int aligned_x(int n, int at_least, int x_multiple) {
  const int m = (n / x_multiple) * x_multiple;
  return m >= at_least ? m : ((at_least + x_multiple - 1) / x_multiple) * x_multiple;
}

}  // namespace

CellGrid::CellGrid(std::array<double, 3> extent, std::array<bool, 3> periodic, double min_cell, std::size_t particles,
                   const std::vector<int>& layer_factors, int x_multiple)
    : L_(extent), periodic_(periodic) {
  if (x_multiple < 1) throw std::invalid_argument("cell grid: x_multiple must be at least 1");
  // Cells along x come in whole multiples of x_multiple, so that every compartment boundary is a
  // cell face in every plane (a change of compartment is a cell transit).
  std::array<int, 3> n{};
  for (int d = 0; d < 3; ++d) {
    n[d] = std::max(1, static_cast<int>(std::floor(extent[d] / min_cell)));
    if (d == 0) {
      if (n[0] < x_multiple)
        throw std::invalid_argument("cell grid: a compartment is narrower than one cell (sigma or md.cell_size)");
      n[0] = aligned_x(n[0], 1, x_multiple);
    }
    // Periodic axes and the wrapped z need three distinct layers so that the neighbours of a cell
    // are distinct and the minimum image is unique.
    if ((periodic[d] || d == 2) && n[d] < 3) {
      if (periodic[d]) throw std::invalid_argument("periodic box shorter than three sphere diameters");
      n[d] = 3;
    }
  }
  base_n_ = {n[0], n[1]};
  base_z_ = periodic[2] ? extent[2] / n[2] : std::max(min_cell, extent[2] / n[2]);
  inv_base_z_ = 1.0 / base_z_;

  std::vector<int> factors =
      periodic[2] || layer_factors.empty() ? std::vector<int>(static_cast<std::size_t>(n[2]), 1) : layer_factors;
  for (int f : factors)
    if (f < 1 || f > 16) throw std::invalid_argument("cell grid: layer factors must lie in [1, 16]");
  // The top block repeats above the grid; it needs three layers for distinct neighbourhoods.
  while (true) {
    const auto run = std::find_if(factors.rbegin(), factors.rend(), [&](int f) { return f != factors.back(); });
    if (run - factors.rbegin() >= 3) break;
    factors.push_back(factors.back());
  }

  stack_layers(factors, x_multiple);
  classify_layers();
  const int nl = static_cast<int>(layers_.size());
  z_images_ = periodic[2] && nl < 5 ? 4 : 0;
  narrow_ = particles <= 0xFFFF;
  if (narrow_) {
    narrow_blocks_.assign(cells_ * stride_ + 4, 0);
  } else {
    wide_blocks_.assign(cells_ * stride_ + 4, 0);
  }
  if (layers_.size() > 65535 || planes_.size() > 65535) throw std::invalid_argument("cell grid: too many layers");
  member_.assign(particles, Membership{{0, 0, 0}, 0, 0, 0, 0});
  build_reach(min_cell);
}

CellGrid::Plane CellGrid::make_plane(std::array<int, 2> m) const {
  Plane pl;
  pl.n = m;
  for (int a = 0; a < 2; ++a) {
    pl.a[a] = L_[a] / m[a];
    pl.inv_a[a] = 1.0 / pl.a[a];
  }
  for (int a = 0; a < 2; ++a) pl.pad[a] = periodic_[a] ? 0 : 1;
  pl.row = m[0] + 2 * pl.pad[0];
  pl.size = static_cast<std::uint32_t>(pl.row * (m[1] + 2 * pl.pad[1]));
  const std::int32_t sx = 1, sy = pl.row, sz = static_cast<std::int32_t>(pl.size);
  int k27 = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) pl.offset27[static_cast<std::size_t>(k27++)] = dz * sz + dy * sy + dx * sx;
  }
  const std::array<std::int32_t, 3> stride{sx, sy, sz};
  for (int axis = 0; axis < 3; ++axis) {
    for (int up = 0; up < 2; ++up) {
      // Layer at +-1 along `axis` (relative to the new cell), the 3 x 3 cells of the other two
      // axes in the order of the general path (z outer, x inner).
      const int dir = up != 0 ? 1 : -1;
      int k9 = 0;
      for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const std::array<int, 3> d{dx, dy, dz};
            if (d[static_cast<std::size_t>(axis)] != dir) continue;
            pl.offset9[2 * static_cast<std::size_t>(axis) + static_cast<std::size_t>(up)]
                      [static_cast<std::size_t>(k9++)] = d[0] * stride[0] + d[1] * stride[1] + d[2] * stride[2];
          }
        }
      }
    }
  }
  for (int a = 0; a < 2; ++a)
    if (periodic_[a] && m[a] < 5) pl.images |= 1 << a;
  return pl;
}

int CellGrid::plane_for(int factor, int x_multiple) {
  std::array<int, 2> m{};
  for (int a = 0; a < 2; ++a) m[a] = std::max(periodic_[a] ? 3 : 1, base_n_[a] / factor);
  m[0] = aligned_x(base_n_[0] / factor, periodic_[0] ? 3 : 1, x_multiple);
  for (std::size_t p = 0; p < planes_.size(); ++p)
    if (planes_[p].n == m) return static_cast<int>(p);
  planes_.push_back(make_plane(m));
  return static_cast<int>(planes_.size()) - 1;
}

// The layers from the floor up, each `factor` base layers tall, in consecutive cell blocks.
void CellGrid::stack_layers(const std::vector<int>& factors, int x_multiple) {
  std::uint32_t base = 0;
  int b = 0;
  for (int f : factors) {
    Layer s;
    s.lo = b * base_z_;
    s.h = f * base_z_;
    s.base = base;
    s.plane = plane_for(f, x_multiple);
    s.factor = f;
    s.n = planes_[static_cast<std::size_t>(s.plane)].n;
    s.a = planes_[static_cast<std::size_t>(s.plane)].a;
    layers_.push_back(s);
    for (int k = 0; k < f; ++k) layer_of_base_.push_back(static_cast<int>(layers_.size()) - 1);
    b += f;
    base += planes_[static_cast<std::size_t>(s.plane)].size;
  }
  base_layers_ = b;
  top_z_ = b * base_z_;
  cells_ = base;
}

void CellGrid::classify_layers() {
  const int nl = static_cast<int>(layers_.size());
  top_first_ = nl - 1;
  while (top_first_ > 0 && layers_[static_cast<std::size_t>(top_first_ - 1)].factor == layers_.back().factor)
    --top_first_;
  if (periodic_[2]) top_first_ = 0;
  top_h_ = layers_.back().factor * base_z_;
  inv_top_h_ = 1.0 / top_h_;
  for (int l = 0; l < nl; ++l) {
    auto& s = layers_[static_cast<std::size_t>(l)];
    const auto kind = [&](int m) -> std::uint8_t {
      if (m < 0) return kAbsent;
      if (m >= nl) return kOther;  // the wrapped top: stored elsewhere
      return layers_[static_cast<std::size_t>(m)].plane == s.plane ? kSame : kOther;
    };
    s.around = {kind(l - 1), kSame, kind(l + 1)};
    s.offsets = !periodic_[2] || (l >= 1 && l + 1 < nl);
    s.regular = s.offsets && s.around[0] == kSame && s.around[2] == kSame;
  }
}

void CellGrid::build_reach(double range) {
  const auto np = planes_.size();
  if (np == 0) return;
  reach_.assign(2 * np * np, {});
  // Planes of layers that are not adjacent are never asked about: a table that overflows only
  // matters (and is refused, below) when its two planes meet.
  std::vector<char> overflow(np * np, 0);
  bool* full = nullptr;  // the flag of the table being built
  const auto push = [&full](Reach& r, int w, bool image) {
    for (int k = 0; k < r.n; ++k) {
      if (r.v[static_cast<std::size_t>(k)] == w) {
        r.images = static_cast<std::uint8_t>(r.images | (image ? 1 : 0));
        return;
      }
    }
    if (r.n == kMaxReach) {
      *full = true;
      return;
    }
    r.v[r.n++] = static_cast<std::int16_t>(w);
    r.images = static_cast<std::uint8_t>(r.images | (image ? 1 : 0));
  };
  for (int axis = 0; axis < 2; ++axis) {
    const auto ax = static_cast<std::size_t>(axis);
    const double L = L_[ax];
    const bool per = periodic_[ax];
    for (std::size_t p = 0; p < np; ++p) {
      const int n = planes_[p].n[ax];
      // Same plane: c - 1 .. c + 1, cut at the ends of a bounded axis, wrapped on a periodic one.
      auto& same = reach_[(ax * np + p) * np + p];
      bool same_full = false;  // (three entries at most: never)
      full = &same_full;
      same.assign(static_cast<std::size_t>(n), Reach{});
      for (int c = 0; c < n; ++c) {
        for (int x = c - 1; x <= c + 1; ++x) {
          if (per) {
            push(same[static_cast<std::size_t>(c)], x < 0 ? x + n : (x >= n ? x - n : x), x < 0 || x >= n || n < 5);
          } else if (x >= 0 && x < n) {
            push(same[static_cast<std::size_t>(c)], x, false);
          }
        }
      }
      if (same_full) overflow[p * np + p] = 1;
      for (std::size_t q = p + 1; q < np; ++q) {
        const int nq = planes_[q].n[ax];
        const double ap = planes_[p].a[ax], aq = planes_[q].a[ax];
        auto& fwd = reach_[(ax * np + p) * np + q];
        auto& rev = reach_[(ax * np + q) * np + p];
        fwd.assign(static_cast<std::size_t>(n), Reach{});
        rev.assign(static_cast<std::size_t>(nq), Reach{});
        bool pq_full = false;
        full = &pq_full;
        // The cells of q whose gap to cell c of p is below the range (images on a periodic axis);
        // a cell exactly one range away is included (round-off margin).
        for (int c = 0; c < n; ++c) {
          const double lo = c * ap, hi = (c + 1) * ap;
          const int from = static_cast<int>(std::floor((lo - range) / aq)) - 1;
          const int to = static_cast<int>(std::floor((hi + range) / aq)) + 1;
          for (int u = from; u <= to; ++u) {
            int w = u, m = 0;
            if (per) {
              m = u < 0 ? -1 : (u >= nq ? 1 : 0);
              w = u - m * nq;
              if (w < 0 || w >= nq) continue;  // beyond one image: never within range
            } else if (u < 0 || u >= nq) {
              continue;
            }
            const double lo_q = w * aq + m * L, hi_q = (w + 1) * aq + m * L;
            if (std::max(lo_q - hi, lo - hi_q) >= range * (1.0 + 1e-9)) continue;
            const bool image = m != 0 || (per && (n < 5 || nq < 5));
            push(fwd[static_cast<std::size_t>(c)], w, image);
            push(rev[static_cast<std::size_t>(w)], c, image);  // the transpose: symmetric by construction
          }
        }
        if (pq_full) overflow[p * np + q] = overflow[q * np + p] = 1;
      }
    }
  }
  // The gains of a step: what reach(c) has and reach(c - dir) has not (a step from outside a
  // bounded axis does not happen; its entry is the whole list).
  reach_gain_.assign(reach_.size(), {});
  for (std::size_t t = 0; t < reach_.size(); ++t) {
    const auto& lists = reach_[t];
    const int n = static_cast<int>(lists.size());
    const bool per = periodic_[t / (np * np)];
    auto& gain = reach_gain_[t];
    gain.assign(2 * lists.size(), Reach{});
    for (int c = 0; c < n; ++c) {
      for (int up = 0; up < 2; ++up) {
        int prev = up != 0 ? c - 1 : c + 1;
        if (per) prev = (prev + n) % n;
        const Reach& now = lists[static_cast<std::size_t>(c)];
        Reach& g = gain[2 * static_cast<std::size_t>(c) + static_cast<std::size_t>(up)];
        g.images = now.images;
        for (int k = 0; k < now.n; ++k) {
          const std::int16_t v = now.v[static_cast<std::size_t>(k)];
          const bool had =
              prev >= 0 && prev < n &&
              std::find(lists[static_cast<std::size_t>(prev)].v.begin(),
                        lists[static_cast<std::size_t>(prev)].v.begin() + lists[static_cast<std::size_t>(prev)].n,
                        v) != lists[static_cast<std::size_t>(prev)].v.begin() + lists[static_cast<std::size_t>(prev)].n;
          if (!had) g.v[g.n++] = v;
        }
      }
    }
  }
  // Every neighbourhood must fit the callers' buffers: bound each layer's part by the longest
  // x list times the longest y list.
  int worst = 0;
  const int nl = static_cast<int>(layers_.size());
  for (int l = 0; l <= nl; ++l) {
    int ls[3];
    bool wrapped = false;
    const int nls = layers_around(l, ls, wrapped);
    const Plane& P = plane(l);
    int count = 0;
    for (int k = 0; k < nls; ++k) {
      if (overflow[static_cast<std::size_t>(plane_of(l)) * np + static_cast<std::size_t>(plane_of(ls[k]))] != 0)
        throw std::invalid_argument("cell grid: adjacent layer factors too unequal (reach list overflow)");
      std::array<int, 2> longest{0, 0};
      for (std::size_t a = 0; a < 2; ++a) {
        for (int c = 0; c < P.n[a]; ++c)
          longest[a] = std::max<int>(longest[a], reach(static_cast<int>(a), l, c, ls[k]).n);
      }
      count += longest[0] * longest[1];
    }
    worst = std::max(worst, count);
  }
  if (worst > kMaxCells) {
    throw std::invalid_argument("cell grid: layer factors too unequal (a neighbourhood of " + std::to_string(worst) +
                                " cells)");
  }
}

template <class Word>
void CellGrid::grow(std::vector<Word>& blocks) {
  const std::uint32_t stride = 2 * stride_;
  std::vector<Word> grown(cells_ * stride + 4, 0);
  for (std::size_t c = 0; c < cells_; ++c)
    std::copy_n(&blocks[c * stride_], 1 + blocks[c * stride_], &grown[c * stride]);
  blocks.swap(grown);
  stride_ = stride;
  cap_ = stride - 1;
}
template void CellGrid::grow(std::vector<std::uint16_t>&);
template void CellGrid::grow(std::vector<std::uint32_t>&);

int CellGrid::layers_around(int l, int out[3], bool& wrapped) const {
  const int nl = static_cast<int>(layers_.size());
  int k = 0;
  for (int x = l - 1; x <= l + 1; ++x) {
    if (periodic_[2]) {
      if (x < 0 || x >= nl) wrapped = true;
      out[k++] = x < 0 ? x + nl : (x >= nl ? x - nl : x);
    } else if (x >= 0) {
      out[k++] = x;  // unwrapped: above the grid the storage wraps, the positions do not
    }
  }
  if (periodic_[2] && nl < 5) wrapped = true;
  return k;
}

CellGrid::CellSet CellGrid::neighbourhood(const std::array<int, 3>& c, std::uint32_t* out) const {
  const int nl = static_cast<int>(layers_.size());
  if (c[2] < nl) {
    const Layer& s = layers_[static_cast<std::size_t>(c[2])];
    const Plane& p = planes_[static_cast<std::size_t>(s.plane)];
    if (s.offsets && interior_xy(p, c)) {
      const auto base = static_cast<std::int32_t>(s.base + p.index(c[0], c[1]));
      if (s.regular) {
        for (int k = 0; k < 27; ++k)
          out[k] = static_cast<std::uint32_t>(base + p.offset27[static_cast<std::size_t>(k)]);
        return {27, p.images | z_images_};
      }
      if (s.around[0] == kAbsent && s.around[2] == kSame) {  // the floor: the dz = 0, +1 part
        for (int k = 0; k < 18; ++k)
          out[k] = static_cast<std::uint32_t>(base + p.offset27[9 + static_cast<std::size_t>(k)]);
        return {18, p.images};
      }
      // Next to a layer of another plane (or the wrapped top): offsets for the layers of this
      // plane, the reach tables for the other, in the same order (z outer).
      CellSet set{0, p.images | z_images_};
      for (int dz = -1; dz <= 1; ++dz) {
        const int at = dz + 1;
        const std::uint8_t kind = s.around[static_cast<std::size_t>(at)];
        if (kind == kSame) {
          for (int k = 0; k < 9; ++k) {
            out[set.n++] = static_cast<std::uint32_t>(
                base + p.offset27[9 * static_cast<std::size_t>(dz + 1) + static_cast<std::size_t>(k)]);
          }
        } else if (kind == kOther) {
          emit_reach(c[2] + dz, reach(0, c[2], c[0], c[2] + dz), reach(1, c[2], c[1], c[2] + dz), out, set);
        }
      }
      return set;
    }
  }
  return neighbourhood_general(c, out);
}

void CellGrid::emit_reach(int l, const Reach& xs, const Reach& ys, std::uint32_t* out, CellSet& set) const {
  set.images |= xs.images | (ys.images << 1);
  const Layer& s = layer(l);
  const Plane& q = planes_[static_cast<std::size_t>(s.plane)];
  std::uint32_t* o = out + set.n;  // a local cursor: stores through `out` could alias `set`
  const int nx = xs.n, ny = ys.n;
  for (int iy = 0; iy < ny; ++iy) {
    const std::uint32_t r = s.base + q.index(0, ys.v[static_cast<std::size_t>(iy)]);
    // Lists are a few entries long: the early exit keeps the compiler from vectorising the
    // loop, whose set-up and remainder cost more than the copy itself.
    for (std::size_t ix = 0; ix < kMaxReach; ++ix) {
      if (static_cast<int>(ix) == nx) break;
      *o++ = r + static_cast<std::uint32_t>(xs.v[ix]);
    }
  }
  set.n += nx * ny;
}

CellGrid::CellSet CellGrid::neighbourhood_general(const std::array<int, 3>& c, std::uint32_t* out) const {
  int ls[3];
  bool zw = false;
  const int nls = layers_around(c[2], ls, zw);
  CellSet set{0, zw ? 4 : 0};
  const std::size_t np = planes_.size();
  const auto p = static_cast<std::size_t>(plane_of(c[2]));
  if (np == 1) {  // a uniform grid (the periodic box): every layer's lists are those of c
    const Reach& xs = reach_[0][static_cast<std::size_t>(c[0])];
    const Reach& ys = reach_[1][static_cast<std::size_t>(c[1])];
    const Plane& q = planes_[0];
    set.images |= xs.images | (ys.images << 1);
    std::uint32_t* o = out;
    for (int k = 0; k < nls; ++k) {
      const std::uint32_t base = layer(ls[k]).base;
      for (int iy = 0; iy < ys.n; ++iy) {
        const std::uint32_t r = base + q.index(0, ys.v[static_cast<std::size_t>(iy)]);
        for (int ix = 0; ix < 3; ++ix) {  // same-plane lists hold at most 3
          if (ix == xs.n) break;
          *o++ = r + static_cast<std::uint32_t>(xs.v[static_cast<std::size_t>(ix)]);
        }
      }
    }
    set.n = static_cast<int>(o - out);
    return set;
  }
  for (int k = 0; k < nls; ++k) {
    const auto q = static_cast<std::size_t>(layer(ls[k]).plane);
    emit_reach(ls[k], reach_[p * np + q][static_cast<std::size_t>(c[0])],
               reach_[(np + p) * np + q][static_cast<std::size_t>(c[1])], out, set);
  }
  return set;
}

CellGrid::CellSet CellGrid::entering(const std::array<int, 3>& from, const std::array<int, 3>& to, int axis, int dir,
                                     std::uint32_t* out) const {
  const int nl = static_cast<int>(layers_.size());
  if (to[2] < nl) {
    const Layer& s = layers_[static_cast<std::size_t>(to[2])];
    const Plane& p = planes_[static_cast<std::size_t>(s.plane)];
    // A z step from a layer of another plane re-locates x and y: the general path compares.
    if (s.offsets && interior_xy(p, to) && (axis < 2 || s.around[static_cast<std::size_t>(1 - dir)] == kSame)) {
      const auto base = static_cast<std::int32_t>(s.base + p.index(to[0], to[1]));
      const auto& off = p.offset9[2 * static_cast<std::size_t>(axis) + (dir > 0 ? 1U : 0U)];
      if (s.regular) {
        for (int k = 0; k < 9; ++k) out[k] = static_cast<std::uint32_t>(base + off[static_cast<std::size_t>(k)]);
        return {9, p.images | z_images_};
      }
      if (s.around[0] == kAbsent && s.around[2] == kSame) {
        // The floor layer: nothing below it; x, y transits see the dz = 0, +1 rows (6 cells), and
        // arriving from above brings no new layer.
        if (axis == 2) return {0, p.images};
        for (int k = 0; k < 6; ++k) out[k] = static_cast<std::uint32_t>(base + off[3 + static_cast<std::size_t>(k)]);
        return {6, p.images};
      }
      CellSet set{0, p.images | z_images_};
      if (axis == 2) {               // only the layer beyond the new one comes into range
        const int beyond = 1 + dir;  // index of the layer beyond the new one
        const std::uint8_t kind = s.around[static_cast<std::size_t>(beyond)];
        if (kind == kSame) {
          for (int k = 0; k < 9; ++k)
            out[set.n++] = static_cast<std::uint32_t>(base + off[static_cast<std::size_t>(k)]);
        } else if (kind == kOther) {
          emit_reach(to[2] + dir, reach(0, to[2], to[0], to[2] + dir), reach(1, to[2], to[1], to[2] + dir), out, set);
        }
        return set;
      }
      // Along x or y, per layer (z outer): the offsets' row of a layer of this plane, else the
      // step's gain in the other plane times its list along the other axis.
      for (int dz = -1; dz <= 1; ++dz) {
        const int at = dz + 1;
        const std::uint8_t kind = s.around[static_cast<std::size_t>(at)];
        if (kind == kSame) {
          for (int k = 0; k < 3; ++k) {
            out[set.n++] = static_cast<std::uint32_t>(
                base + off[3 * static_cast<std::size_t>(dz + 1) + static_cast<std::size_t>(k)]);
          }
        } else if (kind == kOther) {
          const int l = to[2] + dz;
          const Reach& gain = reach_gain(axis, to[2], to[axis], dir, l);
          const Reach& other = reach(1 - axis, to[2], to[1 - axis], l);
          if (axis == 0) {
            emit_reach(l, gain, other, out, set);
          } else {
            emit_reach(l, other, gain, out, set);
          }
        }
      }
      return set;
    }
  }
  return entering_general(from, to, axis, dir, out);
}

CellGrid::CellSet CellGrid::entering_general(const std::array<int, 3>& from, const std::array<int, 3>& to, int axis,
                                             int dir, std::uint32_t* out) const {
  // The new neighbourhood minus the old one, layer by layer. Layers are compared by their
  // unwrapped label: above the grid two labels may share storage and still be different places.
  int la[3], lb[3];
  bool zw = false, unused = false;
  const int na = layers_around(from[2], la, unused);
  const int nb = layers_around(to[2], lb, zw);
  CellSet set{0, zw ? 4 : 0};
  const auto emit = [&](int l, const Reach& xs, const Reach& ys) { emit_reach(l, xs, ys, out, set); };
  if (axis < 2) {  // the same layers, and the same list along the other axis: only the step's gain
    for (int k = 0; k < nb; ++k) {
      const Reach& gain = reach_gain(axis, to[2], to[axis], dir, lb[k]);
      const Reach& other = reach(1 - axis, to[2], to[1 - axis], lb[k]);
      if (axis == 0) {
        emit(lb[k], gain, other);
      } else {
        emit(lb[k], other, gain);
      }
    }
    return set;
  }
  const bool same_plane = plane_of(from[2]) == plane_of(to[2]);
  for (int k = 0; k < nb; ++k) {
    const bool was_near = std::find(la, la + na, lb[k]) != la + na;
    const Reach& xs = reach(0, to[2], to[0], lb[k]);
    const Reach& ys = reach(1, to[2], to[1], lb[k]);
    if (!was_near) {
      emit(lb[k], xs, ys);
      continue;
    }
    if (same_plane) continue;  // the same cells as before
    // Into another plane: the lists of both cells, compared.
    const Reach& xa = reach(0, from[2], from[0], lb[k]);
    const Reach& ya = reach(1, from[2], from[1], lb[k]);
    set.images |= xs.images | (ys.images << 1);
    const Layer& s = layer(lb[k]);
    const Plane& q = planes_[static_cast<std::size_t>(s.plane)];
    for (int iy = 0; iy < ys.n; ++iy) {
      const std::int16_t y = ys.v[static_cast<std::size_t>(iy)];
      const bool y_old = std::find(ya.v.begin(), ya.v.begin() + ya.n, y) != ya.v.begin() + ya.n;
      for (int ix = 0; ix < xs.n; ++ix) {
        const std::int16_t x = xs.v[static_cast<std::size_t>(ix)];
        if (y_old && std::find(xa.v.begin(), xa.v.begin() + xa.n, x) != xa.v.begin() + xa.n) continue;
        out[set.n++] = s.base + q.index(x, y);
      }
    }
  }
  return set;
}

bool CellGrid::lists_consistent(std::size_t particles) const {
  std::vector<char> seen(particles, 0);
  for (std::uint32_t cell = 0; cell < cells_; ++cell) {
    if (occupancy(cell) > cap_) return false;
    for (std::uint32_t s = 0; s < occupancy(cell); ++s) {
      const std::uint32_t i = occupant(cell, s);
      if (i >= particles || seen[i] || member_[i].cell != cell || member_[i].slot != s) return false;
      seen[i] = 1;
    }
  }
  return std::all_of(seen.begin(), seen.end(), [](char s) { return s != 0; });
}

}  // namespace granclock::md
