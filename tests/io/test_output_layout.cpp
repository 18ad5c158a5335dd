// io/OutputLayout.hpp is the one list of a run directory's files: the README's table of the outputs
// of a run names exactly these files.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "io/OutputLayout.hpp"

namespace granclock {
namespace {

// The files named in the first column of the README's table "Outputs of a run": `a`, `b`, ... per row.
std::set<std::string> readme_output_files() {
  std::ifstream in(std::string(GRANCLOCK_SOURCE_DIR) + "/README.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto start = text.find("## Outputs of a run");
  EXPECT_NE(start, std::string::npos) << "README.md has no section 'Outputs of a run'";
  const auto end = text.find("\n## ", start + 1);
  std::istringstream section(text.substr(start, end - start));
  std::set<std::string> names;
  const std::regex code("`([^`]+)`");
  for (std::string line; std::getline(section, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string first = line.substr(0, line.find(" |", 2));
    for (std::sregex_iterator m(first.begin(), first.end(), code), e; m != e; ++m) {
      std::string name = (*m)[1];
      name = name.substr(0, name.find('/'));  // snapshots/snapshot_<k>.xyz is the directory snapshots
      names.insert(name);
    }
  }
  return names;
}

TEST(OutputLayout, TheReadmeTableNamesEveryRunFileAndNoOther) {
  std::set<std::string> declared;
  for (const auto& f : layout::run_files()) declared.insert(f.name);
  EXPECT_EQ(readme_output_files(), declared);
}

TEST(OutputLayout, FileNamesAreDistinct) {
  std::set<std::string> seen;
  for (const auto& f : layout::run_files()) EXPECT_TRUE(seen.insert(f.name).second) << f.name;
  EXPECT_EQ(layout::snapshot_name(12), "snapshot_12.xyz");
}

}  // namespace
}  // namespace granclock
