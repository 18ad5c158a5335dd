#include "io/RunOutput.hpp"

#include "io/ConfigFile.hpp"
#include "io/CountsCsv.hpp"
#include "io/OutputLayout.hpp"
#include "io/Summary.hpp"
#include "io/SummaryKeys.hpp"

namespace granclock {

nlohmann::json run_summary(const Config& cfg, const CountSeries& counts, const std::string& model,
                           const nlohmann::json& run_stats) {
  const auto clustering = analysis::analyse_clustering(counts, clustering_params(cfg));
  auto j = clustering_json(clustering);
  j[summary_key::kDissolutions] = dissolutions_json(analysis::cluster_dissolutions(counts, clustering));
  j[summary_key::kModel] = model;
  j[summary_key::kRun] = run_stats;
  return j;
}

nlohmann::json flux_run_stats(const flux::FluxRunStats& s) {
  return {{"integrator", s.integrator}, {"dt_effective", s.dt_effective},   {"steps", s.steps},
          {"rhs_calls", s.rhs_calls},   {"clipped_steps", s.clipped_steps}, {"max_total_drift", s.max_total_drift},
          {"min_count", s.min_count},   {"wall_seconds", s.wall_seconds}};
}

nlohmann::json write_run_outputs(const std::filesystem::path& dir, const Config& cfg, const CountSeries& counts,
                                 const std::string& model, const nlohmann::json& run_stats) {
  std::filesystem::create_directories(dir);
  write_resolved_config(cfg, dir / layout::kConfig.name);
  write_counts_csv(counts, dir / layout::kCounts.name);
  auto j = run_summary(cfg, counts, model, run_stats);
  write_json(j, dir / layout::kSummary.name);
  return j;
}

nlohmann::json reanalyse_run(const std::filesystem::path& dir) {
  ConfigSource src;
  src.file = dir / layout::kConfig.name;
  const Config cfg = load_config(src);
  const auto counts = read_counts_csv(dir / layout::kCounts.name);
  const auto clustering = analysis::analyse_clustering(counts, clustering_params(cfg));
  auto j = clustering_json(clustering);
  j[summary_key::kDissolutions] = dissolutions_json(analysis::cluster_dissolutions(counts, clustering));
  const auto old_path = dir / layout::kSummary.name;
  if (std::filesystem::exists(old_path)) {
    const auto old = read_json(old_path);
    for (const char* k : {"model", "run"})
      if (old.contains(k)) j[k] = old[k];
  }
  write_json(j, old_path);
  return j;
}

}  // namespace granclock
