// The cell grid: sizing from the interaction range, wrapping in z, neighbourhoods, lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "md/cells/CellGrid.hpp"

namespace granclock::md {
namespace {

TEST(CellGrid, CellsAreAtLeastOneInteractionRange) {
  CellGrid g({60.0, 61.0, 20.0}, {true, false, false}, 2.0, 10);
  EXPECT_EQ(g.cells(0), 30);
  EXPECT_EQ(g.cells(1), 30);
  EXPECT_GE(g.cell_size(1), 2.0);
  EXPECT_EQ(g.cells(2), 10);
  EXPECT_THROW(CellGrid({5.0, 10.0, 10.0}, {true, true, true}, 2.0, 1), std::invalid_argument);
}

TEST(CellGrid, UnboundedZWrapsSoHighSpheresStillMeet) {
  CellGrid g({10.0, 10.0, 10.0}, {false, false, false}, 2.0, 2);
  EXPECT_EQ(g.coordinate(2, 1000.5), 500);  // unwrapped coordinate far above the grid
  EXPECT_EQ(g.linear(0, 0, 500), g.linear(0, 0, 0));
  // Two spheres far above the grid in adjacent layers are in each other's neighbourhood.
  g.insert(0, {1, 1, g.coordinate(2, 1000.5)});
  g.insert(1, {1, 1, g.coordinate(2, 1002.4)});
  std::uint32_t cells[27];
  const int n = g.neighbourhood(g.coord(0), cells);
  EXPECT_NE(std::find(cells, cells + n, g.cell_of(1)), cells + n);
  EXPECT_TRUE(g.lists_consistent(2));
}

TEST(CellGrid, NeighbourhoodsAreDistinctAndWrapPeriodically) {
  CellGrid g({6.0, 6.0, 6.0}, {true, true, true}, 2.0, 1);
  std::uint32_t cells[27];
  const int n = g.neighbourhood({0, 0, 0}, cells);
  EXPECT_EQ(n, 27);
  EXPECT_EQ(std::set<std::uint32_t>(cells, cells + n).size(), 27u);
  CellGrid b({10.0, 10.0, 10.0}, {false, false, false}, 2.0, 1);
  EXPECT_EQ(b.neighbourhood({0, 0, 0}, cells), 8);  // corner of a bounded grid, floor layer
}

TEST(CellGrid, InsertRemoveKeepsListsConsistent) {
  CellGrid g({10.0, 10.0, 10.0}, {true, true, true}, 2.0, 4);
  for (std::uint32_t i = 0; i < 4; ++i) g.insert(i, {1, 1, 1});
  g.remove(2);
  g.insert(2, {2, 1, 1});
  g.remove(0);
  g.insert(0, {4, 4, 4});
  EXPECT_TRUE(g.lists_consistent(4));
}

TEST(CellGrid, OverfullCellGrowsAndGatherListsEveryOccupantOnce) {
  CellGrid g({10.0, 10.0, 10.0}, {true, true, true}, 2.0, 40);
  const std::uint32_t cap0 = g.capacity();
  for (std::uint32_t i = 0; i < 30; ++i) g.insert(i, {2, 2, 2});  // more than one block holds
  for (std::uint32_t i = 30; i < 40; ++i) g.insert(i, {3, 2, 2});
  EXPECT_GT(g.capacity(), cap0);
  EXPECT_TRUE(g.lists_consistent(40));
  g.remove(7);
  g.remove(29);
  g.insert(7, {3, 3, 2});
  std::uint32_t cells[27];
  const int nc = g.neighbourhood({2, 2, 2}, cells);
  std::vector<std::uint32_t> out(g.gather_bound(nc));
  const std::size_t m = g.gather(cells, nc, out.data());
  ASSERT_EQ(m, 39u);  // sphere 29 is in no cell now
  const std::set<std::uint32_t> found(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(m));
  EXPECT_EQ(found.size(), 39u);
  EXPECT_EQ(found.count(29), 0u);
  EXPECT_EQ(found.count(7), 1u);
}

TEST(CellGrid, InteriorFastPathAgreesWithGeneralNeighbourhood) {
  // Offsets of interior cells must name the same cells, in the same order, as the wrapped path.
  CellGrid g({20.0, 14.0, 12.0}, {true, false, false}, 2.0, 1);
  CellGrid w({20.0, 14.0, 12.0}, {true, false, false}, 2.0, 1);
  for (int x = 0; x < g.cells(0); ++x) {
    for (int y = 0; y < g.cells(1); ++y) {
      for (int z = 0; z < g.cells(2) + 2; ++z) {
        std::uint32_t a[27], b[27];
        const int na = g.neighbourhood({x, y, z}, a);
        std::set<std::uint32_t> expect;
        for (int dz = -1; dz <= 1; ++dz) {
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const int cx = (x + dx + g.cells(0)) % g.cells(0), cy = y + dy, cz = z + dz;
              if (cy < 0 || cy >= g.cells(1) || cz < 0) continue;
              expect.insert(w.linear(cx, cy, cz));
            }
          }
        }
        ASSERT_EQ(std::set<std::uint32_t>(a, a + na), expect) << x << " " << y << " " << z;
        for (int axis = 0; axis < 3; ++axis) {
          for (int dir = -1; dir <= 1; dir += 2) {
            // Arriving in {x, y, z} from the previous cell along axis: the entering layer is
            // exactly what the new neighbourhood has and the old one had not.
            std::array<int, 3> prev{x, y, z};
            prev[axis] -= dir;
            if (axis == 0) prev[0] = (prev[0] + g.cells(0)) % g.cells(0);
            if ((axis == 1 && (prev[1] < 0 || prev[1] >= g.cells(1))) || (axis == 2 && prev[2] < 0)) continue;
            std::uint32_t p[27];
            const int np = g.neighbourhood(prev, p);
            std::set<std::uint32_t> fresh(a, a + na);
            for (int k = 0; k < np; ++k) fresh.erase(p[k]);
            const int nb = g.entering_layer({x, y, z}, axis, dir, b);
            ASSERT_EQ(std::set<std::uint32_t>(b, b + nb), fresh) << x << " " << y << " " << z << " axis " << axis;
            ASSERT_EQ(static_cast<std::size_t>(nb), fresh.size());
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace granclock::md
