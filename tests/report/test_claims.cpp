// The claims table's rules: each verdict follows from the data, and flips when the data do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "report/Claims.hpp"

using namespace granclock::report;

namespace {

std::vector<StatePoint> grid(std::initializer_list<StatePoint> pts) {
  return pts;
}

}  // namespace

TEST(Claims, ThreeStatesNeedsAllThree) {
  auto pts = grid({{0.6, 0.2, "ASY"}, {0.65, 0.2, "OSC"}, {0.8, 0.2, "HOM"}});
  EXPECT_EQ(three_states(pts).verdict, Verdict::Reproduced);
  pts[1].state = "HOM";  // every point decided, no OSC: contradicted
  EXPECT_EQ(three_states(pts).verdict, Verdict::NotReproduced);
  pts[1].state = "undecided";  // might have been OSC with a longer run
  EXPECT_EQ(three_states(pts).verdict, Verdict::NotDetermined);
  pts[1].state = "pending";
  EXPECT_EQ(three_states(pts).verdict, Verdict::NotDetermined);
  EXPECT_EQ(three_states({}).verdict, Verdict::NotDetermined);
}

TEST(Claims, ThresholdFallsFromOrderedIntervals) {
  // phi 0.1: ASY up to 0.7, OSC at 0.8; phi 0.2: ASY 0.6, OSC 0.65; phi 0.3: OSC at 0.6.
  auto pts = grid({{0.7, 0.1, "ASY"},
                   {0.8, 0.1, "OSC"},
                   {0.6, 0.2, "ASY"},
                   {0.65, 0.2, "OSC"},
                   {0.7, 0.2, "HOM"},
                   {0.6, 0.3, "OSC"}});
  const auto r = threshold_falls(pts, {0.1, 0.2, 0.3});
  EXPECT_EQ(r.verdict, Verdict::Reproduced) << r.found;
  // phi 0.3 ASY at 0.65 above phi 0.2's OSC at 0.65: the threshold at 0.3 is above 0.65 >= the one at 0.2.
  pts.back() = {0.65, 0.3, "ASY"};
  pts.push_back({0.7, 0.3, "OSC"});
  EXPECT_EQ(threshold_falls(pts, {0.1, 0.2, 0.3}).verdict, Verdict::NotReproduced);
  // Without an ASY point below phi 0.1's OSC, its threshold is only bounded above: not determined.
  auto open = grid({{0.8, 0.1, "OSC"}, {0.6, 0.2, "ASY"}, {0.65, 0.2, "OSC"}, {0.6, 0.3, "OSC"}});
  EXPECT_EQ(threshold_falls(open, {0.1, 0.2, 0.3}).verdict, Verdict::NotDetermined);
  // No OSC at 0.1 but ASY up to 0.8: t(0.1) > 0.8 >= t(0.2).
  auto lower = grid({{0.8, 0.1, "ASY"}, {0.6, 0.2, "ASY"}, {0.65, 0.2, "OSC"}, {0.6, 0.3, "OSC"}});
  EXPECT_EQ(threshold_falls(lower, {0.1, 0.2, 0.3}).verdict, Verdict::Reproduced);
  // A HOM point below phi 0.2's OSC is not an ASY point: it gives no lower bound.
  auto hom = grid({{0.7, 0.1, "HOM"}, {0.8, 0.1, "OSC"}, {0.6, 0.2, "ASY"}, {0.65, 0.2, "OSC"}, {0.6, 0.3, "OSC"}});
  EXPECT_EQ(threshold_falls(hom, {0.1, 0.2, 0.3}).verdict, Verdict::NotDetermined);
}

TEST(Claims, NoOscillationAbove) {
  auto pts = grid({{0.6, 0.5, "OSC"}, {0.6, 0.6, "ASY"}, {0.8, 0.6, "HOM"}});
  EXPECT_EQ(no_oscillation_above(pts, 0.5).verdict, Verdict::Reproduced);  // 0.5 itself is not above
  pts[2].state = "OSC";
  EXPECT_EQ(no_oscillation_above(pts, 0.5).verdict, Verdict::NotReproduced);
  pts[2].state = "undecided";
  EXPECT_EQ(no_oscillation_above(pts, 0.5).verdict, Verdict::NotDetermined);
  EXPECT_EQ(no_oscillation_above(grid({{0.6, 0.2, "ASY"}}), 0.5).verdict, Verdict::NotDetermined);
}

