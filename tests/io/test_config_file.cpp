// TOML configuration files and the resolved config.toml.
#include <gtest/gtest.h>

#include "ScratchDir.hpp"

#include <filesystem>

#include "io/ConfigFile.hpp"

using namespace granclock;

namespace {

std::string load_error(const std::string& toml) {
  Config c;
  try {
    apply_toml_text(c, toml, "test.toml");
    validate(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ConfigFile, ReadsSectionsAndKeys) {
  Config c;
  apply_toml_text(c, "[gas]\nphi_h = 0.3\nN0 = 800\n[flux]\nlaw = \"eggers\"\n[cell]\ncyclic = false\n", "t");
  EXPECT_EQ(c.gas.phi_h, 0.3);
  EXPECT_EQ(c.gas.N0, 800);
  EXPECT_EQ(c.flux.law, FluxLawKind::Eggers);
  EXPECT_FALSE(c.cell.cyclic);
}

TEST(ConfigFile, RejectsUnknownKeysWrongTypesAndRanges) {
  EXPECT_NE(load_error("[gas]\nphi = 0.3\n").find("'gas.phi'"), std::string::npos);
  EXPECT_NE(load_error("[gass]\nphi_h = 0.3\n").find("'gass.phi_h'"), std::string::npos);
  EXPECT_NE(load_error("[gas]\nphi_h = \"0.3\"\n").find("'gas.phi_h'"), std::string::npos);
  EXPECT_NE(load_error("[gas]\ne = 1.01\n").find("'gas.e'"), std::string::npos);
  EXPECT_NE(load_error("[cell]\nK = 0\n").find("'cell.K'"), std::string::npos);
  EXPECT_NE(load_error("[run]\nt_end = -1.0\n").find("'run.t_end'"), std::string::npos);
  EXPECT_NE(load_error("[gas]\nN0 = [1, 2]\n").find("'gas.N0'"), std::string::npos);
  EXPECT_NE(load_error("phi_h = 0.2\n").find("'phi_h' must be a [section]"), std::string::npos);
  EXPECT_NE(load_error("[gas\nphi_h = 0.2\n").find("TOML syntax error"), std::string::npos);
}

TEST(ConfigFile, ResolvedConfigRoundTripsExactly) {
  Config c;
  c.drive.v_prime = 0.1 + 0.2;  // not exactly representable in short decimal
  c.gas.N0 = 1234;
  c.flux.law = FluxLawKind::Eggers;
  const auto text = resolved_toml(c);
  Config d;
  apply_toml_text(d, text, "resolved");
  EXPECT_EQ(resolved_toml(d), text);
  EXPECT_EQ(d.drive.v_prime, c.drive.v_prime);
}

TEST(ConfigFile, OverridesApplyAfterTheFile) {
  const auto dir = test::fresh_scratch_dir("config_file");
  write_file_atomic(dir / "c.toml", "[gas]\nphi_h = 0.3\n");
  ConfigSource src;
  src.file = dir / "c.toml";
  src.overrides = {"gas.phi_h=0.4"};
  EXPECT_EQ(load_config(src).gas.phi_h, 0.4);
  EXPECT_FALSE(std::filesystem::exists(dir / "c.toml.tmp"));
  std::filesystem::remove_all(dir);
}
