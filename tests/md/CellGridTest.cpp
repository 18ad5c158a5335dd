// The cell grid: sizing from the interaction range, wrapping in z, neighbourhoods, lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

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

}  // namespace
}  // namespace granclock::md
