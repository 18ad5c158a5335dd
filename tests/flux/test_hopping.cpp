// Hopping between the two cycles: residences from a switch sequence, the exponential test's size
// and power, and the noisy model's map (none without noise, frequent at the paper's K).
#include "flux/Hopping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/Summary.hpp"

using namespace granclock;
using namespace granclock::flux;

TEST(Hopping, ResidencesAreTheTimesBetweenDirectionChangesWithCensoredEnds) {
  analysis::SeriesClustering s;
  s.steps = {+1, +1, -1, -1, -1, +1};
  for (int i = 0; i < 6; ++i) s.switch_list.push_back({10.0 * (i + 1), 1, 2});
  s.switches = 6;
  const auto r = cycle_residences(s, 0, 100);
  EXPECT_EQ(r.step_pairs, 5);
  EXPECT_EQ(r.reversals, 2);  // at t = 30 and t = 60
  EXPECT_EQ(r.complete, std::vector<double>{30});
  EXPECT_EQ(r.censored, (std::vector<double>{30, 40}));
}

TEST(Hopping, NoHopLeavesOneCensoredResidenceAndNoStepNone) {
  analysis::SeriesClustering s;
  s.steps = {+1, +1};
  s.switch_list = {{10, 1, 2}, {20, 2, 3}};
  const auto r = cycle_residences(s, 5, 50);
  EXPECT_TRUE(r.complete.empty());
  EXPECT_EQ(r.censored, std::vector<double>{45});
  EXPECT_TRUE(cycle_residences(analysis::SeriesClustering{}, 0, 10).censored.empty());
}

TEST(Hopping, ExponentialTestHasItsSizeAndRejectsUniformDurations) {
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> exp1(1.0);
  const int sets = 400;
  int rejected = 0;
  for (int k = 0; k < sets; ++k) {
    std::vector<double> d(100);
    double sum = 0;
    for (auto& x : d) sum += (x = exp1(rng));
    rejected += exponential_fit(d, sum / 100).p_value < 0.05 ? 1 : 0;
  }
  // The mean is fitted from the same data (dof = bins - 2): the size is about 0.05.
  const double se = std::sqrt(0.05 * 0.95 / sets);
  EXPECT_NEAR(rejected / double(sets), 0.05, 3 * se) << rejected;
  std::uniform_real_distribution<double> flat(0.0, 2.0);
  std::vector<double> u(200);
  for (auto& x : u) x = flat(rng);
  EXPECT_LT(exponential_fit(u, 1.0).p_value, 1e-3);
  EXPECT_TRUE(std::isnan(exponential_fit(std::vector<double>(10, 1.0), 1.0).p_value));
}

TEST(Hopping, NoHopsWithoutNoiseFrequentHopsAtThePapersKAndThreadsDoNotMatter) {
  Config cfg;  // phi_h = 0.2, v' = 0.85: the two cycles
  cfg.run.t_end = 1.5e5;
  cfg.run.t_skip = 2e4;
  cfg.run.seed = 11;
  const auto params = clustering_params(cfg);
  const auto one = hopping_map(cfg, {0.0, 2.8}, 2, params, 1);
  ASSERT_EQ(one.size(), 2U);
  EXPECT_EQ(one[0].pooled.reversals, 0);
  EXPECT_GT(one[0].pooled.step_pairs, 15);
  EXPECT_GT(one[1].pooled.step_pairs, 25);
  EXPECT_GT(one[1].reversal_ci.lo, 0.2) << one[1].reversal_fraction;  // irregular order
  const auto two = hopping_map(cfg, {0.0, 2.8}, 2, params, 2);
  EXPECT_EQ(two[1].pooled.reversals, one[1].pooled.reversals);
  EXPECT_EQ(two[1].pooled.complete, one[1].pooled.complete);
}
