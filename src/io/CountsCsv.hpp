#pragma once
#include <filesystem>
#include <string>

#include "analysis/Counts.hpp"

namespace granclock {

[[nodiscard]] std::string counts_csv_text(const CountSeries& c);
void write_counts_csv(const CountSeries& c, const std::filesystem::path& file);
// Throws std::runtime_error naming the file and line on a malformed table.
[[nodiscard]] CountSeries read_counts_csv(const std::filesystem::path& file);

}  // namespace granclock
