#pragma once
// The MD run files beyond counts.csv (layout in io/OutputLayout.hpp): crossings.csv, appended as
// crossings happen and cut back to the checkpoint's length on resume (so a resumed run's file is
// byte for byte the uninterrupted run's, even after a SIGKILL), and profiles.csv, written at the end.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/WindowNoise.hpp"
#include "md/observables/Observables.hpp"

namespace granclock {

class CrossingLog {
 public:
  // A fresh log (header only), or the log of a resumed run cut back to `resume_bytes` (its length
  // at the checkpoint; refused when the file is shorter, i.e. rows were lost).
  CrossingLog(std::filesystem::path file, bool resume, std::uint64_t resume_bytes);
  ~CrossingLog();
  CrossingLog(const CrossingLog&) = delete;
  CrossingLog& operator=(const CrossingLog&) = delete;

  void add(const md::Crossing& c, std::uint32_t id);
  // Writes what is buffered and syncs it to disk; returns the file's length (for the checkpoint).
  std::uint64_t flush();

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  std::string buffer_;
  std::uint64_t bytes_ = 0;  // written to the file so far
};

// One row of crossings.csv (layout::crossing_columns()), as written by CrossingLog.
struct CrossingRecord {
  double t = 0;
  std::uint32_t id = 0;  // the sphere's index in the initial state
  int species = 0;       // 0 light, 1 heavy (layout::species_name)
  int from = 0, to = 0;  // 1-based compartments, as in the file
  double y = 0, z = 0;   // the centre on the partition plane
};

// Reads a crossings.csv. Throws std::runtime_error naming the file and the 1-based line on a
// header other than layout::crossing_columns(), a row with the wrong number of fields, a field that
// does not parse as a whole, an unknown species, a compartment below 1 or from == to, or a last row
// without its newline (CrossingLog ends every row with one: a row without it was cut while written).
[[nodiscard]] std::vector<CrossingRecord> read_crossings_csv(const std::filesystem::path& file);

// An MD run directory's window noise K (MODEL.md §5.8) over intervals `dts`: its crossings.csv and
// counts.csv with its own cell, analysed time [run.t_skip, last sample] and cluster threshold, which
// `params` receives when given. A damaged file, or a dt the estimator refuses: ConfigError.
[[nodiscard]] std::vector<analysis::WindowNoiseRow> run_window_noise(const std::filesystem::path& dir,
                                                                     const std::vector<double>& dts,
                                                                     analysis::WindowNoiseParams* params = nullptr);

// A snapshot of every sphere: extended XYZ (layout::kSnapshotColumns), written atomically, exact (%.17g).
void write_md_snapshot(const std::filesystem::path& file, const md::Simulation& sim);

// One row of profiles.csv (layout::profile_columns()): compartment 1-based, species 0 light / 1 heavy.
struct ProfileRow {
  int compartment = 0, species = 0;
  double z_lo = 0, z_hi = 0, n = 0, T = 0, count = 0;
};
// The rows of profiles.csv in its order (compartment, species, bin); `area` = Lx Ly.
[[nodiscard]] std::vector<ProfileRow> profile_rows(const md::ProfileAccumulator& p, double area);

// profiles.csv: one row per compartment, species and z bin (layout::profile_columns()).
void write_profiles_csv(const std::filesystem::path& file, const md::ProfileAccumulator& p, double area);

}  // namespace granclock
