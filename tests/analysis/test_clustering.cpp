// MODEL.md §6 on synthetic series: states, switches, steps, reversal fraction, dwell times.
#include <gtest/gtest.h>

#include "analysis/Clustering.hpp"

using namespace granclock;
using namespace granclock::analysis;

namespace {

// A series of K = 3 compartments where the cluster sits in `where[i]` (1-based; 0 = homogeneous)
// during [i*dwell, (i+1)*dwell), sampled every time unit. 100 spheres, all light.
CountSeries series(const std::vector<int>& where, int dwell = 10) {
  CountSeries c;
  c.K = 3;
  int t = 0;
  for (int w : where) {
    for (int i = 0; i < dwell; ++i, ++t) {
      std::vector<double> nl(3, w ? 10.0 : 100.0 / 3), nh(3, 0.0), T(3, 1.0);
      if (w) nl[w - 1] = 80;
      c.push(t, nl, nh, T);
    }
  }
  return c;
}

ClusteringParams params() {
  ClusteringParams p;
  p.N0 = 100;
  return p;
}

}  // namespace

TEST(Clustering, OrderedCycleHasNoReversals) {
  const auto s = analyse_clustering(series({1, 2, 3, 1, 2, 3}), params());
  EXPECT_EQ(s.state, State::OSC);
  EXPECT_EQ(s.switches, 5);
  EXPECT_EQ(s.sequence, (std::vector<int>{1, 2, 3, 1, 2, 3}));
  EXPECT_EQ(s.steps, (std::vector<int>{1, 1, 1, 1, 1}));
  EXPECT_EQ(*s.reversal_fraction, 0.0);
  EXPECT_DOUBLE_EQ(*s.mean_dwell, 10.0);
}

TEST(Clustering, BackwardCycleAndBackAndForth) {
  const auto back = analyse_clustering(series({3, 2, 1, 3}), params());
  EXPECT_EQ(back.steps, (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(*back.reversal_fraction, 0.0);
  const auto pingpong = analyse_clustering(series({1, 3, 1, 3, 1}), params());
  EXPECT_EQ(pingpong.steps, (std::vector<int>{-1, 1, -1, 1}));
  EXPECT_EQ(*pingpong.reversal_fraction, 1.0);
  const auto mixed = analyse_clustering(series({1, 2, 3, 2, 3, 1}), params());  // +1 +1 -1 +1 +1
  EXPECT_DOUBLE_EQ(*mixed.reversal_fraction, 0.5);
}

TEST(Clustering, AsymmetricHomogeneousUndecided) {
  EXPECT_EQ(analyse_clustering(series({2, 2, 2}), params()).state, State::ASY);
  EXPECT_EQ(analyse_clustering(series({0, 0}), params()).state, State::HOM);
  const auto one_switch = analyse_clustering(series({1, 2}), params());
  EXPECT_EQ(one_switch.state, State::Undecided);
  EXPECT_EQ(one_switch.switches, 1);
  EXPECT_EQ(analyse_clustering(series({1, 0}), params()).state, State::Undecided);  // cluster dissolved
}

TEST(Clustering, TransientIsSkipped) {
  auto p = params();
  p.t_skip = 20;  // drop the first two dwell periods (1 and 2)
  const auto s = analyse_clustering(series({1, 2, 3, 3, 3}), p);
  EXPECT_EQ(s.state, State::ASY);
  EXPECT_EQ(s.sequence, std::vector<int>{3});
  EXPECT_EQ(s.samples, 30);
}

TEST(Clustering, SwitchTimesAreFirstSightings) {
  const auto s = analyse_clustering(series({1, 0, 2, 3}, 5), params());
  ASSERT_EQ(s.switch_list.size(), 2u);
  EXPECT_EQ(s.switch_list[0].t, 10.0);  // compartment 2 first seen at t = 10
  EXPECT_EQ(s.switch_list[1].t, 15.0);
  EXPECT_DOUBLE_EQ(*s.mean_dwell, 5.0);
}
