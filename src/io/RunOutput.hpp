#pragma once
// Writes the outputs every run shares (config.toml, counts.csv, summary.json) into a directory,
// for the flux model and the MD engine alike. summary.json = clustering analysis + "model" +
// "run" (the model's own statistics). Returns the summary written.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/Counts.hpp"
#include "core/Config.hpp"
#include "flux/FluxRun.hpp"

namespace granclock {

// summary.json of a run without writing it: the clustering analysis of `counts` under cfg's rules,
// the dissolutions, "model" and "run".
[[nodiscard]] nlohmann::json run_summary(const Config& cfg, const CountSeries& counts, const std::string& model,
                                         const nlohmann::json& run_stats);

// summary.json "run" of a flux-model run: its integrator's statistics.
[[nodiscard]] nlohmann::json flux_run_stats(const flux::FluxRunStats& s);

nlohmann::json write_run_outputs(const std::filesystem::path& dir, const Config& cfg, const CountSeries& counts,
                                 const std::string& model, const nlohmann::json& run_stats);

// Recomputes the clustering part of summary.json from DIR/counts.csv and DIR/config.toml,
// keeping the "model" and "run" entries of an existing summary.json.
nlohmann::json reanalyse_run(const std::filesystem::path& dir);

}  // namespace granclock
