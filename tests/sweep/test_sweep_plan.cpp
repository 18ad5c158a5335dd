// Plan parsing and expansion: axes (lists, linspace), order, replicas, stable ids, derived seeds,
// and the errors a bad plan gets.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "io/ConfigFile.hpp"
#include "sweep/Hash.hpp"
#include "sweep/Plan.hpp"

using namespace granclock;
using namespace granclock::sweep;

namespace {

std::string error_of(const std::string& text) {
  try {
    (void)expand_plan(parse_plan(text, "plan.toml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

double real(const ConfigValue& v) {
  return std::get<double>(v);
}

}  // namespace

TEST(SweepHash, KnownValues) {
  // FNV-1a 64 reference values (Fowler/Noll/Vo test suite).
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  // SplitMix64 (Vigna): the first outputs of the generator seeded with 0 and with 1234567.
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(1234567), 6457827717110365317ULL);
  EXPECT_EQ(splitmix64(1234567 + 0x9e3779b97f4a7c15ULL), 3203168211198807973ULL);
  EXPECT_EQ(hex16(0xabcULL), "0000000000000abc");
}

TEST(SweepPlan, ListAxesKeepPlanOrderAndLastAxisRunsFastest) {
  const auto plan = parse_plan(R"(
[sweep]
model = "flux"
axes.gas.phi_h = [0.1, 0.3]
axes.drive.v_prime = [0.5, 0.6, 0.7]
[run]
t_end = 1000.0
t_skip = 0.0
)",
                               "p.toml");
  ASSERT_EQ(plan.axes.size(), 2u);
  EXPECT_EQ(plan.axes[0].key, "gas.phi_h");  // toml++ would iterate drive before gas
  EXPECT_EQ(plan.axes[1].key, "drive.v_prime");
  EXPECT_EQ(plan.base.run.t_end, 1000.0);
  const auto runs = expand_plan(plan);
  ASSERT_EQ(runs.size(), 6u);
  const double expect[6][2] = {{0.1, 0.5}, {0.1, 0.6}, {0.1, 0.7}, {0.3, 0.5}, {0.3, 0.6}, {0.3, 0.7}};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(runs[i].index, i);
    EXPECT_EQ(runs[i].point, i);
    EXPECT_EQ(runs[i].replica, 0);
    EXPECT_EQ(real(runs[i].axis_values[0]), expect[i][0]);
    EXPECT_EQ(real(runs[i].axis_values[1]), expect[i][1]);
    EXPECT_EQ(runs[i].config.gas.phi_h, expect[i][0]);
    EXPECT_EQ(runs[i].config.drive.v_prime, expect[i][1]);
    EXPECT_EQ(runs[i].config.run.t_end, 1000.0);  // the base configuration is kept
  }
}

TEST(SweepPlan, LinspaceGivesTheValuesAUserWouldType) {
  const auto plan = parse_plan("[sweep]\nmodel = \"flux\"\naxes.drive.v_prime = { linspace = [0.3, 1.5, 13] }\n", "p");
  ASSERT_EQ(plan.axes.size(), 1u);
  const auto& v = plan.axes[0].values;
  ASSERT_EQ(v.size(), 13u);
  const double typed[] = {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5};
  for (int i = 0; i < 13; ++i) EXPECT_EQ(real(v[i]), typed[i]) << i;  // exactly, not within a tolerance
  const auto one = parse_plan("[sweep]\nmodel = \"flux\"\naxes.drive.v_prime = { linspace = [0.7, 2.0, 1] }\n", "p");
  ASSERT_EQ(one.axes[0].values.size(), 1u);
  EXPECT_EQ(real(one.axes[0].values[0]), 0.7);
  const auto down = parse_plan("[sweep]\nmodel = \"flux\"\naxes.drive.v_prime = { linspace = [1, 0.5, 3] }\n", "p");
  EXPECT_EQ(real(down.axes[0].values[1]), 0.75);
}

TEST(SweepPlan, QuotedKeysAndSubTablesNameTheSameAxes) {
  const auto dotted = parse_plan("[sweep]\nmodel = \"flux\"\naxes.drive.v_prime = [0.5, 0.6]\n", "a");
  const auto quoted = parse_plan("[sweep]\nmodel = \"flux\"\n[sweep.axes]\n\"drive.v_prime\" = [0.5, 0.6]\n", "b");
  const auto table = parse_plan("[sweep]\nmodel = \"flux\"\n[sweep.axes.drive]\nv_prime = [0.5, 0.6]\n", "c");
  for (const auto* p : {&quoted, &table}) {
    ASSERT_EQ(p->axes.size(), 1u);
    EXPECT_EQ(p->axes[0].key, "drive.v_prime");
    EXPECT_EQ(expand_plan(*p)[1].id, expand_plan(dotted)[1].id);
  }
}

TEST(SweepPlan, ValuesAreStoredAsTheKeyTypesThem) {
  const auto plan = parse_plan(R"([sweep]
model = "flux"
axes.drive.v_prime = [1, 2]
axes.flux.law = ["paper", "eggers"]
axes.cell.cyclic = [true, false]
axes.cell.K = [2, 3]
)",
                               "p");
  EXPECT_TRUE(std::holds_alternative<double>(plan.axes[0].values[0]));  // integer literal for a real key
  EXPECT_EQ(real(plan.axes[0].values[1]), 2.0);
  EXPECT_EQ(std::get<std::string>(plan.axes[1].values[1]), "eggers");
  EXPECT_EQ(std::get<bool>(plan.axes[2].values[1]), false);
  EXPECT_EQ(std::get<std::int64_t>(plan.axes[3].values[0]), 2);
  const auto runs = expand_plan(plan);
  ASSERT_EQ(runs.size(), 16u);
  EXPECT_EQ(runs.back().config.flux.law, FluxLawKind::Eggers);
  EXPECT_FALSE(runs.back().config.cell.cyclic);
  EXPECT_EQ(runs.back().config.cell.K, 3);
}

