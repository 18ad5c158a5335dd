#pragma once
// A fresh scratch directory per test process, so that concurrent test runs (ctest -j, two
// checkouts on one machine) never share files.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace granclock::test {

inline std::filesystem::path scratch_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("granclock_" + name + "_" + std::to_string(::getpid()));
}

// Removed and created again.
inline std::filesystem::path fresh_scratch_dir(const std::string& name) {
  const auto d = scratch_path(name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace granclock::test
