#pragma once
// Figures via gnuplot: each figure is a script written next to its data (so it can be edited and
// re-run by hand), then executed to produce PNG (pngcairo) and SVG.
#include <filesystem>
#include <string>

namespace granclock {

// Paper Fig. 3 style from DIR/counts.csv: upper panel light, lower panel heavy; compartments
// 1, 2, 3 in black, red, blue (further ones in other colours). Writes counts.gp/.png/.svg.
void plot_counts(const std::filesystem::path& dir, const std::string& title, int K);
// The same figure from DIR/<data> (counts.csv layout) as DIR/<stem>.gp, .png and .svg.
void plot_counts_file(const std::filesystem::path& dir, const std::string& data, const std::string& stem,
                      const std::string& title, int K);

// Runs `gnuplot script` in the script's directory; throws with gnuplot's stderr on failure.
void run_gnuplot(const std::filesystem::path& script);

}  // namespace granclock
