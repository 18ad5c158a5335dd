// A phase-diagram point from its replicas (docs/MODEL.md §6.4): shares with Wilson intervals, a
// significant majority only when its interval lies above 1/2, the censored lifetime estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/Ensemble.hpp"

using namespace granclock::analysis;

namespace {

std::vector<ReplicaResult> replicas(const std::vector<std::string>& states, double analysed = 100) {
  std::vector<ReplicaResult> r;
  r.reserve(states.size());
  for (const auto& s : states) r.push_back({s, {}, {analysed}, analysed});
  return r;
}

const StateShare& share(const EnsemblePoint& e, const std::string& state) {
  for (const auto& s : e.shares)
    if (s.state == state) return s;
  throw std::runtime_error("no share " + state);
}

}  // namespace

TEST(Ensemble, EveryStateHasAShareAndTheyAddUp) {
  const auto e = summarise_ensemble(replicas({"OSC", "OSC", "d-OSC", "SLOW"}));
  ASSERT_EQ(e.shares.size(), state_names().size());
  double sum = 0;
  for (const auto& s : e.shares) sum += s.fraction;
  EXPECT_DOUBLE_EQ(sum, 1.0);
  EXPECT_EQ(share(e, "OSC").runs, 2);
  EXPECT_EQ(share(e, "d-OSC").runs, 1);  // d-OSC is its own state, never counted as OSC
  EXPECT_EQ(share(e, "ASY").runs, 0);
  EXPECT_DOUBLE_EQ(share(e, "ASY").ci.lo, 0.0);
  EXPECT_GT(share(e, "ASY").ci.hi, 0.3);  // 0 of 4 does not rule out a third
  EXPECT_EQ(e.majority, "undecided");     // 2 of 4 is not more than half
}

TEST(Ensemble, AMajorityIsSignificantOnlyWhenItsIntervalIsAboveOneHalf) {
  // Wilson lower bounds at 95 %: 3/3 0.438, 4/4 0.510, 8/10 0.490, 9/10 0.596.
  EXPECT_FALSE(summarise_ensemble(replicas({"ASY", "ASY", "ASY"})).significant);
  EXPECT_TRUE(summarise_ensemble(replicas({"ASY", "ASY", "ASY", "ASY"})).significant);
  std::vector<std::string> eight(8, "HOM"), nine(9, "HOM");
  eight.insert(eight.end(), {"OSC", "OSC"});
  nine.emplace_back("OSC");
  const auto e8 = summarise_ensemble(replicas(eight)), e9 = summarise_ensemble(replicas(nine));
  EXPECT_EQ(e8.majority, "HOM");
  EXPECT_FALSE(e8.significant);
  EXPECT_TRUE(e9.significant);
  // An undecided majority names no state: never significant.
  EXPECT_FALSE(summarise_ensemble(replicas({"undecided", "undecided", "undecided", "undecided"})).significant);
}