TEST(Claims, LightFirstIsASignTest) {
  EXPECT_EQ(light_leave_first(0, 0).verdict, Verdict::NotDetermined);
  EXPECT_EQ(light_leave_first(5, 5).verdict, Verdict::Reproduced);     // p = 1/32
  EXPECT_EQ(light_leave_first(4, 4).verdict, Verdict::NotDetermined);  // p = 1/16
  EXPECT_EQ(light_leave_first(4, 5).verdict, Verdict::NotDetermined);  // p = 6/32 = 0.19
  EXPECT_EQ(light_leave_first(3, 3).verdict, Verdict::NotDetermined);  // p = 1/8
  EXPECT_EQ(light_leave_first(0, 5).verdict, Verdict::NotReproduced);  // p = 1/32 the other way
  EXPECT_EQ(light_leave_first(9, 10).verdict, Verdict::Reproduced);    // p = 11/1024
}

TEST(Claims, StepStatsCountReversals) {
  const auto s = step_stats({1, 1, -1, -1, 1});
  EXPECT_EQ(s.steps, 5);
  EXPECT_EQ(s.pairs, 4);
  EXPECT_EQ(s.reversals, 2);
  EXPECT_EQ(step_stats({}).pairs, 0);
}

TEST(Claims, DeterministicOrderAndDirection) {
  EXPECT_EQ(deterministic_ordered("OSC", step_stats({1, 1, 1, 1})).verdict, Verdict::Reproduced);
  EXPECT_EQ(deterministic_ordered("OSC", step_stats({1, 1, -1, 1})).verdict, Verdict::NotReproduced);
  EXPECT_EQ(deterministic_ordered("OSC", step_stats({1, 1})).verdict, Verdict::NotDetermined);
  EXPECT_EQ(deterministic_ordered("HOM", step_stats({})).verdict, Verdict::NotDetermined);
  EXPECT_EQ(direction_from_asymmetry({1, 1, 1}, {-1, -1, -1}).verdict, Verdict::Reproduced);
  EXPECT_EQ(direction_from_asymmetry({1, 1, 1}, {1, 1, 1}).verdict, Verdict::NotReproduced);
  EXPECT_EQ(direction_from_asymmetry({1, 1, 1}, {-1}).verdict, Verdict::NotDetermined);
}

TEST(Claims, NoiseIrregularLikeMd) {
  const StepStats md{21, 20, 10};  // half of the step pairs reverse
  EXPECT_EQ(noise_irregular_like_md({41, 40, 19}, md).verdict, Verdict::Reproduced);
  EXPECT_EQ(noise_irregular_like_md({41, 40, 0}, md).verdict, Verdict::NotReproduced);   // ordered model
  EXPECT_EQ(noise_irregular_like_md({41, 40, 39}, md).verdict, Verdict::NotReproduced);  // z = 4.5
  EXPECT_EQ(noise_irregular_like_md({41, 40, 19}, {3, 2, 1}).verdict, Verdict::NotDetermined);
  EXPECT_EQ(noise_irregular_like_md({41, 40, 19}, {21, 20, 0}).verdict, Verdict::NotReproduced);  // ordered MD
}

TEST(Claims, DOscIsNamedButNeverCountedAsOsc) {
  // d-OSC above phi_h = 0.5 (one species oscillating over an anchored cluster) is a decided state
  // that is not OSC: the claim holds, and what was found says so.
  auto pts = grid({{0.6, 0.6, "d-OSC"}, {0.8, 0.6, "HOM"}});
  const auto r = no_oscillation_above(pts, 0.5);
  EXPECT_EQ(r.verdict, Verdict::Reproduced);
  EXPECT_NE(r.found.find("1 d-OSC"), std::string::npos) << r.found;
  // Nor does it set the OSC threshold: at phi 0.2 only OSC counts.
  auto th = grid({{0.6, 0.1, "ASY"}, {0.7, 0.1, "OSC"}, {0.6, 0.2, "d-OSC"}, {0.65, 0.2, "OSC"}});
  EXPECT_NE(threshold_falls(th, {0.1, 0.2}).found.find("phi_h = 0.2: <= 0.65"), std::string::npos)
      << threshold_falls(th, {0.1, 0.2}).found;
}

