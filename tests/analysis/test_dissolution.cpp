// analysis/Dissolution on synthetic series whose answer is known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/Dissolution.hpp"

using namespace granclock;
using namespace granclock::analysis;

namespace {

// 60 light and 40 heavy spheres in compartment 1 until t = 10; then the light ones move to
// compartment 2 at 6 per unit time (gone by t = 20), the heavy ones from t = lag on at 4 per
// unit time; compartment 3 stays empty.
CountSeries emptying(double lag) {
  CountSeries c;
  c.K = 3;
  for (int t = 0; t <= 60; ++t) {
    const double gone_l = std::clamp(6.0 * (t - 10), 0.0, 60.0), gone_h = std::clamp(4.0 * (t - lag), 0.0, 40.0);
    c.push(t, {60 - gone_l, gone_l, 0}, {40 - gone_h, gone_h, 0}, {1, 1, 1});
  }
  return c;
}

ClusteringParams params() {
  ClusteringParams p;
  p.N0 = 100;
  return p;
}

}  // namespace

TEST(Dissolution, LightLeavingFirstIsSeenWithItsLeadAndShare) {
  const CountSeries c = emptying(20.0);
  const auto s = analyse_clustering(c, params());
  ASSERT_EQ(s.switch_list.size(), 1u);
  const auto d = cluster_dissolutions(c, s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].compartment, 1);
  EXPECT_DOUBLE_EQ(d[0].light0, 60.0);
  EXPECT_DOUBLE_EQ(d[0].heavy0, 40.0);
  EXPECT_DOUBLE_EQ(d[0].t_light_half, 15.0);  // 6 (t - 10) >= 30
  EXPECT_DOUBLE_EQ(d[0].t_heavy_half, 25.0);  // 4 (t - 20) >= 20
  // Half of the 100 gone at t = 19 (54 light, 0 heavy): all light.
  EXPECT_DOUBLE_EQ(d[0].t_half, 19.0);
  EXPECT_DOUBLE_EQ(d[0].light_gone, 54.0);
  EXPECT_DOUBLE_EQ(d[0].heavy_gone, 0.0);
}

TEST(Dissolution, SpeciesLeavingTogetherShareTheOutflowByNumber) {
  // Both species start at t = 10; light 6, heavy 4 per unit time: the outflow is 60 % light and
  // both reach half at t = 15, when 30 light and 20 heavy have gone.
  const CountSeries c = emptying(10.0);
  const auto d = cluster_dissolutions(c, analyse_clustering(c, params()));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_DOUBLE_EQ(d[0].t_light_half, d[0].t_heavy_half);
  EXPECT_DOUBLE_EQ(d[0].t_half, 15.0);
  EXPECT_DOUBLE_EQ(d[0].light_gone, 30.0);
  EXPECT_DOUBLE_EQ(d[0].heavy_gone, 20.0);
}

TEST(Dissolution, NoSwitchNoDissolution) {
  CountSeries c;
  c.K = 3;
  for (int t = 0; t < 20; ++t) c.push(t, {80, 10, 10}, {0, 0, 0}, {1, 1, 1});
  EXPECT_TRUE(cluster_dissolutions(c, analyse_clustering(c, params())).empty());
}
