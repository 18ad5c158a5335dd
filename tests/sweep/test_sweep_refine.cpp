// Refinement along an axis (docs/SWEEP.md): midpoints between neighbours whose majorities differ,
// down to STEP; refined points become runs like any other and are found again by a later call.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <chrono>
#include <thread>

#include "sweep/Refine.hpp"
#include "sweep/RunStore.hpp"
#include "sweep_test_util.hpp"

using namespace granclock;
using namespace granclock::sweep;
using namespace granclock::sweep::test;

namespace {

const char* kPlan = R"([sweep]
model = "flux"
replicas = 3
axes.gas.phi_h = [0.2, 0.5]
axes.drive.v_prime = [0.6, 0.8, 1.0]
)";

void complete(const RunStore& store, const SweepRun& run, const std::string& state) {
  const auto d = store.run_dir(run);
  prepare_attempt(d, run);
  write_text(d / "out" / "summary.json", nlohmann::json{{"state", state}}.dump());
  mark_complete(d, run, {{"wall_seconds", 1.0}});
}

double v_of(const std::vector<ConfigValue>& p) {
  return std::get<double>(p[1]);
}

}  // namespace

TEST(SweepRefine, SpecNamesTheAxisAndStepOrSaysWhatIsAllowed) {
  const auto plan = parse_plan(kPlan, "p.toml");
  const auto spec = parse_refine("drive.v_prime:0.025", plan);
  EXPECT_EQ(spec.axis, 1);
  EXPECT_DOUBLE_EQ(spec.step, 0.025);
  const auto error = [&](const std::string& t) {
    try {
      (void)parse_refine(t, plan);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("drive.v_prime").find("expected AXIS:STEP"), std::string::npos);
  EXPECT_NE(error("gas.e:0.1").find("not a numeric axis of the plan (numeric axes: gas.phi_h, drive.v_prime)"),
            std::string::npos);
  EXPECT_NE(error("drive.v_prime:0").find("must be a number > 0"), std::string::npos);
  EXPECT_NE(error("drive.v_prime:-1").find("must be a number > 0"), std::string::npos);
  EXPECT_NE(error("drive.v_prime:0.1x").find("must be a number > 0"), std::string::npos);
}

TEST(SweepRefine, MidpointsOnlyWhereNeighbouringMajoritiesDifferAndAreFartherThanTheStep) {
  const auto plan = parse_plan(kPlan, "p.toml");
  const auto runs = expand_plan(plan);
  // phi 0.2: ASY 0.6 | OSC 0.8 | OSC 1.0 ; phi 0.5: HOM, HOM, unknown (no run complete).
  const std::map<int, std::string> majority{{0, "ASY"}, {1, "OSC"}, {2, "OSC"}, {3, "HOM"}, {4, "HOM"}};
  auto fresh = refinement_points(runs, majority, parse_refine("drive.v_prime:0.05", plan));
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<double>(fresh[0][0]), 0.2);
  EXPECT_DOUBLE_EQ(v_of(fresh[0]), 0.7);  // rounded: not 0.7000000000000001
  EXPECT_TRUE(refinement_points(runs, majority, parse_refine("drive.v_prime:0.2", plan)).empty());  // gap = step
  // An undecided majority is a state like any other: a boundary worth resolving.
  auto m2 = majority;
  m2[2] = "undecided";
  EXPECT_EQ(refinement_points(runs, m2, parse_refine("drive.v_prime:0.05", plan)).size(), 2u);
}

