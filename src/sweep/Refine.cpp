#include "sweep/Refine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "analysis/Ensemble.hpp"
#include "io/ConfigFile.hpp"
#include "io/SummaryKeys.hpp"

namespace granclock::sweep {

namespace fs = std::filesystem;

namespace {

double number_of(const ConfigValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  return static_cast<double>(std::get<std::int64_t>(v));
}

bool numeric(const Axis& a) {
  return std::holds_alternative<double>(a.values.front()) || std::holds_alternative<std::int64_t>(a.values.front());
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string x; std::getline(in, x, ',');) f.push_back(x);
  return f;
}

}  // namespace

std::vector<std::vector<ConfigValue>> refined_points(const SweepPlan& plan, const RunStore& store) {
  const fs::path file = store.dir() / kRefinedFile;
  if (!fs::exists(file)) return {};
  std::istringstream in(read_file(file));
  std::string header;
  std::getline(in, header);
  std::string want;
  for (const auto& a : plan.axes) want += (want.empty() ? "" : ",") + a.key;
  if (header != want) {
    throw std::runtime_error(fmt::format("'{}': its columns '{}' are not the plan's axes '{}' (another plan's sweep?)",
                                         file.string(), header, want));
  }
  std::vector<std::vector<ConfigValue>> points;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto f = split_csv_line(line);
    if (f.size() != plan.axes.size()) throw std::runtime_error(fmt::format("'{}': bad line '{}'", file.string(), line));
    std::vector<ConfigValue> v;
    for (std::size_t a = 0; a < f.size(); ++a) v.push_back(parse_value_text(*find_key(plan.axes[a].key), f[a]));
    points.push_back(std::move(v));
  }
  return points;
}

RefineSpec parse_refine(const std::string& text, const SweepPlan& plan) {
  const auto colon = text.rfind(':');
  std::string numeric_axes;
  for (const auto& a : plan.axes)
    if (numeric(a)) numeric_axes += (numeric_axes.empty() ? "" : ", ") + a.key;
  if (colon == std::string::npos) {
    throw ConfigError(fmt::format("--refine '{}': expected AXIS:STEP, e.g. drive.v_prime:0.0125 (numeric axes: {})",
                                  text, numeric_axes.empty() ? "none" : numeric_axes));
  }
  RefineSpec spec;
  const std::string key = text.substr(0, colon), step = text.substr(colon + 1);
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    if (plan.axes[a].key == key && numeric(plan.axes[a])) spec.axis = static_cast<int>(a);
  if (spec.axis < 0) {
    throw ConfigError(fmt::format("--refine '{}': '{}' is not a numeric axis of the plan (numeric axes: {})", text, key,
                                  numeric_axes.empty() ? "none" : numeric_axes));
  }
  std::size_t used = 0;
  try {
    spec.step = std::stod(step, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != step.size() || !(spec.step > 0) || !std::isfinite(spec.step))
    throw ConfigError(fmt::format("--refine '{}': STEP '{}' must be a number > 0", text, step));
  return spec;
}

std::vector<SweepRun> all_runs(const SweepPlan& plan, const RunStore& store) {
  auto runs = expand_plan(plan);
  const auto refined = refined_points(plan, store);
  if (refined.empty()) return runs;
  auto more = expand_points(plan, refined, static_cast<int>(point_count(plan)));
  runs.insert(runs.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  return runs;
}

std::map<int, std::string> point_majorities(const std::vector<SweepRun>& runs, const RunStore& store) {
  std::map<int, std::vector<std::string>> states;
  for (const auto& r : runs) {
    if (store.status(r) != RunStatus::Complete) continue;
    const auto summary = nlohmann::json::parse(read_file(store.summary_file(r)));
    states[r.point].push_back(summary.value(summary_key::kState, "undecided"));
  }
  std::map<int, std::string> out;
  for (const auto& [p, s] : states) out[p] = analysis::majority_state(s);
  return out;
}

std::vector<std::vector<ConfigValue>> refinement_points(const std::vector<SweepRun>& runs,
                                                        const std::map<int, std::string>& majority,
                                                        const RefineSpec& spec) {
  const auto ax = static_cast<std::size_t>(spec.axis);
  // Lines: the values of the other axes -> (value along the axis, point).
  std::map<std::string, std::vector<std::pair<double, int>>> lines;
  std::map<int, const SweepRun*> first_run;
  for (const auto& r : runs) {
    if (r.replica != 0) continue;
    std::string key;
    for (std::size_t a = 0; a < r.axis_values.size(); ++a)
      if (a != ax) key += value_text(r.axis_values[a]) + "\x1f";
    lines[key].emplace_back(number_of(r.axis_values[ax]), r.point);
    first_run[r.point] = &r;
  }
  std::vector<std::vector<ConfigValue>> fresh;
  for (auto& [key, pts] : lines) {
    std::sort(pts.begin(), pts.end());
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const auto a = majority.find(pts[i - 1].second), b = majority.find(pts[i].second);
      if (a == majority.end() || b == majority.end() || a->second == b->second) continue;
      if (pts[i].first - pts[i - 1].first <= spec.step * (1 + 1e-9)) continue;
      // Rounded to 1e-9 so that bisections of decimal grids stay decimal (0.6, 0.65 -> 0.625).
      const double mid = std::round(0.5 * (pts[i - 1].first + pts[i].first) * 1e9) / 1e9;
      auto values = first_run[pts[i].second]->axis_values;
      values[ax] = std::holds_alternative<double>(values[ax])
                       ? ConfigValue{mid}
                       : ConfigValue{static_cast<std::int64_t>(std::llround(mid))};
      if (number_of(values[ax]) <= pts[i - 1].first || number_of(values[ax]) >= pts[i].first) continue;  // integers
      fresh.push_back(std::move(values));
    }
  }
  return fresh;
}

void add_refined_points(const SweepPlan& plan, const RunStore& store,
                        const std::vector<std::vector<ConfigValue>>& points) {
  const fs::path file = store.dir() / kRefinedFile;
  std::string text;
  if (fs::exists(file)) {
    text = read_file(file);
  } else {
    for (const auto& a : plan.axes) text += (text.empty() ? "" : ",") + a.key;
    text += "\n";
  }
  for (const auto& p : points) {
    std::string line;
    for (const auto& v : p) {
      const std::string t = value_text(v);
      if (t.find_first_of(",\"\n") != std::string::npos)
        throw ConfigError(fmt::format("--refine: the axis value '{}' holds a comma, quote or newline", t));
      line += (line.empty() ? "" : ",") + t;
    }
    text += line + "\n";
  }
  fs::create_directories(store.dir());
  write_file_atomic(file, text);
}

RefineRound refine_locally(const SweepPlan& plan, const RunStore& store, const RefineSpec& spec, LocalOptions options,
                           const std::function<bool(const RefineRound&)>& after_round) {
  options.busy_grace_s = std::numeric_limits<double>::infinity();
  for (int round = 0;; ++round) {
    RefineRound r;
    r.round = round;
    r.runs = all_runs(plan, store);
    store.write_manifest(plan, r.runs);
    r.result = run_local(plan, r.runs, store, options);
    if (r.result.signal == 0) r.fresh = refinement_points(r.runs, point_majorities(r.runs, store), spec);
    if (!after_round(r) || r.fresh.empty()) return r;
    add_refined_points(plan, store, r.fresh);
  }
}

}  // namespace granclock::sweep
