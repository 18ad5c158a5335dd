// BoundaryFiling (md/cells): every boundary a sphere can touch is filed under the cell layers the
// sphere is in, on uniform and graded grids, on a ring and a line; and no boundary is filed under
// a layer from which it cannot be touched.
#include <gtest/gtest.h>

#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "md/cells/BoundaryFiling.hpp"
#include "md/geometry/CellWalls.hpp"

namespace granclock::md {
namespace {

constexpr double kR = 1.0;

struct Case {
  CellShape shape;
  CellGrid grid;
  Container walls;
};

Case make_case(bool cyclic, int K, bool graded) {
  Case c;
  c.shape.K = K;
  c.shape.cyclic = cyclic;
  c.shape.Lx = 30.0;
  c.shape.Ly = 24.0;
  c.shape.window_h = 20.0;
  c.shape.window_H = 5.0;
  c.walls = cell_walls(c.shape);
  const std::vector<int> plan = graded ? std::vector<int>{1, 1, 2, 2, 4, 4, 4} : std::vector<int>{};
  c.grid = CellGrid({c.shape.length(), c.shape.Ly, 40.0}, {cyclic, false, false}, 2.0 * kR, 1, plan, K);
  return c;
}

bool filed(const Case& c, std::uint16_t b, double x, double y, double z, int axis) {
  const int l = c.grid.layer_at(z);
  const double q = axis == 0 ? x : axis == 1 ? y : z;
  const int layer = axis == 2 ? l : c.grid.coordinate(axis, q, l);
  const BoundaryFiling f(c.grid, c.walls, kR);
  const auto at = f.at(axis, static_cast<std::size_t>(c.grid.plane_of(l)), static_cast<std::size_t>(layer));
  return std::find(at.begin(), at.end(), b) != at.end();
}

// A centre at contact with boundary b (anywhere on its contact range, the other coordinates at
// random inside the box) finds b filed under its layer along the range's axis.
RC_GTEST_PROP(BoundaryFiling, EveryBoundaryIsFiledWhereItCanBeTouched, ()) {
  const bool cyclic = *rc::gen::arbitrary<bool>();
  const int K = *rc::gen::inRange(2, 5);
  const Case c = make_case(cyclic, K, *rc::gen::arbitrary<bool>());
  const auto b = static_cast<std::uint16_t>(*rc::gen::inRange<std::size_t>(0, c.walls.size()));
  const ContactRange cr = c.walls.contact_range(b, kR);
  const double u = *rc::gen::inRange(0, 1001) / 1000.0;
  double pos[3] = {*rc::gen::inRange(0, 10000) / 10000.0 * c.shape.length(),
                   kR + *rc::gen::inRange(0, 10000) / 10000.0 * (c.shape.Ly - 2 * kR),
                   kR + *rc::gen::inRange(0, 10000) / 10000.0 * 38.0};
  double q = cr.lo + u * (cr.hi - cr.lo);
  if (cyclic && cr.axis == 0) q = q - c.shape.length() * std::floor(q / c.shape.length());  // the image in the box
  pos[cr.axis] = q;
  RC_ASSERT(filed(c, b, pos[0], pos[1], pos[2], cr.axis));
}

TEST(BoundaryFiling, APartitionIsFiledOnlyUnderTheLayersNextToIt) {
  for (const bool graded : {false, true}) {
    const Case c = make_case(true, 3, graded);
    const BoundaryFiling f(c.grid, c.walls, kR);
    for (std::size_t p = 0; p < c.grid.planes(); ++p) {
      int l = 0;
      while (static_cast<std::size_t>(c.grid.plane_of(l)) != p) ++l;
      for (int cx = 0; cx < c.grid.cells_in(0, l); ++cx) {
        const double lo = c.grid.cell_lo(0, {cx, 0, l});
        const double hi = c.grid.cell_hi(0, {cx, 0, l});
        for (const std::uint16_t b : f.at(0, p, static_cast<std::size_t>(cx))) {
          const PartitionWall& w = c.walls.partitions()[b - c.walls.planes().size()];
          // The layer's x range meets the slab |x - x_w| <= r (or its image across x = 0).
          const double L = c.shape.length();
          bool meets = false;
          for (const double shift : {-L, 0.0, L})
            meets = meets || (lo <= w.x_w + shift + kR + 1e-6 && hi >= w.x_w + shift - kR - 1e-6);
          EXPECT_TRUE(meets) << "partition at " << w.x_w << " filed under x cell [" << lo << ", " << hi << "]";
        }
      }
    }
    // The floor only under the bottom layer, along z.
    EXPECT_NE(std::find(f.at(2, 0, 0).begin(), f.at(2, 0, 0).end(), 0), f.at(2, 0, 0).end());
    for (int l = 1; l < c.grid.cells(2); ++l) {
      const auto ids = f.at(2, 0, static_cast<std::size_t>(l));
      EXPECT_EQ(std::find(ids.begin(), ids.end(), 0), ids.end()) << "floor filed under layer " << l;
    }
  }
}

}  // namespace
}  // namespace granclock::md
