#include "sweep/Plan.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <set>

#include "io/ConfigFile.hpp"
#include "sweep/Hash.hpp"

namespace granclock::sweep {

namespace {

const std::vector<std::string> kSweepKeys{"model",   "description", "replicas", "chunk",
                                          "command", "axes",        "plot_x",   "plot_y"};
constexpr std::size_t kMaxRuns = 1000000;  // a typo in a linspace should not create a billion directories

[[noreturn]] void fail(const std::string& msg) {
  throw ConfigError(msg);
}

const char* node_kind(const toml::node& n) {
  if (n.is_array()) return "array";
  if (n.is_table()) return "table";
  if (n.is_string()) return "string";
  if (n.is_boolean()) return "boolean";
  if (n.is_number()) return "number";
  return "date/time";
}

ConfigValue scalar_value(const toml::node& node, const std::string& where) {
  if (auto b = node.value_exact<bool>()) return *b;
  if (auto i = node.value_exact<std::int64_t>()) return *i;
  if (auto d = node.value_exact<double>()) return *d;
  if (auto s = node.value_exact<std::string>()) return *s;
  fail(fmt::format("{}: expected a boolean, number or string (got a {})", where, node_kind(node)));
}

// Checks value against the key's type and range and returns it as the key stores it (1 -> 1.0).
ConfigValue canonical(const KeySpec& spec, const ConfigValue& value, const std::string& where) {
  Config scratch;
  try {
    assign(scratch, spec, value);
  } catch (const ConfigError& e) {
    fail(fmt::format("{}: {}", where, e.what()));
  }
  return spec.get(scratch);
}

// Twelve significant digits: linspace(0.3, 1.5, 13) gives 0.4, not 0.39999999999999997, so the
// values (and the run ids) are those the user would have typed.
double tidy(double x) {
  return std::stod(fmt::format("{:.12g}", x));
}

std::vector<ConfigValue> linspace_values(const KeySpec& spec, const toml::table& t, const std::string& where) {
  if (t.size() != 1)
    fail(fmt::format("{}: an axis table must be {{ linspace = [start, stop, num] }} and nothing else", where));
  const auto* arr = t.get("linspace")->as_array();
  if (!arr || arr->size() != 3)
    fail(fmt::format("{}: linspace must be an array [start, stop, num] of three numbers", where));
  if (spec.type != ValueType::Real) {
    fail(fmt::format("{}: linspace needs a real-valued key; '{}' is {} (give a list of values)", where, spec.name,
                     spec.type_name()));
  }
  auto number = [&](std::size_t i, const char* what) {
    const auto& n = *arr->get(i);
    if (auto v = n.value<double>(); v && n.is_number() && std::isfinite(*v)) return *v;
    fail(fmt::format("{}: linspace {} must be a finite number (got a {})", where, what, node_kind(n)));
  };
  const double start = number(0, "start");
  const double stop = number(1, "stop");
  const auto num = arr->get(2)->value_exact<std::int64_t>();
  if (!num || *num < 1 || *num > static_cast<std::int64_t>(kMaxRuns))
    fail(fmt::format("{}: linspace num must be an integer in [1, {}]", where, kMaxRuns));
  if (*num > 1 && start == stop) fail(fmt::format("{}: linspace with num > 1 needs start != stop", where));
  std::vector<ConfigValue> values;
  for (std::int64_t i = 0; i < *num; ++i) {
    const double x = *num == 1       ? start
                     : i == *num - 1 ? stop
                                     : start + (stop - start) * static_cast<double>(i) / static_cast<double>(*num - 1);
    values.emplace_back(tidy(x));
  }
  return values;
}

struct AxisSource {
  Axis axis;
  toml::source_position pos;
};

void collect_axes(const toml::table& table, const std::string& prefix, std::vector<AxisSource>& out) {
  for (const auto& [k, node] : table) {
    const std::string name = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    const std::string where = "sweep.axes." + name;
    const auto* sub = node.as_table();
    if (sub && !sub->contains("linspace")) {
      collect_axes(*sub, name, out);
      continue;
    }
    const KeySpec* spec = find_key(name);
    if (!spec) fail(fmt::format("{}: unknown config key '{}' (see docs/CONFIG.md)", where, name));
    Axis axis{name, {}};
    if (sub) {
      for (const auto& v : linspace_values(*spec, *sub, where)) axis.values.push_back(canonical(*spec, v, where));
    } else if (const auto* arr = node.as_array()) {
      for (std::size_t i = 0; i < arr->size(); ++i) {
        const std::string item = fmt::format("{}[{}]", where, i);
        axis.values.push_back(canonical(*spec, scalar_value(*arr->get(i), item), item));
      }
    } else {
      fail(
          fmt::format("{}: an axis is a list of values or {{ linspace = [start, stop, num] }} (got a single {}; "
                      "write [value] for one value)",
                      where, node_kind(node)));
    }
    if (axis.values.empty()) fail(fmt::format("{}: empty axis (give at least one value)", where));
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (axis.values[i] == axis.values[j])
          fail(fmt::format("{}: value {} appears twice", where, format_value(axis.values[i])));
      }
    }
    out.push_back({std::move(axis), node.source().begin});
  }
}