TEST(SweepRefine, RefinedPointsAreRunsThatALaterCallFindsAgain) {
  TempDir tmp;
  const auto plan = parse_plan(kPlan, "p.toml");
  const RunStore store(tmp.path());
  auto runs = all_runs(plan, store);
  ASSERT_EQ(runs.size(), 18u);
  const char* states[] = {"ASY", "OSC", "OSC", "HOM", "HOM", "HOM"};
  for (const auto& r : runs) complete(store, r, states[r.point]);
  const auto spec = parse_refine("drive.v_prime:0.05", plan);
  auto fresh = refinement_points(runs, point_majorities(runs, store), spec);
  ASSERT_EQ(fresh.size(), 1u);
  add_refined_points(plan, store, fresh);
  runs = all_runs(plan, store);
  ASSERT_EQ(runs.size(), 21u);
  EXPECT_EQ(runs.back().point, 6);
  EXPECT_EQ(runs.back().index, 20);
  EXPECT_DOUBLE_EQ(runs.back().config.drive.v_prime, 0.7);
  EXPECT_EQ(runs.back().replica, 2);
  // A refined point's runs are those a plan with that value would have: the same ids and seeds.
  auto one = parse_plan("[sweep]\nmodel = \"flux\"\nreplicas = 3\naxes.gas.phi_h = [0.2]\naxes.drive.v_prime = [0.7]\n",
                        "q.toml");
  const auto direct = expand_plan(one);
  EXPECT_EQ(direct[0].id, runs[18].id);
  EXPECT_EQ(direct[2].seed, runs[20].seed);
  // The next round: 0.7 is OSC, so the boundary is (0.6, 0.7]: 0.65 next, then nothing below 0.05.
  for (int i = 18; i < 21; ++i) complete(store, runs[static_cast<std::size_t>(i)], "OSC");
  fresh = refinement_points(runs, point_majorities(runs, store), spec);
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_DOUBLE_EQ(v_of(fresh[0]), 0.65);
  add_refined_points(plan, store, fresh);
  runs = all_runs(plan, store);
  for (int i = 21; i < 24; ++i) complete(store, runs[static_cast<std::size_t>(i)], "ASY");
  EXPECT_TRUE(refinement_points(runs, point_majorities(runs, store), spec).empty());
  // Another plan's file is refused, not silently misread.
  const auto other = parse_plan("[sweep]\nmodel = \"flux\"\naxes.drive.v_prime = [0.6]\n", "o.toml");
  EXPECT_THROW((void)all_runs(other, store), std::runtime_error);
}

TEST(SweepRefine, RoundsRunUntilNoBoundaryIsWiderThanTheStepAndWaitForRunsOthersHold) {
  TempDir tmp;
  // A fake model: ASY below v' = 0.75, HOM above (the command reads the run's config.toml).
  const std::string script =
      "v=$(awk -F' = ' '/^v_prime/{print $2}' \"$2\"); "
      "s=$(awk -v v=\"$v\" 'BEGIN{print (v < 0.75) ? \"ASY\" : \"HOM\"}'); "
      "printf '{\"state\": \"%s\"}' \"$s\" > \"$1/summary.json\"";
  const auto plan = parse_plan("[sweep]\nmodel = \"fake\"\ncommand = [\"sh\", \"-c\", '''" + script +
                                   "''', \"sh\", \"{out}\", \"{config}\"]\naxes.drive.v_prime = [0.6, 1.0]\n",
                               "fake.toml");
  const RunStore store(tmp.path());
  const auto first = all_runs(plan, store);
  ASSERT_EQ(first.size(), 2u);
  // Another process works on the run at 0.6 for a while: its state decides the first round, so the
  // refinement waits for it (here the claim is then released, and this call runs it itself).
  auto other = RunClaim::try_claim(store.run_dir(first[0]));
  ASSERT_TRUE(other.held());
  std::thread release([&other] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    other = RunClaim();
  });
  LocalOptions lo;
  lo.jobs = 2;
  lo.progress = nullptr;
  lo.exe = "/bin/false";  // not used by the fake command
  lo.busy_grace_s = 0.1;  // what a plain sweep would wait; a refinement waits however long it takes
  std::vector<std::size_t> fresh_per_round;
  const auto spec = parse_refine("drive.v_prime:0.1", plan);
  const auto last = refine_locally(plan, store, spec, lo, [&](const RefineRound& r) {
    EXPECT_TRUE(r.result.all_complete()) << "round " << r.round;
    fresh_per_round.push_back(r.fresh.size());
    return true;
  });
  release.join();
  // 0.6 | 1.0 -> 0.8 (HOM) -> 0.7 (ASY); 0.7 | 0.8 is not wider than 0.1.
  EXPECT_EQ(fresh_per_round, (std::vector<std::size_t>{1, 1, 0}));
  EXPECT_EQ(last.round, 2);
  ASSERT_EQ(last.runs.size(), 4u);
  for (const auto& r : last.runs) EXPECT_EQ(store.status(r), RunStatus::Complete) << r.id;
  const auto refined = refined_points(plan, store);
  ASSERT_EQ(refined.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<double>(refined[0][0]), 0.8);
  EXPECT_DOUBLE_EQ(std::get<double>(refined[1][0]), 0.7);
  // after_round's false ends the refinement with that round.
  EXPECT_EQ(refine_locally(plan, store, spec, lo, [](const RefineRound&) { return false; }).round, 0);
}
