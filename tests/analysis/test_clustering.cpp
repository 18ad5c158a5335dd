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

// Two species, 300 light and 100 heavy: per stretch of `dwell` samples, where each species'
// cluster is (1-based; 0: spread evenly). A cluster holds `held` of its species, the rest split.
CountSeries two_species(const std::vector<std::pair<int, int>>& where, int dwell = 10, double held = 0.9) {
  CountSeries c;
  c.K = 3;
  const auto spread = [&](double N, int w) {
    std::vector<double> n(3, w ? N * (1 - held) / 2 : N / 3);
    if (w) n[w - 1] = N * held;
    return n;
  };
  int t = 0;
  for (const auto& [light, heavy] : where)
    for (int i = 0; i < dwell; ++i, ++t) c.push(t, spread(300, light), spread(100, heavy), std::vector<double>(3, 1.0));
  return c;
}

ClusteringParams params() {
  ClusteringParams p;
  p.N0 = 100;
  return p;
}

ClusteringParams from_counts() {  // N0 taken from the first sample (400 in two_species)
  auto p = params();
  p.N0 = 0;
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
  // One change in the run: the cluster's lifetime is of the order of the run.
  const auto one_switch = analyse_clustering(series({1, 2}), params());
  EXPECT_EQ(one_switch.state, State::SLOW);
  EXPECT_EQ(one_switch.switches, 1);
  EXPECT_EQ(analyse_clustering(series({1, 0}), params()).state, State::SLOW);  // dissolved once
  EXPECT_EQ(analyse_clustering(series({0, 1}), params()).state, State::SLOW);  // formed once
  // Re-formed in place twice, never switched twice, nothing anchored: no rule names it.
  const auto pulsing = analyse_clustering(series({1, 0, 1, 0, 1}), params());
  EXPECT_EQ(pulsing.state, State::Undecided);
  EXPECT_EQ(pulsing.changes(), 2);
  EXPECT_NE(pulsing.rule.find("re-form in place"), std::string::npos) << pulsing.rule;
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

TEST(Clustering, HysteresisKeepsAClusterThatDipsBelowTheFormingThreshold) {
  // 100 spheres, a cluster in 1 whose fraction dips to 0.5 (between f_dissolve = 0.45 and f_c):
  // one episode. A dip to 0.4 dissolves it: two episodes, a re-formation in place.
  const auto dip = [](double low) {
    CountSeries c;
    c.K = 3;
    for (int t = 0; t < 30; ++t) {
      const double f = (t >= 10 && t < 20) ? low : 0.8;
      c.push(t, {100 * f, 50 * (1 - f), 50 * (1 - f)}, {0, 0, 0}, {1, 1, 1});
    }
    return analyse_clustering(c, params());
  };
  const auto kept = dip(0.5);
  EXPECT_EQ(kept.state, State::ASY);
  ASSERT_EQ(kept.episodes.size(), 1u);
  EXPECT_TRUE(kept.anchored());
  const auto broken = dip(0.4);
  ASSERT_EQ(broken.episodes.size(), 2u);
  EXPECT_EQ(broken.episodes[0].t_end, 10.0);    // first sample below f_dissolve
  EXPECT_EQ(broken.episodes[1].t_start, 20.0);  // first sample above f_c again
  EXPECT_EQ(broken.switches, 0);
  EXPECT_EQ(broken.state, State::SLOW);
}

TEST(Clustering, EpisodesAreCensoredWhereTheRunCutsThem) {
  const auto s = analyse_clustering(series({1, 0, 2, 3}, 10), params());  // samples 0..39
  ASSERT_EQ(s.episodes.size(), 3u);
  EXPECT_TRUE(s.episodes[0].open_start);
  EXPECT_FALSE(s.episodes[0].open_end);
  EXPECT_DOUBLE_EQ(s.episodes[0].duration(), 10.0);  // t = 0 (open) .. 10 (dissolved)
  EXPECT_TRUE(s.episodes[1].complete());             // 2: t = 20 .. 30, when 3 takes over
  EXPECT_DOUBLE_EQ(s.episodes[1].duration(), 10.0);
  EXPECT_TRUE(s.episodes[2].open_end);
  EXPECT_DOUBLE_EQ(s.episodes[2].t_end, 39.0);  // the last analysed sample
  EXPECT_EQ(s.state, State::OSC);
}

TEST(Clustering, LightSpheresOscillatingOverAnAnchoredHeavyClusterAreDOsc) {
  // The phi_h = 0.5 run: the heavy spheres stay in 1; the light ones gather in 3, spread,
  // gather in 3 again, then in 2. The gas as a whole has no cluster above f_c = 0.6 anywhere.
  const auto s = analyse_clustering(two_species({{3, 1}, {0, 1}, {3, 1}, {2, 1}}), from_counts());
  ASSERT_TRUE(s.light && s.heavy);
  EXPECT_TRUE(s.heavy->anchored());
  EXPECT_EQ(s.light->changes(), 2);
  EXPECT_EQ(s.light->switches, 1);
  EXPECT_EQ(s.light->sequence, (std::vector<int>{3, 2}));
  EXPECT_EQ(s.state, State::DOSC) << s.rule;
  EXPECT_EQ(to_string(s.state), "d-OSC");
  EXPECT_EQ(s.lifetime_series, "light");  // the lifetimes of what oscillates, not of the anchor
  EXPECT_EQ(s.lifetime_source().episodes.size(), 3u);
  // The same light motion with the heavy spheres spread is not d-OSC: nothing is anchored.
  const auto free = analyse_clustering(two_species({{3, 0}, {0, 0}, {3, 0}, {2, 0}}), from_counts());
  EXPECT_NE(free.state, State::DOSC) << free.rule;
}

TEST(Clustering, BothSpeciesMovingTogetherAreOscAndAStillClusterIsAsy) {
  const auto osc = analyse_clustering(two_species({{1, 1}, {2, 2}, {3, 3}, {1, 1}}), from_counts());
  EXPECT_EQ(osc.state, State::OSC) << osc.rule;
  EXPECT_EQ(osc.heavy->switches, 3);
  EXPECT_EQ(osc.light->switches, 3);
  // A heavy cluster that stays while the light spheres are spread, then gather once: ASY.
  const auto asy = analyse_clustering(two_species({{0, 2}, {0, 2}, {2, 2}}), from_counts());
  EXPECT_EQ(asy.state, State::ASY) << asy.rule;
  EXPECT_TRUE(asy.heavy->anchored());
}

TEST(Clustering, HomNeedsNeitherSpeciesToCluster) {
  EXPECT_EQ(analyse_clustering(two_species({{0, 0}, {0, 0}}), from_counts()).state, State::HOM);
  // The heavy spheres (a quarter of the gas) cluster and move on, the gas as a whole never
  // exceeds f_c: the heavy species carries an oscillation the total would call HOM.
  const auto heavy_moves = analyse_clustering(two_species({{0, 1}, {0, 2}, {0, 3}}), from_counts());
  EXPECT_TRUE(heavy_moves.episodes.empty());
  EXPECT_EQ(heavy_moves.heavy->switches, 2);
  EXPECT_EQ(heavy_moves.state, State::OSC) << heavy_moves.rule;
  EXPECT_EQ(heavy_moves.lifetime_series, "heavy");  // the gas never clusters: the heavy spheres' clusters
  const auto heavy_once = analyse_clustering(two_species({{0, 0}, {0, 2}, {0, 0}}), from_counts());
  EXPECT_EQ(heavy_once.state, State::SLOW) << heavy_once.rule;
}

TEST(Clustering, AMissingSpeciesHasNoAnalysis) {
  const auto s = analyse_clustering(series({1, 2, 3}), params());
  EXPECT_TRUE(s.light.has_value());
  EXPECT_FALSE(s.heavy.has_value());
}