TEST(SweepPlan, ReplicasGetDistinctDeterministicSeeds) {
  const std::string text = "[sweep]\nmodel = \"flux\"\nreplicas = 3\naxes.gas.phi_h = [0.1, 0.2]\n[run]\nseed = 42\n";
  const auto plan = parse_plan(text, "p");
  const auto runs = expand_plan(plan);
  ASSERT_EQ(runs.size(), 6u);
  std::set<std::uint64_t> seeds;
  for (const auto& r : runs) {
    EXPECT_EQ(r.point, r.index / 3);
    EXPECT_EQ(r.replica, r.index % 3);
    EXPECT_EQ(r.config.run.seed, r.seed);
    EXPECT_LT(r.seed, std::uint64_t{1} << 53);
    seeds.insert(r.seed);
    // The documented formula: splitmix64(H_point + replica) mod 2^53, H_point from run.seed = 42.
    Config point = plan.base;
    point.gas.phi_h = r.config.gas.phi_h;
    EXPECT_EQ(point.run.seed, 42u);
    EXPECT_EQ(r.seed, (splitmix64(point_hash("flux", point) + static_cast<std::uint64_t>(r.replica))) &
                          ((std::uint64_t{1} << 53) - 1));
  }
  EXPECT_EQ(seeds.size(), 6u);
  // Same plan, same seeds; another base seed, other seeds.
  const auto again = expand_plan(parse_plan(text, "p"));
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(again[i].seed, runs[i].seed);
  std::string other = text;
  other.replace(other.find("seed = 42"), 9, "seed = 43");
  EXPECT_NE(expand_plan(parse_plan(other, "p"))[0].seed, runs[0].seed);
}

TEST(SweepPlan, IdsHashTheResolvedConfigurationOnly) {
  const std::string a = "[sweep]\nmodel = \"flux\"\naxes.gas.phi_h = [0.1, 0.2]\naxes.drive.v_prime = [0.5, 0.9]\n";
  const std::string b =
      "[sweep]\nmodel = \"flux\"\nchunk = 7\ndescription = \"x\"\n"
      "axes.drive.v_prime = [0.9, 0.5]\naxes.gas.phi_h = [0.2, 0.1]\n";
  const auto ra = expand_plan(parse_plan(a, "a"));
  const auto rb = expand_plan(parse_plan(b, "b"));
  std::set<std::string> ia, ib;
  for (const auto& r : ra) {
    ia.insert(r.id);
    EXPECT_EQ(r.id.size(), 16u);
    EXPECT_EQ(r.config_text, resolved_toml(r.config));
    EXPECT_EQ(r.id, run_id("flux", r.config_text));
    EXPECT_EQ(r.id, hex16(fnv1a64("granclock sweep run\nmodel = flux\n" + r.config_text)));
  }
  for (const auto& r : rb) ib.insert(r.id);
  EXPECT_EQ(ia.size(), 4u);
  EXPECT_EQ(ia, ib);  // axis order, value order and sweep options do not change a run's identity
  // A changed base key, or another model, changes every id.
  const auto rc = expand_plan(parse_plan(a + "[run]\nt_end = 3000.0\nt_skip = 0.0\n", "c"));
  const auto rd = expand_plan(parse_plan(std::string(a).replace(a.find("flux"), 4, "md"), "d"));
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_NE(rc[i].id, ra[i].id);
    EXPECT_NE(rd[i].id, ra[i].id);
  }
}

TEST(SweepPlan, NoAxesMeansReplicasOfTheBase) {
  const auto runs = expand_plan(parse_plan("[sweep]\nmodel = \"flux\"\nreplicas = 2\n", "p"));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_NE(runs[0].id, runs[1].id);
  EXPECT_TRUE(runs[0].axis_values.empty());
}

TEST(SweepPlan, OptionsAndCommand) {
  const auto plan = parse_plan(
      "[sweep]\nmodel = \"md\"\nchunk = 4\ndescription = \"d\"\ncommand = [\"sh\", \"-c\", \"x {out}\"]\n"
      "plot_x = \"gas.phi_h\"\naxes.gas.phi_h = [0.1]\n",
      "p");
  EXPECT_EQ(plan.model, "md");
  EXPECT_EQ(plan.chunk, 4);
  EXPECT_EQ(plan.description, "d");
  EXPECT_EQ(plan.command, (std::vector<std::string>{"sh", "-c", "x {out}"}));
  EXPECT_EQ(plan.plot_x, "gas.phi_h");
  EXPECT_EQ(parse_plan("[sweep]\nmodel = \"flux\"\n", "p").command, kDefaultCommand);
}

