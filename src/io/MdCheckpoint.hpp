#pragma once
// The checkpoint of a `granclock md` run (DIR/checkpoint.bin): the engine's state at a re-basing,
// the samples taken so far, and the resolved configuration it belongs to. Written atomically, so a
// run killed at any moment leaves either the previous checkpoint or the new one. Binary, for this
// machine (native byte order and layout; the header checks both), exact to the last bit.
#include <filesystem>
#include <string>

#include "analysis/Counts.hpp"
#include "md/Simulation.hpp"
#include "md/observables/Observables.hpp"

namespace granclock {

struct MdCheckpoint {
  std::string config_toml;  // the resolved config.toml of the run (checked on resume)
  double wall_seconds = 0;  // wall time spent before the checkpoint (for the rates in summary.json)
  md::EngineState engine;
  CountSeries counts;  // every sample taken so far
  md::CrossingTally crossings;
  std::uint64_t crossings_bytes = 0;  // length of crossings.csv at the checkpoint (cut back to it on resume)
  md::ProfileAccumulator profiles;
};

void write_md_checkpoint(const std::filesystem::path& file, const MdCheckpoint& ck);
// Fault injection for the tests: writes the first half of the temporary file a checkpoint goes
// through, then ends the process (status 4) before the rename, as a kill at that moment would.
[[noreturn]] void write_md_checkpoint_and_die_half_way(const std::filesystem::path& file, const MdCheckpoint& ck);
// Throws std::runtime_error naming the file and what is wrong (missing, truncated, other layout).
[[nodiscard]] MdCheckpoint read_md_checkpoint(const std::filesystem::path& file);

}  // namespace granclock
