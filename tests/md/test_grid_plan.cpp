// The layer plan of the graded cell grid: the cost model's limits and the plan of a stratified gas.
#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "md/cells/CellGrid.hpp"
#include "md/cells/GridPlan.hpp"

namespace granclock::md {
namespace {

GridPlanShape shape() {
  GridPlanShape s;
  s.area = 60.0 * 60.0;
  s.base_height = 2.0;
  s.base_layers = 64;
  s.sigma = 2.0;
  return s;
}

TEST(GridPlan, DenseGasKeepsCellsOfOneRangeDiluteGasGetsTheCoarsest) {
  const GridPlanShape s = shape();
  // Packing fraction 0.3 (n = 0.3 * 6 / (pi sigma^3)): collisions every fraction of a diameter;
  // the 27-cell predictions dominate and must stay small.
  EXPECT_EQ(best_factor(0.3 * 6.0 / (3.14159265 * 8.0), s), 1);
  EXPECT_EQ(best_factor(0.0, s), s.max_factor);  // nobody to meet: fewest transits
  EXPECT_EQ(best_factor(1e-4, s), s.max_factor);
  // The cost of the coarse cells grows with density faster than that of the fine ones.
  EXPECT_LT(cell_cost(2, 1e-3, s), cell_cost(1, 1e-3, s));
  EXPECT_GT(cell_cost(2, 0.1, s), cell_cost(1, 0.1, s));
}

TEST(GridPlan, StratifiedGasHasFineLayersAtTheFloorAndCoarseOnesAbove) {
  const GridPlanShape s = shape();
  std::vector<double> z;
  z.reserve(1020);
  for (int i = 0; i < 1000; ++i) z.push_back(1.0 + 5.0 * i / 1000.0);  // packing fraction 0.23 in z in [1, 6)
  for (int i = 0; i < 20; ++i) z.push_back(20.0 + i);                  // a few above
  const std::vector<int> plan = plan_layers(z, s);
  ASSERT_GE(plan.size(), 4u);
  EXPECT_EQ(plan[0], 1);  // z in [0, 2)
  EXPECT_EQ(plan[1], 1);
  EXPECT_EQ(plan[2], 1);  // z in [4, 6)
  EXPECT_EQ(plan.back(), s.max_factor);
  EXPECT_GE(std::accumulate(plan.begin(), plan.end(), 0), s.base_layers);  // covers the grid height
  for (int f : plan) {
    EXPECT_GE(f, 1);
    EXPECT_LE(f, s.max_factor);
  }
  // An empty box: the coarsest cells everywhere.
  for (int f : plan_layers({}, s)) EXPECT_EQ(f, s.max_factor);
}

// A cluster in one of three compartments gets the cells it would get spread over the whole floor
// at its own density (three times the mean), not the coarser ones of the mean density.
TEST(GridPlan, ClusterInOneCompartmentIsPlannedAtItsOwnDensity) {
  GridPlanShape s = shape();
  s.compartments = 3;
  std::vector<double> z, z3;
  std::vector<int> in_first;
  for (int i = 0; i < 900; ++i) {
    const double h = 1.0 + 30.0 * i / 900.0;  // a layer 30 high: n ~ 0.008 in its compartment
    z.push_back(h);
    in_first.push_back(0);
    for (int k = 0; k < 3; ++k) z3.push_back(h);
  }
  GridPlanShape one = s;
  one.compartments = 1;
  const std::vector<int> cluster = plan_layers(z, s, in_first), spread = plan_layers(z3, one);
  EXPECT_EQ(cluster, spread);
  EXPECT_NE(cluster, plan_layers(z, one)) << "the mean density should ask for coarser cells (else nothing is tested)";
  // Spread evenly over the three compartments, the same spheres are planned at the mean density.
  std::vector<int> even;
  for (int i = 0; i < 900; ++i) even.push_back(i % 3);
  EXPECT_EQ(plan_layers(z, s, even), plan_layers(z, one));
}

// Whatever the heights, the plan's factors are powers of two up to max_factor, adjacent layers
// differ by a factor of two at most (the cross-plane neighbourhoods stay a few cells per axis), and
// the grid takes it: the paper's cell (a ring of three 60 x 60 compartments) is built from each plan.
TEST(GridPlan, EveryPlanIsGradualAndMakesAGrid) {
  for (int max_factor : {1, 2, 4, 8, 16}) {
    GridPlanShape s = shape();
    s.base_layers = 300;
    s.max_factor = max_factor;
    for (int gas = 0; gas < 6; ++gas) {
      std::vector<double> z;
      // A dense layer at the floor, a dense cluster high up, a sparse atmosphere, or nothing.
      const int n = gas == 5 ? 0 : 400 * (gas + 1);
      for (int i = 0; i < n; ++i) z.push_back(1.0 + (gas % 2 == 0 ? 6.0 : 400.0) * i / n);
      if (gas == 3)
        for (int i = 0; i < 2000; ++i) z.push_back(200.0 + 4.0 * i / 2000.0);  // dense, above dilute layers
      const std::vector<int> plan = plan_layers(z, s);
      ASSERT_FALSE(plan.empty());
      for (std::size_t k = 0; k < plan.size(); ++k) {
        const int f = plan[k];
        EXPECT_TRUE(f >= 1 && f <= max_factor && (f & (f - 1)) == 0) << "factor " << f;
        if (k > 0) EXPECT_TRUE(f == plan[k - 1] || f == 2 * plan[k - 1] || 2 * f == plan[k - 1]) << "layer " << k;
      }
      EXPECT_GE(std::accumulate(plan.begin(), plan.end(), 0), s.base_layers);
      EXPECT_NO_THROW(CellGrid({180.0, 60.0, 600.0}, {true, false, false}, 2.0, 1000, plan, 3))
          << "max_factor " << max_factor << ", gas " << gas;
    }
  }
}

}  // namespace
}  // namespace granclock::md