struct BadPlan {
  const char* name;
  const char* sweep;  // the [sweep] table's lines (and anything after)
  const char* must_mention;
};

class SweepPlanErrors : public ::testing::TestWithParam<BadPlan> {};

TEST_P(SweepPlanErrors, NameTheKey) {
  const auto& p = GetParam();
  const std::string msg = error_of(std::string("[sweep]\n") + p.sweep);
  EXPECT_NE(msg, "(no ConfigError)") << p.name;
  EXPECT_NE(msg.find(p.must_mention), std::string::npos) << p.name << ": " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    All, SweepPlanErrors,
    ::testing::Values(
        BadPlan{"unknown_axis", "model = \"flux\"\naxes.drive.vprime = [0.5]\n", "drive.vprime"},
        BadPlan{"unknown_section", "model = \"flux\"\naxes.driv.v_prime = [0.5]\n", "driv.v_prime"},
        BadPlan{"empty_axis", "model = \"flux\"\naxes.gas.phi_h = []\n", "sweep.axes.gas.phi_h: empty axis"},
        BadPlan{"scalar_axis", "model = \"flux\"\naxes.gas.phi_h = 0.2\n", "sweep.axes.gas.phi_h"},
        BadPlan{"linspace_two", "model = \"flux\"\naxes.drive.v_prime = { linspace = [0.3, 1.5] }\n",
                "sweep.axes.drive.v_prime: linspace"},
        BadPlan{"linspace_num_zero", "model = \"flux\"\naxes.drive.v_prime = { linspace = [0.3, 1.5, 0] }\n",
                "linspace num"},
        BadPlan{"linspace_num_real", "model = \"flux\"\naxes.drive.v_prime = { linspace = [0.3, 1.5, 2.5] }\n",
                "linspace num"},
        BadPlan{"linspace_text", "model = \"flux\"\naxes.drive.v_prime = { linspace = [\"a\", 1.5, 3] }\n",
                "linspace start"},
        BadPlan{"linspace_same", "model = \"flux\"\naxes.drive.v_prime = { linspace = [1, 1, 3] }\n", "start != stop"},
        BadPlan{"linspace_int_key", "model = \"flux\"\naxes.cell.K = { linspace = [2, 4, 3] }\n", "cell.K"},
        BadPlan{"linspace_extra", "model = \"flux\"\naxes.drive.v_prime = { linspace = [0, 1, 3], x = 1 }\n",
                "sweep.axes.drive.v_prime"},
        BadPlan{"linspace_out_of_range", "model = \"flux\"\naxes.drive.v_prime = { linspace = [-1, 1, 3] }\n",
                "drive.v_prime"},
        BadPlan{"value_out_of_range", "model = \"flux\"\naxes.gas.phi_h = [0.2, 1.5]\n", "gas.phi_h"},
        BadPlan{"value_wrong_type", "model = \"flux\"\naxes.gas.phi_h = [\"a\"]\n", "gas.phi_h"},
        BadPlan{"duplicate_value", "model = \"flux\"\naxes.gas.phi_h = [0.2, 0.2]\n", "appears twice"},
        BadPlan{"replicas_zero", "model = \"flux\"\nreplicas = 0\n", "sweep.replicas"},
        BadPlan{"replicas_negative", "model = \"flux\"\nreplicas = -2\n", "sweep.replicas"},
        BadPlan{"replicas_text", "model = \"flux\"\nreplicas = \"3\"\n", "sweep.replicas"},
        BadPlan{"chunk_zero", "model = \"flux\"\nchunk = 0\n", "sweep.chunk"},
        BadPlan{"no_model", "replicas = 2\n", "sweep.model"},
        BadPlan{"bad_model", "model = \"flux --x\"\n", "sweep.model"},
        BadPlan{"unknown_sweep_key", "model = \"flux\"\nreplica = 3\n", "sweep.replica"},
        BadPlan{"plot_x_not_axis", "model = \"flux\"\nplot_x = \"gas.N0\"\naxes.gas.phi_h = [0.1]\n", "sweep.plot_x"},
        BadPlan{"command_not_strings", "model = \"flux\"\ncommand = [1]\n", "sweep.command"},
        BadPlan{"invalid_point",
                "model = \"flux\"\naxes.run.t_skip = [10.0, 5000.0]\n[run]\nt_end = 1000.0\nt_skip = 0.0\n",
                "run.t_skip"},
        BadPlan{"bad_base_key", "model = \"flux\"\n[run]\nt_ed = 3.0\n", "run.t_ed"}),
    [](const ::testing::TestParamInfo<BadPlan>& p) { return std::string(p.param.name); });

TEST(SweepPlan, NoSweepTableIsAnError) {
  EXPECT_NE(error_of("[run]\nt_end = 1000.0\nt_skip = 0.0\n").find("[sweep]"), std::string::npos);
}
