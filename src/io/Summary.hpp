#pragma once
// summary.json: the clustering analysis (same keys for MD and flux model) plus run statistics.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/Clustering.hpp"
#include "core/Config.hpp"

namespace granclock {

[[nodiscard]] analysis::ClusteringParams clustering_params(const Config& cfg);
// Keys: state, switches, sequence, steps, reversal_fraction, mean_dwell, dwell_times, switch_times,
// clustered_fraction, mean_max_fraction, samples, t_analysed.
[[nodiscard]] nlohmann::json clustering_json(const analysis::ClusteringSummary& s);
void write_json(const nlohmann::json& j, const std::filesystem::path& file);
[[nodiscard]] nlohmann::json read_json(const std::filesystem::path& file);

}  // namespace granclock