TEST(Claims, VerdictsStateThePointsAndRunsTheyRestOn) {
  StatePoint a{0.6, 0.2, "ASY"}, b{0.8, 0.2, "HOM"}, c{0.65, 0.2, "OSC"};
  a.replicas = 3;
  b.replicas = 4;
  c.replicas = 5;
  EXPECT_EQ(power_text({a, b, c}), "3 points, 12 runs");
  EXPECT_NE(three_states({a, b, c}).found.find("3 points, 12 runs"), std::string::npos);
  c.state = "pending";  // a point with no run complete adds none
  EXPECT_EQ(power_text({a, c}), "2 points, 3 runs");
}

TEST(Claims, IntervalDecreasesIsAPooledTrendTestThatFlipsWithTheData) {
  // Two runs whose dwells shrink: S = -10 and -6 (n = 5 and 4), variances 50/3... pooled z < -1.96.
  const std::vector<std::vector<double>> shrinking{{50, 40, 30, 20, 10}, {9, 7, 5, 3}, {5, 4}};
  const auto down = interval_decreases(shrinking);
  EXPECT_EQ(down.verdict, Verdict::Reproduced) << down.found;
  EXPECT_NE(down.found.find("2 runs"), std::string::npos) << down.found;  // the run of 2 dwells carries no trend
  std::vector<std::vector<double>> growing = shrinking;
  for (auto& d : growing) std::reverse(d.begin(), d.end());
  EXPECT_EQ(interval_decreases(growing).verdict, Verdict::NotReproduced);
  EXPECT_EQ(interval_decreases({{3, 1, 2, 5, 4}}).verdict, Verdict::NotDetermined);  // no clear trend
  EXPECT_EQ(interval_decreases({{1, 2}}).verdict, Verdict::NotDetermined);
}

TEST(Claims, TwoStableCyclesAndNoChaosFlipsWithEachFact) {
  const std::vector<CycleFacts> both{{"1-2-3", true, true, 1e-4}, {"3-2-1", true, true, 1e-4}};
  EXPECT_EQ(two_stable_cycles_no_chaos(both, 7e-15, 6e-15).verdict, Verdict::Reproduced);
  EXPECT_EQ(two_stable_cycles_no_chaos(both, -1e-6, 1e-7).verdict, Verdict::Reproduced);
  EXPECT_EQ(two_stable_cycles_no_chaos(both, 0.05, 0.001).verdict, Verdict::NotReproduced);  // chaos
  auto one_unstable = both;
  one_unstable[1] = {"3-2-1", true, false, 1.3};
  EXPECT_EQ(two_stable_cycles_no_chaos(one_unstable, 0, 1e-9).verdict, Verdict::NotReproduced);
  EXPECT_EQ(two_stable_cycles_no_chaos({both[0]}, 0, 1e-9).verdict, Verdict::NotDetermined);
  EXPECT_EQ(two_stable_cycles_no_chaos({both[0], both[0]}, 0, 1e-9).verdict, Verdict::NotDetermined);  // one direction
  EXPECT_EQ(two_stable_cycles_no_chaos(both, std::nan(""), std::nan("")).verdict, Verdict::NotDetermined);
  EXPECT_EQ(two_stable_cycles_no_chaos({}, 0, 1e-9).verdict, Verdict::NotDetermined);
}

TEST(Claims, NoiseInducesHoppingFlipsWithEachFact) {
  EXPECT_EQ(noise_induces_hopping({{0, 100, 0}, {2.8, 200, 90}}).verdict, Verdict::Reproduced);
  EXPECT_EQ(noise_induces_hopping({{0, 100, 3}, {2.8, 200, 90}}).verdict, Verdict::NotReproduced);
  EXPECT_EQ(noise_induces_hopping({{0, 100, 0}, {2.8, 200, 0}}).verdict, Verdict::NotReproduced);
  EXPECT_EQ(noise_induces_hopping({{0, 5, 0}, {2.8, 200, 90}}).verdict, Verdict::NotDetermined);  // too few
  EXPECT_EQ(noise_induces_hopping({{2.8, 200, 90}}).verdict, Verdict::NotDetermined);
  EXPECT_EQ(noise_induces_hopping({}).verdict, Verdict::NotDetermined);
}
