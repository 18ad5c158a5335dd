// The report's MD points from runs with replicas: one point per (v', phi_h), its state the
// replicas' majority, with the shares the pies are drawn from.
#include <gtest/gtest.h>

#include "report/ReproduceReport.hpp"

using namespace granclock;
using namespace granclock::report;

namespace {

RunResult run(double v, double phi, const std::string& state) {
  RunResult r;
  r.config.drive.v_prime = v;
  r.config.gas.phi_h = phi;
  r.complete = state != "pending";
  if (r.complete) r.summary = {{"state", state}};
  return r;
}

}  // namespace

TEST(ReproduceReport, ReplicasOfAPointVoteAndPendingOnesDoNot) {
  const std::vector<RunResult> runs{run(0.6, 0.2, "OSC"), run(0.6, 0.2, "OSC"),     run(0.6, 0.2, "d-OSC"),
                                    run(0.8, 0.2, "HOM"), run(0.8, 0.2, "pending"), run(0.8, 0.2, "HOM"),
                                    run(0.7, 0.2, "ASY"), run(0.7, 0.2, "HOM"),     run(0.9, 0.2, "pending")};
  const auto pts = state_points(runs);
  ASSERT_EQ(pts.size(), 4u);
  EXPECT_EQ(pts[0].state, "OSC");
  EXPECT_EQ(pts[0].replicas, 3);
  EXPECT_EQ(pts[0].votes, 2);
  EXPECT_FALSE(pts[0].significant);
  EXPECT_EQ(pts[0].shares, (std::vector<std::pair<std::string, int>>{{"OSC", 2}, {"d-OSC", 1}}));
  EXPECT_EQ(pts[1].state, "HOM");  // 2 of the 2 complete
  EXPECT_EQ(pts[1].replicas, 2);
  EXPECT_EQ(pts[2].state, "undecided");  // a tie is no majority
  EXPECT_EQ(pts[3].state, "pending");
}
