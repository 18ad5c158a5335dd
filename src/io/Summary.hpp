#pragma once
// summary.json: the clustering analysis (same keys for MD and flux model) plus run statistics.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/Clustering.hpp"
#include "analysis/Dissolution.hpp"
#include "analysis/Ensemble.hpp"
#include "core/Config.hpp"

namespace granclock {

[[nodiscard]] analysis::ClusteringParams clustering_params(const Config& cfg);
// Keys: state, switches, sequence, steps, reversal_fraction, mean_dwell, dwell_times, switch_times,
// clustered_fraction, mean_max_fraction, samples, t_analysed.
[[nodiscard]] nlohmann::json clustering_json(const analysis::ClusteringSummary& s);
// A complete run's part in its point's ensemble, read back from its summary.json: its state, its
// cluster lifetimes (clustering_json's "cluster_lifetimes") and its analysed duration.
[[nodiscard]] analysis::ReplicaResult replica_result(const nlohmann::json& summary);
// summary.json "dissolutions": per switch, how the old cluster emptied (analysis/Dissolution.hpp),
// and in how many of them the light count fell to half before the heavy count did.
[[nodiscard]] nlohmann::json dissolutions_json(const std::vector<analysis::Dissolution>& list);
void write_json(const nlohmann::json& j, const std::filesystem::path& file);
[[nodiscard]] nlohmann::json read_json(const std::filesystem::path& file);

}  // namespace granclock
