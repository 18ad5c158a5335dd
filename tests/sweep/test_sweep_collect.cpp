// Collection: phase_diagram.csv (one row per complete run), the majority state per point, and
// the figure (PNG, SVG) from gnuplot.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sstream>

#include "sweep/Collect.hpp"
#include "sweep/RunStore.hpp"
#include "sweep_test_util.hpp"

using namespace granclock;
using namespace granclock::sweep;
using namespace granclock::sweep::test;
namespace fs = std::filesystem;

namespace {

// Makes a run complete by hand, as a finished attempt would have left it.
void complete(const RunStore& store, const SweepRun& run, const std::string& state, double runtime) {
  const auto d = store.run_dir(run);
  prepare_attempt(d, run);
  nlohmann::json s{{"state", state},        {"switches", state == "OSC" ? 5 : 0}, {"reversal_fraction", nullptr},
                   {"mean_dwell", nullptr}, {"clustered_fraction", 0.5},          {"mean_max_fraction", 0.75}};
  if (state == "OSC") {
    s["reversal_fraction"] = 0.25;
    s["mean_dwell"] = 1234.5;
  }
  write_text(d / "out" / "summary.json", s.dump());
  mark_complete(d, run, {{"wall_seconds", runtime}});
}

void fail(const RunStore& store, const SweepRun& run) {
  const auto d = store.run_dir(run);
  prepare_attempt(d, run);
  mark_failed(d, run, {{"reason", "exit status 1"}});
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

const char* kPlan = R"([sweep]
model = "flux"
replicas = 3
axes.gas.phi_h = [0.1, 0.5]
axes.drive.v_prime = [0.5, 1.0]
)";

}  // namespace

TEST(SweepMajority, MoreThanHalfElseUndecided) {
  EXPECT_EQ(majority_state({"OSC"}), "OSC");
  EXPECT_EQ(majority_state({"OSC", "OSC", "HOM"}), "OSC");
  EXPECT_EQ(majority_state({"ASY", "HOM", "OSC"}), "undecided");
  EXPECT_EQ(majority_state({"ASY", "HOM"}), "undecided");
  EXPECT_EQ(majority_state({"HOM", "HOM", "ASY", "ASY"}), "undecided");
  EXPECT_EQ(majority_state({"undecided", "undecided", "OSC"}), "undecided");
}

TEST(SweepCollect, TableHasOneRowPerCompleteRunAndStatesAreMajorities) {
  TempDir tmp;
  const auto plan = parse_plan(kPlan, "p.toml");
  const auto runs = expand_plan(plan);
  ASSERT_EQ(runs.size(), 12u);
  const RunStore store(tmp.path());
  // Point 0 (phi_h 0.1, v' 0.5): OSC, OSC, HOM -> OSC.  Point 1: ASY, HOM, OSC -> undecided.
  // Point 2: HOM, HOM complete, third failed -> HOM (2 of 2).  Point 3: nothing complete.
  const char* states[] = {"OSC", "OSC", "HOM", "ASY", "HOM", "OSC", "HOM", "HOM"};
  for (int i = 0; i < 8; ++i) complete(store, runs[i], states[i], 0.5 + i);
  fail(store, runs[8]);
  const auto res = collect(plan, runs, store, true);
  EXPECT_EQ(res.rows, 8);
  EXPECT_EQ(res.failed, 1);
  EXPECT_EQ(res.pending, 3);

  const auto table = lines(slurp(tmp / "phase_diagram.csv"));
  ASSERT_EQ(table.size(), 9u);
  EXPECT_EQ(table[0],
            "index,point,replica,id,gas.phi_h,drive.v_prime,seed,state,switches,reversal_fraction,mean_dwell,"
            "clustered_fraction,mean_max_fraction,runtime_s");
  EXPECT_EQ(table[1], fmt::format("0,0,0,{},0.1,0.5,{},OSC,5,0.25,1234.5,0.5,0.75,0.5", runs[0].id, runs[0].seed));
  EXPECT_EQ(table[3], fmt::format("2,0,2,{},0.1,0.5,{},HOM,0,,,0.5,0.75,2.5", runs[2].id, runs[2].seed));
  EXPECT_EQ(table[8], fmt::format("7,2,1,{},0.5,0.5,{},HOM,0,,,0.5,0.75,7.5", runs[7].id, runs[7].seed));

  const auto st = lines(slurp(tmp / "phase_diagram_states.csv"));
  ASSERT_EQ(st.size(), 4u);  // header + points 0..2; point 3 has no complete run
  EXPECT_EQ(st[0], "point,gas.phi_h,drive.v_prime,x,y,state,votes,replicas_complete");
  EXPECT_EQ(st[1], "0,0.1,0.5,0.5,0.1,OSC,2,3");  // x = v', y = phi_h, whatever the plan's order
  EXPECT_EQ(st[2], "1,0.1,1,1,0.1,undecided,0,3");
  EXPECT_EQ(st[3], "2,0.5,0.5,0.5,0.5,HOM,2,2");

  ASSERT_TRUE(res.plotted) << res.plot_note;
  for (const char* f : {"phase_diagram.gp", "phase_diagram.png", "phase_diagram.svg"}) {
    ASSERT_TRUE(fs::exists(tmp / f)) << f;
    EXPECT_GT(fs::file_size(tmp / f), 500u) << f;
  }
  const auto svg = slurp(tmp / "phase_diagram.svg");
  for (const char* label : {"OSC", "HOM", "undecided", "drive.v_prime", "gas.phi_h"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  EXPECT_EQ(svg.find(">ASY<"), std::string::npos);  // no point is ASY by majority: no legend entry
}

TEST(SweepCollect, CollectingTwiceGivesTheSameTable) {
  TempDir tmp;
  const auto plan = parse_plan(kPlan, "p.toml");
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  for (const auto& r : runs) complete(store, r, "ASY", 1.0);
  (void)collect(plan, runs, store, false);
  const auto first = slurp(tmp / "phase_diagram.csv");
  (void)collect(plan, runs, store, false);
  EXPECT_EQ(slurp(tmp / "phase_diagram.csv"), first);
  EXPECT_FALSE(fs::exists(tmp / "phase_diagram.png"));  // plot = false
}

TEST(SweepCollect, OneAxisAndCategoricalAxesAreDrawn) {
  TempDir tmp;
  const auto plan = parse_plan("[sweep]\nmodel = \"flux\"\naxes.flux.law = [\"paper\", \"eggers\"]\n", "p");
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  complete(store, runs[0], "OSC", 1);
  complete(store, runs[1], "HOM", 1);
  const auto res = collect(plan, runs, store, true);
  EXPECT_TRUE(res.plotted);
  EXPECT_NE(slurp(tmp / "phase_diagram.gp").find("set xtics (\"paper\" 0, \"eggers\" 1)"), std::string::npos);
  EXPECT_TRUE(fs::exists(tmp / "phase_diagram.svg"));
}

TEST(SweepCollect, ThreeAxesGiveTablesButNoFigure) {
  TempDir tmp;
  const auto plan = parse_plan(
      "[sweep]\nmodel = \"flux\"\naxes.gas.phi_h = [0.1]\naxes.drive.v_prime = [0.5]\naxes.gas.e = [0.9, 0.8]\n", "p");
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  for (const auto& r : runs) complete(store, r, "HOM", 1);
  const auto res = collect(plan, runs, store, true);
  EXPECT_EQ(res.rows, 2);
  EXPECT_FALSE(res.plotted);
  EXPECT_NE(res.plot_note.find("3 axes"), std::string::npos);
  EXPECT_FALSE(fs::exists(tmp / "phase_diagram.png"));
}
