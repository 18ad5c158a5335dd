// Collection: phase_diagram.csv (one row per complete run), the majority state per point, and
// the figure (PNG, SVG) from gnuplot.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <map>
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
// Lifetimes (complete, censored) as analyse_clustering would have found them, over t = 0 .. 100.
void complete(const RunStore& store, const SweepRun& run, const std::string& state, double runtime,
              const std::vector<double>& lived = {}, const std::vector<double>& cut = {}) {
  const auto d = store.run_dir(run);
  prepare_attempt(d, run);
  nlohmann::json s{{"state", state},        {"switches", state == "OSC" ? 5 : 0}, {"reversal_fraction", nullptr},
                   {"mean_dwell", nullptr}, {"clustered_fraction", 0.5},          {"mean_max_fraction", 0.75}};
  s["cluster_lifetimes"] = {{"series", "all"}, {"complete", lived}, {"censored", cut}};
  s["t_analysed"] = {0.0, 100.0};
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
            "clustered_fraction,mean_max_fraction,light_switches,heavy_switches,lifetimes_complete,"
            "lifetimes_censored,runtime_s");
  EXPECT_EQ(table[1],
            fmt::format("0,0,0,{},0.1,0.5,{},OSC,5,0.25,1234.5,0.5,0.75,,,0,0,0.5", runs[0].id, runs[0].seed));
  EXPECT_EQ(table[3], fmt::format("2,0,2,{},0.1,0.5,{},HOM,0,,,0.5,0.75,,,0,0,2.5", runs[2].id, runs[2].seed));
  EXPECT_EQ(table[8], fmt::format("7,2,1,{},0.5,0.5,{},HOM,0,,,0.5,0.75,,,0,0,7.5", runs[7].id, runs[7].seed));

  const auto st = lines(slurp(tmp / "phase_diagram_states.csv"));
  ASSERT_EQ(st.size(), 4u);  // header + points 0..2; point 3 has no complete run
  const auto starts = [](const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; };
  EXPECT_TRUE(starts(st[0],
                     "point,gas.phi_h,drive.v_prime,x,y,state,votes,replicas_complete,significant,n_ASY,"
                     "frac_ASY,lo_ASY,hi_ASY,n_HOM"))
      << st[0];
  // x = v', y = phi_h, whatever the plan's order; 2 of 3 is a majority, not a significant one.
  EXPECT_TRUE(starts(st[1], "0,0.1,0.5,0.5,0.1,OSC,2,3,0,")) << st[1];
  EXPECT_TRUE(starts(st[2], "1,0.1,1,1,0.1,undecided,0,3,0,1,")) << st[2];  // one replica each: no majority
  EXPECT_TRUE(starts(st[3], "2,0.5,0.5,0.5,0.5,HOM,2,2,0,")) << st[3];

  ASSERT_TRUE(res.plotted) << res.plot_note;
  for (const char* f : {"phase_diagram.gp", "phase_diagram.png", "phase_diagram.svg"}) {
    ASSERT_TRUE(fs::exists(tmp / f)) << f;
    EXPECT_GT(fs::file_size(tmp / f), 500u) << f;
  }
  const auto svg = slurp(tmp / "phase_diagram.svg");
  for (const char* label : {"OSC", "HOM", "ASY", "drive.v_prime", "gas.phi_h"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  EXPECT_EQ(svg.find(">undecided<"), std::string::npos);           // no replica is undecided: no legend entry
  EXPECT_EQ(svg.find("significant majority"), std::string::npos);  // no majority is significant
  for (const char* f : {"phase_diagram_lifetime.gp", "phase_diagram_lifetime.png", "phase_diagram_lifetime.svg"})
    EXPECT_TRUE(fs::exists(tmp / f)) << f;
}

namespace {

// One states-file row as column name -> text.
std::map<std::string, std::string> row_of(const std::string& header, const std::string& row) {
  std::map<std::string, std::string> m;
  std::istringstream h(header), r(row);
  for (std::string k, v; std::getline(h, k, ',');) {
    std::getline(r, v, ',');
    m[k] = v;
  }
  return m;
}

}  // namespace

TEST(SweepCollect, SharesCarryWilsonIntervalsAndOnlyANearUnanimousMajorityIsSignificant) {
  TempDir tmp;
  const auto plan = parse_plan("[sweep]\nmodel = \"flux\"\nreplicas = 5\naxes.drive.v_prime = [0.5, 1.0]\n", "p");
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  // Point 0: 5 of 5 ASY (Wilson lower bound 0.566 > 1/2: significant). Point 1: 4 OSC, 1 d-OSC (0.8,
  // lower bound 0.376: a majority, not significant).
  for (int i = 0; i < 5; ++i) complete(store, runs[i], "ASY", 1, {}, {100});
  for (int i = 5; i < 10; ++i) complete(store, runs[i], i == 9 ? "d-OSC" : "OSC", 1, {10, 30}, {5});
  (void)collect(plan, runs, store, true);
  const auto st = lines(slurp(tmp / "phase_diagram_states.csv"));
  ASSERT_EQ(st.size(), 3u);
  const auto asy = row_of(st[0], st[1]), osc = row_of(st[0], st[2]);
  EXPECT_EQ(asy.at("state"), "ASY");
  EXPECT_EQ(asy.at("significant"), "1");
  EXPECT_EQ(asy.at("n_ASY"), "5");
  EXPECT_NEAR(std::stod(asy.at("lo_ASY")), 0.5655, 1e-4);  // (n + z^2/2 - z sqrt(z^2/4)) / (n + z^2), n = 5
  EXPECT_EQ(osc.at("state"), "OSC");
  EXPECT_EQ(osc.at("significant"), "0");
  EXPECT_EQ(osc.at("n_d-OSC"), "1");
  EXPECT_DOUBLE_EQ(std::stod(osc.at("frac_OSC")), 0.8);
  EXPECT_NEAR(std::stod(osc.at("lo_OSC")), 0.3755, 1e-4);
  // Lifetimes: point 0 never saw a cluster end (5 censored runs of 100: beyond the run); point 1
  // saw 10 complete lifetimes, total exposure 5 * 45 = 225: mean 22.5.
  EXPECT_EQ(asy.at("lifetime"), "");
  EXPECT_EQ(asy.at("lifetime_beyond_run"), "1");
  EXPECT_EQ(asy.at("lifetime_is_bound"), "1");
  EXPECT_NEAR(std::stod(asy.at("lifetime_lo")), 500 / 2.995732273553991, 1e-9);  // 2T / chi2_0.95(2)
  EXPECT_DOUBLE_EQ(std::stod(osc.at("lifetime")), 22.5);
  EXPECT_EQ(osc.at("lifetimes_complete"), "10");
  EXPECT_EQ(osc.at("lifetimes_censored"), "5");
  EXPECT_EQ(osc.at("lifetime_beyond_run"), "0");
  EXPECT_EQ(osc.at("lifetime_is_bound"), "0");
  EXPECT_LT(std::stod(osc.at("lifetime_lo")), 22.5);
  EXPECT_GT(std::stod(osc.at("lifetime_hi")), 22.5);
  // The pies: wedges summing to a full turn per point, and the significant one ringed.
  const auto wedges = lines(slurp(tmp / "phase_diagram_wedges.csv"));
  ASSERT_EQ(wedges.size(), 4u);  // header, ASY at point 0, OSC and d-OSC at point 1
  double turn = 0;
  for (std::size_t i = 2; i < 4; ++i) {
    const auto w = row_of(wedges[0], wedges[i]);
    turn += std::stod(w.at("angle_to")) - std::stod(w.at("angle_from"));
  }
  EXPECT_NEAR(turn, 360.0, 1e-9);
  EXPECT_NE(slurp(tmp / "phase_diagram.svg").find("significant majority"), std::string::npos);
  EXPECT_NE(slurp(tmp / "phase_diagram_lifetime.svg").find("exceeds the run"), std::string::npos);
}

TEST(SweepCollect, LifetimeFigureIsDrawnWhenNoPointHasALifetimeToColour) {
  // Only HOM (no cluster) and a cluster of no duration: a log colour scale has nothing to show,
  // and the figure must still be drawn (gnuplot refuses an all-undefined or non-positive plot).
  TempDir tmp;
  const auto plan = parse_plan("[sweep]\nmodel = \"flux\"\naxes.drive.v_prime = [0.5, 1.0]\n", "p");
  const auto runs = expand_plan(plan);
  const RunStore store(tmp.path());
  complete(store, runs[0], "HOM", 1);
  complete(store, runs[1], "SLOW", 1, {}, {0.0});
  const auto res = collect(plan, runs, store, true);
  ASSERT_TRUE(res.plotted) << res.plot_note;
  EXPECT_TRUE(fs::exists(tmp / "phase_diagram_lifetime.png"));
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