int positive_int(const toml::table& sweep, const char* key, int fallback) {
  const auto* n = sweep.get(key);
  if (!n) return fallback;
  const auto v = n->value_exact<std::int64_t>();
  if (!v || *v < 1 || *v > 1000000) {
    fail(fmt::format("sweep.{}: must be an integer >= 1 (got {})", key,
                     v ? std::to_string(*v) : std::string("a ") + node_kind(*n)));
  }
  return static_cast<int>(*v);
}

std::string optional_string(const toml::table& sweep, const char* key) {
  const auto* n = sweep.get(key);
  if (!n) return {};
  const auto v = n->value_exact<std::string>();
  if (!v) fail(fmt::format("sweep.{}: must be a string (got a {})", key, node_kind(*n)));
  return *v;
}

}  // namespace

std::string value_text(const ConfigValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  return format_value(v);
}

SweepPlan parse_plan(const std::string& text, const std::string& origin) {
  SweepPlan plan;
  plan.origin = origin;
  plan.text = text;
  apply_toml_text(plan.base, text, origin, {"sweep"});
  validate(plan.base);

  toml::table doc;
  try {
    doc = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {  // apply_toml_text reports syntax errors first; kept for safety
    fail(fmt::format("{}: TOML syntax error: {}", origin, e.description()));
  }
  const auto* sweep = doc.get_as<toml::table>("sweep");
  if (!sweep) fail(fmt::format("{}: no [sweep] table (a plan needs at least sweep.model)", origin));
  for (const auto& [k, node] : *sweep) {
    if (std::find(kSweepKeys.begin(), kSweepKeys.end(), std::string(k.str())) == kSweepKeys.end())
      fail(fmt::format("{}: unknown key 'sweep.{}' (allowed: {})", origin, k.str(), fmt::join(kSweepKeys, ", ")));
  }

  plan.model = optional_string(*sweep, "model");
  if (plan.model.empty()) fail(fmt::format("{}: sweep.model is required (e.g. model = \"flux\")", origin));
  if (plan.model.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
    fail(fmt::format("sweep.model = \"{}\": must be a granclock sub-command name (e.g. flux, md)", plan.model));
  plan.description = optional_string(*sweep, "description");
  plan.replicas = positive_int(*sweep, "replicas", 1);
  plan.chunk = positive_int(*sweep, "chunk", 1);
  plan.plot_x = optional_string(*sweep, "plot_x");
  plan.plot_y = optional_string(*sweep, "plot_y");

  plan.command = kDefaultCommand;
  if (const auto* n = sweep->get("command")) {
    const auto* arr = n->as_array();
    if (!arr || arr->empty()) fail("sweep.command: must be a non-empty array of strings");
    plan.command.clear();
    for (const auto& item : *arr) {
      const auto s = item.value_exact<std::string>();
      if (!s) fail(fmt::format("sweep.command: every element must be a string (got a {})", node_kind(item)));
      plan.command.push_back(*s);
    }
  }

  if (const auto* n = sweep->get("axes")) {
    const auto* axes = n->as_table();
    if (!axes) fail(fmt::format("sweep.axes: must be a table of axes (got a {})", node_kind(*n)));
    std::vector<AxisSource> found;
    collect_axes(*axes, "", found);
    // toml++ iterates tables in key order; the plan's own order (first axis = slowest) is kept.
    std::stable_sort(found.begin(), found.end(), [](const AxisSource& a, const AxisSource& b) {
      return std::pair(a.pos.line, a.pos.column) < std::pair(b.pos.line, b.pos.column);
    });
    std::set<std::string> seen;
    for (auto& a : found) {
      if (!seen.insert(a.axis.key).second) fail(fmt::format("sweep.axes.{}: axis given twice", a.axis.key));
      plan.axes.push_back(std::move(a.axis));
    }
  }
  for (const auto* which : {&plan.plot_x, &plan.plot_y}) {
    if (!which->empty() &&
        std::none_of(plan.axes.begin(), plan.axes.end(), [&](const Axis& a) { return a.key == *which; })) {
      fail(fmt::format("sweep.{}: '{}' is not one of the plan's axes", which == &plan.plot_x ? "plot_x" : "plot_y",
                       *which));
    }
  }

  auto runs = static_cast<std::size_t>(plan.replicas);
  for (const auto& a : plan.axes) {
    runs *= a.values.size();
    if (runs > kMaxRuns) fail(fmt::format("{}: the plan expands to more than {} runs", origin, kMaxRuns));
  }
  return plan;
}

SweepPlan load_plan(const std::filesystem::path& file) {
  return parse_plan(read_file(file), file.string());
}

std::uint64_t point_hash(const std::string& model, const Config& point_config) {
  return fnv1a64("granclock sweep point\nmodel = " + model + "\n" + resolved_toml(point_config));
}

std::uint64_t replica_seed(std::uint64_t point_hash_value, int replica) {
  // run.seed accepts [0, 2^53] (it must survive a round trip through a JSON double).
  return splitmix64(point_hash_value + static_cast<std::uint64_t>(replica)) & ((std::uint64_t{1} << 53) - 1);
}

std::string run_id(const std::string& model, const std::string& resolved_config_text) {
  return hex16(fnv1a64("granclock sweep run\nmodel = " + model + "\n" + resolved_config_text));
}

std::size_t point_count(const SweepPlan& plan) {
  std::size_t n = 1;
  for (const auto& a : plan.axes) n *= a.values.size();
  return n;
}

std::vector<SweepRun> expand_plan(const SweepPlan& plan) {
  const std::size_t points = point_count(plan);
  std::vector<std::vector<ConfigValue>> values(points, std::vector<ConfigValue>(plan.axes.size()));
  for (std::size_t p = 0; p < points; ++p) {
    std::size_t rest = p;  // mixed-radix digits of p, last axis fastest
    for (std::size_t a = plan.axes.size(); a-- > 0;) {
      const auto& axis = plan.axes[a];
      values[p][a] = axis.values[rest % axis.values.size()];
      rest /= axis.values.size();
    }
  }
  return expand_points(plan, values, 0);
}

std::vector<SweepRun> expand_points(const SweepPlan& plan, const std::vector<std::vector<ConfigValue>>& points,
                                    int first_point) {
  const KeySpec* seed_key = find_key("run.seed");
  std::vector<SweepRun> runs;
  runs.reserve(points.size() * static_cast<std::size_t>(plan.replicas));
  std::set<std::string> ids;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const int p = first_point + static_cast<int>(k);
    const auto& values = points[k];
    Config point_cfg = plan.base;
    for (std::size_t a = 0; a < plan.axes.size(); ++a) assign(point_cfg, *find_key(plan.axes[a].key), values[a]);
    try {
      validate(point_cfg);
    } catch (const ConfigError& e) {
      std::string at;
      for (std::size_t a = 0; a < plan.axes.size(); ++a)
        at += fmt::format("{}{} = {}", a ? ", " : "", plan.axes[a].key, format_value(values[a]));
      fail(fmt::format("{}: point {} ({}) is not a valid configuration: {}", plan.origin, p, at, e.what()));
    }
    const std::uint64_t h = point_hash(plan.model, point_cfg);
    for (int r = 0; r < plan.replicas; ++r) {
      SweepRun run;
      run.index = p * plan.replicas + r;
      run.point = p;
      run.replica = r;
      run.axis_values = values;
      run.seed = replica_seed(h, r);
      run.config = point_cfg;
      assign(run.config, *seed_key, ConfigValue{static_cast<std::int64_t>(run.seed)});
      run.config_text = resolved_toml(run.config);
      run.id = run_id(plan.model, run.config_text);
      if (!ids.insert(run.id).second)
        fail(fmt::format("{}: two runs of the plan have the same configuration (id {})", plan.origin, run.id));
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

std::string axes_text(const SweepPlan& plan, const SweepRun& run) {
  std::string s;
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    s += fmt::format("{}{}={}", a ? " " : "", plan.axes[a].key, value_text(run.axis_values[a]));
  if (plan.replicas > 1) s += fmt::format("{}replica={}", s.empty() ? "" : " ", run.replica);
  return s;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';  // a quote inside a CSV field is doubled
    q += c;
  }
  return q + "\"";
}

}  // namespace granclock::sweep
