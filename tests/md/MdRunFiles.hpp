#pragma once
// Reading a `granclock md` run directory in the end-to-end tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace granclock::test {

inline std::string read_all(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// summary.json without what depends on wall time (what a resumed run may change).
inline nlohmann::json summary_without_timing(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  auto j = nlohmann::json::parse(in);
  for (const char* k : {"wall_seconds", "events_per_s", "collisions_per_s"}) j["run"].erase(k);
  return j;
}

// crossings.csv and profiles.csv of two runs are the same, byte for byte (and not trivially so).
inline void expect_same_md_files(const std::filesystem::path& a, const std::filesystem::path& b) {
  const std::string crossings = read_all(a / "crossings.csv");
  EXPECT_GT(std::count(crossings.begin(), crossings.end(), '\n'), 10) << "the run should see window crossings";
  EXPECT_EQ(crossings.rfind("t,id,species,from,to,y,z\n", 0), 0u);
  EXPECT_EQ(crossings, read_all(b / "crossings.csv"));
  const std::string profiles = read_all(a / "profiles.csv");
  EXPECT_GT(std::count(profiles.begin(), profiles.end(), '\n'), 10);
  EXPECT_EQ(profiles, read_all(b / "profiles.csv"));
}

}  // namespace granclock::test