TEST(Ensemble, LifetimesPoolAllReplicasAndSayWhenTheyExceedTheRun) {
  std::vector<ReplicaResult> r{{"OSC", {10, 20}, {5}, 100}, {"OSC", {30}, {15}, 100}};
  const auto e = summarise_ensemble(r);
  EXPECT_EQ(e.lifetime.completed, 3);
  EXPECT_EQ(e.lifetime.censored, 2);
  EXPECT_DOUBLE_EQ(e.lifetime.mean, 80.0 / 3);
  EXPECT_DOUBLE_EQ(e.run_length, 100);
  EXPECT_FALSE(e.lifetime_beyond_run);
  EXPECT_FALSE(e.lifetime_is_bound);
  // Clusters that never ended: the estimate is a lower bound, 2T / chi2_0.95(2) = T / 2.996. Three
  // full-run clusters bound it above a run (3e4 / 2.996 > 1e4): "ASY" only means no change seen.
  const auto still = summarise_ensemble(replicas({"ASY", "ASY", "ASY"}, 1e4));
  EXPECT_TRUE(std::isnan(still.lifetime.mean));
  EXPECT_TRUE(still.lifetime_is_bound);
  EXPECT_GT(still.lifetime.ci.lo, 1e4);
  EXPECT_TRUE(still.lifetime_beyond_run);
  // Two are not enough at 95 % (2e4 / 2.996 < 1e4): a bound, but not beyond the run.
  const auto two = summarise_ensemble(replicas({"ASY", "ASY"}, 1e4));
  EXPECT_TRUE(two.lifetime_is_bound);
  EXPECT_LT(two.lifetime.ci.lo, 1e4);
  EXPECT_FALSE(two.lifetime_beyond_run);
  // A cluster that formed late and was cut by the run's end: a short bound, nothing beyond the run.
  const auto late = summarise_ensemble({{"HOM", {}, {}, 1e4}, {"ASY", {}, {500}, 1e4}, {"HOM", {}, {}, 1e4}});
  EXPECT_TRUE(late.lifetime_is_bound);
  EXPECT_NEAR(late.lifetime.ci.lo, 1000 / 5.991464547107979, 1e-9);  // chi2_0.95(2) = 5.9915
  EXPECT_FALSE(late.lifetime_beyond_run);
  // One ending seen, but the lower bound exceeds a run: also beyond.
  const auto slow = summarise_ensemble({{"SLOW", {9000}, {9e4, 9e4, 9e4}, 1e4}});
  EXPECT_GT(slow.lifetime.ci.lo, 1e4);
  EXPECT_TRUE(slow.lifetime_beyond_run);
  EXPECT_FALSE(slow.lifetime_is_bound);
  // No cluster at all (HOM): no lifetime, and nothing beyond the run.
  const auto hom = summarise_ensemble({{"HOM", {}, {}, 100}});
  EXPECT_EQ(hom.lifetime.completed + hom.lifetime.censored, 0);
  EXPECT_FALSE(hom.lifetime_beyond_run);
  EXPECT_FALSE(hom.lifetime_is_bound);
}

// The flux model's seeds have no summary.json: their result comes from the cluster analysis itself,
// with the first and last episodes censored where the run cut them.
TEST(Ensemble, AReplicaFromItsClusterAnalysisCensorsTheEpisodesTheRunCut) {
  granclock::CountSeries c;
  c.K = 3;
  for (int t = 0; t < 30; ++t) {
    std::vector<double> nl(3, 10.0), nh(3, 0.0), T(3, 1.0);
    nl[static_cast<std::size_t>(t / 10)] = 80;  // the cluster in 1, then 2, then 3, 10 samples each
    c.push(t, nl, nh, T);
  }
  ClusteringParams p;
  p.N0 = 100;
  const auto s = analyse_clustering(c, p);
  const auto r = replica_result(s);
  EXPECT_EQ(r.state, to_string(s.state));
  ASSERT_EQ(r.complete.size(), 1U);
  EXPECT_DOUBLE_EQ(r.complete[0], 10.0);  // the cluster in 2: from t = 10 to the first sample of 3's
  EXPECT_EQ(r.censored.size(), 2U);       // in 1 from the start, in 3 to the end
  EXPECT_DOUBLE_EQ(r.analysed, 29.0);
  const auto e = summarise_ensemble(std::vector<ReplicaResult>{r});
  EXPECT_EQ(e.lifetime.completed, 1);
  EXPECT_EQ(e.lifetime.censored, 2);
}

TEST(Ensemble, AFigureColoursByTheEstimateOrItsLowerBoundAndNeverByZero) {
  EXPECT_DOUBLE_EQ(shown_lifetime(summarise_ensemble({{"OSC", {10, 20}, {}, 100}})), 15.0);
  const auto cut = summarise_ensemble({{"ASY", {}, {100}, 100}});
  EXPECT_DOUBLE_EQ(shown_lifetime(cut), cut.lifetime.ci.lo);
  EXPECT_GT(shown_lifetime(cut), 0);
  // No cluster, or a cluster seen at the last sample only (duration 0): nothing a log scale can show.
  EXPECT_TRUE(std::isnan(shown_lifetime(summarise_ensemble({{"HOM", {}, {}, 100}}))));
  EXPECT_TRUE(std::isnan(shown_lifetime(summarise_ensemble({{"SLOW", {}, {0.0}, 100}}))));
}
