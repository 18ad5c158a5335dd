#pragma once
// Helpers shared by the sweep tests: private temporary directories and plans written to files.
#include <gtest/gtest.h>
#include <cstdlib>  // mkdtemp (POSIX; glibc declares it here too)

#include <filesystem>
#include <fstream>
#include <string>

#include "io/ConfigFile.hpp"
#include "sweep/Plan.hpp"

namespace granclock::sweep::test {

// A fresh directory per test (tests of this suite may run in parallel), removed at the end.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "granclock_sweep_XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    if (!::getenv("GRANCLOCK_KEEP_TEST_DIRS")) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::filesystem::path write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

inline std::string slurp(const std::filesystem::path& file) {
  return read_file(file);
}

// Number of lines of history.log that start an event (" start ", " complete ", ...).
inline int history_count(const std::filesystem::path& run_dir, const std::string& event) {
  std::ifstream in(run_dir / "history.log");
  int n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.find(" " + event + " ") != std::string::npos) ++n;
  return n;
}

}  // namespace granclock::sweep::test
