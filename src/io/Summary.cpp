#include "io/Summary.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "io/ConfigFile.hpp"
#include "io/SummaryKeys.hpp"

namespace granclock {

analysis::ClusteringParams clustering_params(const Config& cfg) {
  analysis::ClusteringParams p;
  p.K = cfg.cell.K;
  p.cyclic = cfg.cell.cyclic;
  p.N0 = cfg.gas.N0;
  p.f_c = cfg.analysis.f_c;
  p.f_dissolve = cfg.analysis.f_dissolve;
  p.hom_tol = cfg.analysis.hom_tol;
  p.t_skip = cfg.run.t_skip;
  return p;
}

namespace {

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

// Cluster lifetimes: complete episodes, and those cut by either end of the analysed run.
nlohmann::json series_lifetimes(const analysis::SeriesClustering& s) {
  auto complete = nlohmann::json::array(), censored = nlohmann::json::array();
  for (const auto& e : s.episodes) (e.complete() ? complete : censored).push_back(e.duration());
  return {{summary_key::kComplete, complete}, {summary_key::kCensored, censored}};
}

// The fields every series has: all spheres at the top level, each species under "light" / "heavy".
void series_json(nlohmann::json& j, const analysis::SeriesClustering& s) {
  j[summary_key::kSwitches] = s.switches;
  j[summary_key::kSequence] = s.sequence;
  j[summary_key::kSteps] = s.steps;
  j[summary_key::kReversalFraction] = optional_number(s.reversal_fraction);
  j[summary_key::kMeanDwell] = optional_number(s.mean_dwell);
  j[summary_key::kDwellTimes] = s.dwell_times;
  auto times = nlohmann::json::array();
  for (const auto& sw : s.switch_list) times.push_back(sw.t);
  j[summary_key::kSwitchTimes] = times;
  j[summary_key::kClusteredFraction] = s.clustered_fraction;
  j[summary_key::kMeanMaxFraction] = s.mean_max_fraction;
  j["anchored"] = s.anchored();
  j["changes"] = s.changes();
  auto episodes = nlohmann::json::array();
  for (const auto& e : s.episodes) {
    episodes.push_back({{"compartment", e.compartment},
                        {"t_start", e.t_start},
                        {"t_end", e.t_end},
                        {"open_start", e.open_start},
                        {"open_end", e.open_end}});
  }
  j["episodes"] = episodes;
  j["lifetimes"] = series_lifetimes(s);
}

}  // namespace

nlohmann::json clustering_json(const analysis::ClusteringSummary& s) {
  nlohmann::json j;
  j[summary_key::kState] = analysis::to_string(s.state);
  j[summary_key::kStateRule] = s.rule;
  series_json(j, s);
  for (const auto& [name, sp] : {std::pair{summary_key::kLight, &s.light}, std::pair{summary_key::kHeavy, &s.heavy}}) {
    if (!*sp) continue;
    nlohmann::json sj;
    sj["N"] = (*sp)->N;
    series_json(sj, **sp);
    j[name] = sj;
  }
  // The run's cluster lifetimes, from the series MODEL.md §6.2 names: what ensembles pool.
  nlohmann::json lifetimes = series_lifetimes(s.lifetime_source());
  lifetimes["series"] = s.lifetime_series;
  j[summary_key::kClusterLifetimes] = lifetimes;
  j["samples"] = s.samples;
  j[summary_key::kTAnalysed] = {s.t_first, s.t_last};
  return j;
}

analysis::ReplicaResult replica_result(const nlohmann::json& summary) {
  analysis::ReplicaResult r;
  r.state = summary.value(summary_key::kState, "undecided");
  if (summary.contains(summary_key::kClusterLifetimes)) {
    r.complete = summary[summary_key::kClusterLifetimes].value(summary_key::kComplete, std::vector<double>{});
    r.censored = summary[summary_key::kClusterLifetimes].value(summary_key::kCensored, std::vector<double>{});
  }
  const auto t = summary.value(summary_key::kTAnalysed, std::vector<double>{});
  if (t.size() == 2) r.analysed = t[1] - t[0];
  return r;
}

nlohmann::json dissolutions_json(const std::vector<analysis::Dissolution>& list) {
  const auto num = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
  auto entries = nlohmann::json::array();
  int light_first = 0, decided = 0;
  for (const auto& d : list) {
    entries.push_back({{"compartment", d.compartment},
                       {"t_switch", d.t_switch},
                       {"t_full", d.t_full},
                       {"light0", d.light0},
                       {"heavy0", d.heavy0},
                       {"t_light_half", num(d.t_light_half)},
                       {"t_heavy_half", num(d.t_heavy_half)},
                       {"t_half", num(d.t_half)},
                       {"light_gone_at_half", num(d.light_gone)},
                       {"heavy_gone_at_half", num(d.heavy_gone)}});
    if (!std::isnan(d.t_light_half) && !std::isnan(d.t_heavy_half)) {
      ++decided;
      if (d.t_light_half < d.t_heavy_half) ++light_first;
    }
  }
  return {{summary_key::kList, entries}, {summary_key::kLightHalfFirst, light_first}, {summary_key::kDecided, decided}};
}

void write_json(const nlohmann::json& j, const std::filesystem::path& file) {
  write_file_atomic(file, j.dump(2) + "\n");
}

nlohmann::json read_json(const std::filesystem::path& file) {
  try {
    return nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("'{}': not valid JSON: {}", file.string(), e.what()));
  }
}

}  // namespace granclock
