// The cell's walls declared once (md/geometry/CellWalls, Container, Boundary.hpp): the walls the
// engine builds from a cell shape, the Container's dispatch over its wall types, and the solid
// parts the pictures draw, checked against the walls' own contact geometry.
#include <gtest/gtest.h>

#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "md/Kinematics.hpp"
#include "md/geometry/CellWalls.hpp"

namespace granclock::md {
namespace {

CellShape ring(int K, double window_width) {
  CellShape s;
  s.K = K;
  s.window_width = window_width;
  return s;
}

bool covered(const std::vector<SolidBox>& boxes, double x, double y, double z) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const SolidBox& b) {
    return b.lo[0] <= x && x <= b.hi[0] && b.lo[1] <= y && y <= b.hi[1] && b.lo[2] <= z && z <= b.hi[2];
  });
}

TEST(CellWalls, ARingHasAPartitionAtEveryCompartmentBoundaryAndNoEndWalls) {
  const Container c = cell_walls(ring(3, 0.0), {0.9, true, 2.5});
  ASSERT_EQ(c.planes().size(), 3u);  // floor and two lateral walls
  ASSERT_EQ(c.partitions().size(), 3u);
  EXPECT_EQ(c.size(), 6u);
  for (std::size_t k = 0; k < 3; ++k) {
    const PartitionWall& w = c.partitions()[k];
    EXPECT_DOUBLE_EQ(w.x_w, 60.0 * static_cast<double>(k));
    EXPECT_DOUBLE_EQ(w.period, 180.0);
    EXPECT_FALSE(w.narrow);
    EXPECT_DOUBLE_EQ(w.z_lo, 65.0);
    EXPECT_DOUBLE_EQ(w.z_hi, 71.0);
    EXPECT_DOUBLE_EQ(w.e_w, 0.9);
  }
  EXPECT_TRUE(c.planes()[0].sawtooth);
  EXPECT_DOUBLE_EQ(c.planes()[0].plate_speed, 2.5);
  // Ids run over the planes, then the partitions: the dispatch finds each as its own type.
  EXPECT_EQ(c.category(0), BoundaryCategory::Floor);
  EXPECT_EQ(c.category(1), BoundaryCategory::LateralWall);
  EXPECT_EQ(c.category(3), BoundaryCategory::Partition);
  EXPECT_EQ(c.contact_range(4, 1.0).axis, 0);
  EXPECT_DOUBLE_EQ(c.contact_range(4, 1.0).lo, 59.0);
  EXPECT_DOUBLE_EQ(c.contact_range(0, 1.0).lo, 1.0);  // the floor: a centre at z = r
}

TEST(CellWalls, ALineHasEndWallsAndPartitionsBetweenNeighboursOnly) {
  CellShape s = ring(4, 20.0);
  s.cyclic = false;
  const Container c = cell_walls(s);
  ASSERT_EQ(c.planes().size(), 5u);
  ASSERT_EQ(c.partitions().size(), 3u);
  EXPECT_EQ(c.category(3), BoundaryCategory::EndWall);
  EXPECT_EQ(c.category(4), BoundaryCategory::EndWall);
  EXPECT_DOUBLE_EQ(c.planes()[4].position, 240.0);
  for (const PartitionWall& w : c.partitions()) {
    EXPECT_TRUE(w.narrow);
    EXPECT_DOUBLE_EQ(w.y_lo, 20.0);
    EXPECT_DOUBLE_EQ(w.y_hi, 40.0);
    EXPECT_DOUBLE_EQ(w.period, 0.0);
  }
}

TEST(CellWalls, AWallOfAnEarlierTypeAfterALaterOneIsRefused) {
  Container c = cell_walls(ring(3, 0.0));
  EXPECT_THROW(c.add(PlaneWall{}), std::logic_error);  // it would renumber the partitions
  EXPECT_NO_THROW(c.add(PartitionWall{}));
}

TEST(CellWalls, TheContainerDispatchesContactsToEachWallType) {
  const Container c = cell_walls(ring(3, 0.0));
  // Falling onto the floor at (30, 30): the floor (id 0) at t = 1 from z = 1.5 with vz = -0.5 and no g.
  Kinematics k{30, 30, 1.5, 0, 0, 0, -0.5, 0};
  EXPECT_DOUBLE_EQ(c.contact_time(0, k, 1.0, 0.0), 1.0);
  EXPECT_EQ(c.contact_time(1, k, 1.0, 0.0), kNever);  // not moving towards the lateral wall
  // Flying at the face of the partition at x = 60 (id 4), below the window.
  Kinematics p{57.0, 30, 10, 0, 1.0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(c.contact_time(4, p, 1.0, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(c.clearance(4, p, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(c.clearance(0, k, 1.0), 0.5);
  free_flight(p, 2.0, 0.0);
  EXPECT_EQ(c.collide(4, p), BoundaryCategory::Partition);
  EXPECT_LT(p.vx, 0.0);
  EXPECT_DOUBLE_EQ(c.restitution(4), 1.0);
}

// The pictures' solid boxes of a partition are exactly its solid part S: a point of the plane is
// covered by a box iff PartitionWall::solid_at says it is solid (sampled off the window's sides,
// where both are closed sets that agree up to the boundary).
RC_GTEST_PROP(CellWalls, PartitionSolidBoxesAreTheSolidPartOfTheWall, ()) {
  const double width = *rc::gen::element(0.0, 10.0, 33.0);
  const Container c = cell_walls(ring(3, width));
  const double z_top = *rc::gen::element(50.0, 68.0, 90.0);
  const std::vector<SolidBox> boxes = c.solid({{180.0, 60.0, z_top}, z_top, 0.25});
  const PartitionWall& w = c.partitions()[*rc::gen::inRange<std::size_t>(0, 3)];
  for (int n = 0; n < 200; ++n) {
    const double y = *rc::gen::inRange(1, 5999) / 100.0 + 0.005;
    const double z = *rc::gen::inRange(1, static_cast<int>(z_top * 100) - 1) / 100.0 + 0.005;
    for (const double x : w.images(180.0)) RC_ASSERT(covered(boxes, x, y, z) == w.solid_at(y, z));
  }
}

TEST(CellWalls, SolidBoxesOfThePlanesLieOutsideTheGas) {
  CellShape s = ring(3, 0.0);
  s.cyclic = false;
  const Container c = cell_walls(s);
  const std::vector<SolidBox> boxes = c.solid({{180.0, 60.0, 100.0}, 100.0, 0.5});
  int planes = 0;
  for (const SolidBox& b : boxes) {
    if (b.category == BoundaryCategory::Partition) continue;
    ++planes;
    // Nothing solid inside the box [0, 180] x [0, 60] x [0, 100] but on its faces.
    const bool outside = b.hi[0] <= 0.0 || b.lo[0] >= 180.0 || b.hi[1] <= 0.0 || b.lo[1] >= 60.0 || b.hi[2] <= 0.0;
    EXPECT_TRUE(outside) << to_string(b.category) << " at " << b.wall_position;
  }
  EXPECT_EQ(planes, 5);
  // A ring's wall at x = 0 is drawn at x = 0 and at x = 180 (the same wall).
  const std::vector<SolidBox> r = cell_walls(ring(3, 0.0)).solid({{180.0, 60.0, 100.0}, 100.0, 0.5});
  EXPECT_TRUE(covered(r, 0.0, 30.0, 10.0));
  EXPECT_TRUE(covered(r, 180.0, 30.0, 10.0));
}

}  // namespace
}  // namespace granclock::md
