// summary.json's keys (io/SummaryKeys.hpp): every key the readers use is one the writer writes.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "core/Config.hpp"
#include "io/RunOutput.hpp"
#include "io/Summary.hpp"
#include "io/SummaryKeys.hpp"

namespace granclock {
namespace {

// 300 light and 100 heavy spheres in K = 3; each species' cluster hops 1 -> 2 -> 3 -> 1, the
// heavy one a stretch later, so both series switch and clusters dissolve.
CountSeries hopping_clusters() {
  CountSeries c;
  c.K = 3;
  const auto spread = [](double N, int w) {
    std::vector<double> n(3, N * 0.05);
    n[static_cast<std::size_t>(w)] = N * 0.9;
    return n;
  };
  int t = 0;
  for (int stretch = 0; stretch < 8; ++stretch) {
    for (int i = 0; i < 400; ++i, ++t) {
      c.push(t, spread(300, stretch % 3), spread(100, (stretch + (i < 100 ? 2 : 0)) % 3), std::vector<double>(3, 1.0));
    }
  }
  return c;
}

TEST(SummaryKeys, EveryDeclaredKeyIsWritten) {
  Config cfg;
  cfg.cell.K = 3;
  cfg.gas.N0 = 400;
  cfg.gas.phi_h = 0.25;
  cfg.run.t_skip = 100;
  cfg.run.t_end = 3200;
  cfg.run.dt_sample = 1;
  const nlohmann::json j = run_summary(cfg, hopping_clusters(), "md", nlohmann::json::object());
  for (const char* key : summary_key::kTopLevel) EXPECT_TRUE(j.contains(key)) << key << " not written";
  ASSERT_GE(j[summary_key::kSwitches].get<int>(), 2) << j.dump(1);  // the series does switch
  for (const char* species : {summary_key::kLight, summary_key::kHeavy}) {
    ASSERT_TRUE(j.contains(species)) << species;
    EXPECT_TRUE(j[species].contains(summary_key::kSwitches)) << species;
    EXPECT_TRUE(j[species].contains(summary_key::kDwellTimes)) << species;
  }
  for (const char* key : {summary_key::kComplete, summary_key::kCensored})
    EXPECT_TRUE(j[summary_key::kClusterLifetimes].contains(key)) << key;
  for (const char* key : {summary_key::kList, summary_key::kLightHalfFirst, summary_key::kDecided})
    EXPECT_TRUE(j[summary_key::kDissolutions].contains(key)) << key;
  EXPECT_EQ(j[summary_key::kModel], "md");
  // Read back as an ensemble's replica: the state and lifetimes the writer wrote.
  const analysis::ReplicaResult r = replica_result(j);
  EXPECT_EQ(r.state, j[summary_key::kState].get<std::string>());
  EXPECT_EQ(r.complete.size(), j[summary_key::kClusterLifetimes][summary_key::kComplete].size());
  EXPECT_GT(r.analysed, 0.0);
}

}  // namespace
}  // namespace granclock
