// The key table: defaults, ranges, types, overrides and cross-key validation.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/ConfigKeys.hpp"

using namespace granclock;

namespace {

std::string error_of(const std::string& assignment) {
  Config c;
  try {
    apply_override(c, assignment);
    validate(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ConfigKeys, EveryKeyHasDocAndDefaultWithinRange) {
  const Config defaults;
  for (const auto& k : config_keys()) {
    EXPECT_FALSE(k.doc.empty()) << k.name;
    Config c;
    EXPECT_NO_THROW(assign(c, k, k.get(defaults))) << k.name;  // the default passes its own check
  }
  EXPECT_NO_THROW(validate(defaults));
}

TEST(ConfigKeys, OverridesAreTyped) {
  Config c;
  apply_override(c, "gas.e=0.8");
  apply_override(c, "cell.K=4");
  apply_override(c, "cell.cyclic=false");
  apply_override(c, "flux.law=\"eggers\"");
  apply_override(c, "flux.integrator=adaptive");
  apply_override(c, "drive.v_prime=1");  // an integer is accepted for a real key
  EXPECT_EQ(c.gas.e, 0.8);
  EXPECT_EQ(c.cell.K, 4);
  EXPECT_FALSE(c.cell.cyclic);
  EXPECT_EQ(c.flux.law, FluxLawKind::Eggers);
  EXPECT_EQ(c.flux.integrator, IntegratorKind::Adaptive);
  EXPECT_EQ(c.drive.v_prime, 1.0);
}

TEST(ConfigKeys, RejectionsNameTheKeyValueAndRange) {
  struct Case {
    const char* set;
    const char* must_contain;
  } cases[] = {
      {"gas.e=1.5", "'gas.e'"},
      {"cell.K=0", "'cell.K'"},
      {"gas.phi_h=1.2", "'gas.phi_h'"},
      {"gas.phi_h=-0.1", "'gas.phi_h'"},
      {"run.t_end=-5", "'run.t_end'"},
      {"run.dt_sample=0", "'run.dt_sample'"},
      {"run.t_skip=-1", "'run.t_skip'"},
      {"flux.noise_K=-1", "'flux.noise_K'"},
      {"cell.K=2.5", "'cell.K'"},
      {"cell.cyclic=3", "'cell.cyclic'"},
      {"flux.law=euler", "'flux.law'"},
      {"gas.e=abc", "'gas.e'"},
      {"no.such=1", "'no.such'"},
      {"gas.e", "expected section.key=value"},
      {"run.t_skip=300000", "'run.t_skip'"},
  };
  for (const auto& cs : cases) {
    const auto msg = error_of(cs.set);
    EXPECT_NE(msg.find(cs.must_contain), std::string::npos) << cs.set << " -> '" << msg << "'";
  }
  EXPECT_NE(error_of("gas.e=1.5").find("[0, 1]"), std::string::npos);
  EXPECT_NE(error_of("flux.law=euler").find("\"paper\""), std::string::npos);
}

TEST(ConfigKeys, FormatValueRoundTrips) {
  for (const auto& k : config_keys()) {
    const Config defaults;
    Config c;
    const auto v = k.get(defaults);
    assign(c, k, parse_value_text(k, format_value(v)));
    EXPECT_EQ(format_value(k.get(c)), format_value(v)) << k.name;
  }
}

TEST(ConfigKeys, EveryKeyIsDocumentedInConfigMd) {
  std::ifstream in(std::string(GRANCLOCK_SOURCE_DIR) + "/docs/CONFIG.md");
  ASSERT_TRUE(in) << "docs/CONFIG.md missing";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& k : config_keys()) {
    EXPECT_NE(doc.find("`" + k.name + "`"), std::string::npos)
        << k.name << " is not in docs/CONFIG.md (regenerate the table: granclock config --keys)";
  }
}
