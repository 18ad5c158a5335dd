#include "sweep/Collect.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "io/ConfigFile.hpp"
#include "io/Plot.hpp"

namespace granclock::sweep {

namespace fs = std::filesystem;

namespace {

// A JSON scalar as a table cell: numbers as shortest round-trip text, null as an empty cell.
std::string cell(const nlohmann::json& j) {
  if (j.is_null()) return "";
  if (j.is_string()) return csv_field(j.get<std::string>());
  if (j.is_number_float()) return fmt::format("{}", j.get<double>());
  return csv_field(j.dump());
}

nlohmann::json field(const nlohmann::json& j, const char* key) {
  return j.contains(key) ? j[key] : nlohmann::json();
}

std::string gnuplot_string(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// One plotted axis: numeric keys at their values, others (strings, booleans) at 0, 1, 2, ...
struct PlotAxis {
  int axis = -1;  // index into plan.axes; -1: a single row at 0
  bool numeric = true;
  [[nodiscard]] double position(const SweepPlan& plan, const ConfigValue& v) const {
    if (numeric) {
      if (const auto* d = std::get_if<double>(&v)) return *d;
      return static_cast<double>(std::get<std::int64_t>(v));
    }
    const auto& vals = plan.axes[static_cast<std::size_t>(axis)].values;
    return static_cast<double>(std::find(vals.begin(), vals.end(), v) - vals.begin());
  }
};

PlotAxis make_axis(const SweepPlan& plan, int axis) {
  PlotAxis p;
  p.axis = axis;
  if (axis >= 0) {
    const auto& v = plan.axes[static_cast<std::size_t>(axis)].values.front();
    p.numeric = std::holds_alternative<double>(v) || std::holds_alternative<std::int64_t>(v);
  }
  return p;
}

int axis_index(const SweepPlan& plan, const std::string& key) {
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    if (plan.axes[a].key == key) return static_cast<int>(a);
  return -1;
}

std::string range_command(const char* which, const SweepPlan& plan, const PlotAxis& ax) {
  if (ax.axis < 0) return fmt::format("set {}range [-1:1]\nunset {}tics\n", which, which);
  const auto& vals = plan.axes[static_cast<std::size_t>(ax.axis)].values;
  std::string s;
  double lo = 0, hi = 0;
  if (ax.numeric) {
    lo = hi = ax.position(plan, vals.front());
    for (const auto& v : vals) {
      lo = std::min(lo, ax.position(plan, v));
      hi = std::max(hi, ax.position(plan, v));
    }
  } else {
    hi = static_cast<double>(vals.size() - 1);
    s += fmt::format("set {}tics (", which);
    for (std::size_t i = 0; i < vals.size(); ++i)
      s += fmt::format("{}{} {}", i ? ", " : "", gnuplot_string(value_text(vals[i])), i);
    s += ")\n";
  }
  const double pad = hi > lo ? 0.06 * (hi - lo) : (lo != 0 ? 0.1 * std::abs(lo) : 0.5);
  return s + fmt::format("set {}range [{}:{}]\n", which, lo - pad, hi + pad);
}

// Axis titles: the paper's symbols for the keys of its Fig. 1(d), the key itself for any other.
std::string axis_title(const std::string& key) {
  if (key == "drive.v_prime") return "driving velocity v' = v / sqrt(4 g r)   [drive.v_prime]";
  if (key == "gas.phi_h") return "heavy fraction Phi_h = N_h / N_0   [gas.phi_h]";
  return key;
}

struct StateStyle {
  const char* state;
  int point_type;
  const char* colour;
};
// Paper Fig. 1(d) style: one marker shape and colour per state.
constexpr StateStyle kStyles[] = {
    {"ASY", 5, "#d62728"}, {"HOM", 7, "#1f77b4"}, {"OSC", 9, "#2ca02c"}, {"undecided", 2, "#7f7f7f"}};

}  // namespace

std::string majority_state(const std::vector<std::string>& states) {
  std::map<std::string, int> votes;
  for (const auto& s : states) ++votes[s];
  for (const auto& [s, n] : votes)
    if (2 * n > static_cast<int>(states.size())) return s;
  return "undecided";
}

CollectResult collect(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store, bool plot) {
  CollectResult res;
  const fs::path& dir = store.dir();
  fs::create_directories(dir);

  std::string table = "index,point,replica,id";
  for (const auto& a : plan.axes) table.append(",").append(csv_field(a.key));
  table += ",seed,state,switches,reversal_fraction,mean_dwell,clustered_fraction,mean_max_fraction,runtime_s\n";

  std::map<int, std::vector<std::string>> point_states;  // point -> states of its complete replicas
  for (const auto& run : runs) {
    const auto st = store.status(run);
    if (st != RunStatus::Complete) {
      ++(st == RunStatus::Failed ? res.failed : res.pending);
      continue;
    }
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(read_file(store.summary_file(run)));
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("run {} is marked complete but its summary cannot be read ({}): {}", run.id,
                                           store.summary_file(run).string(), e.what()));
    }
    const auto completion = store.completion(run).value_or(nlohmann::json::object());
    const std::string state = summary.value("state", "undecided");
    table += fmt::format("{},{},{},{}", run.index, run.point, run.replica, run.id);
    for (const auto& v : run.axis_values) table.append(",").append(csv_field(value_text(v)));
    table += fmt::format(",{},{},{},{},{},{},{},{}\n", run.seed, csv_field(state), cell(field(summary, "switches")),
                         cell(field(summary, "reversal_fraction")), cell(field(summary, "mean_dwell")),
                         cell(field(summary, "clustered_fraction")), cell(field(summary, "mean_max_fraction")),
                         cell(field(completion, "wall_seconds")));
    point_states[run.point].push_back(state);
    ++res.rows;
  }
  res.table = dir / kTableFile;
  write_file_atomic(res.table, table);

  // The figure's axes: v' across and phi_h up when the plan has them (paper Fig. 1(d)).
  int xi = plan.plot_x.empty() ? axis_index(plan, "drive.v_prime") : axis_index(plan, plan.plot_x);
  int yi = plan.plot_y.empty() ? axis_index(plan, "gas.phi_h") : axis_index(plan, plan.plot_y);
  for (int a = 0; a < static_cast<int>(plan.axes.size()); ++a) {
    if (xi < 0 && a != yi) xi = a;
    if (yi < 0 && a != xi) yi = a;
  }
  const PlotAxis px = make_axis(plan, xi), py = make_axis(plan, yi);

  std::string states = "point";
  for (const auto& a : plan.axes) states.append(",").append(csv_field(a.key));
  states += ",x,y,state,votes,replicas_complete\n";
  for (const auto& run : runs) {
    if (run.replica != 0 || !point_states.count(run.point)) continue;
    const auto& s = point_states[run.point];
    const auto m = majority_state(s);
    states += std::to_string(run.point);
    for (const auto& v : run.axis_values) states.append(",").append(csv_field(value_text(v)));
    const double x = xi >= 0 ? px.position(plan, run.axis_values[static_cast<std::size_t>(xi)]) : 0.0;
    const double y = yi >= 0 ? py.position(plan, run.axis_values[static_cast<std::size_t>(yi)]) : 0.0;
    states += fmt::format(",{},{},{},{},{}\n", x, y, m, std::count(s.begin(), s.end(), m), s.size());
  }
  res.states = dir / kStatesFile;
  write_file_atomic(res.states, states);

  if (!plot) return res;
  if (plan.axes.size() > 2) {
    res.plot_note = fmt::format("no figure: the plan has {} axes, a phase diagram shows one or two", plan.axes.size());
    return res;
  }
  if (point_states.empty()) {
    res.plot_note = "no figure: no run is complete";
    return res;
  }
  const int state_col = static_cast<int>(plan.axes.size()) + 4;  // point, axes..., x, y, state
  std::string body = "set datafile separator ','\nset grid\nset key outside right top box\n";
  const std::string title =
      plan.description.empty() ? fmt::format("granclock sweep: {} model", plan.model) : plan.description;
  body += fmt::format(
      "set title {} noenhanced\n",
      gnuplot_string(plan.replicas > 1 ? fmt::format("{} (majority of {} replicas)", title, plan.replicas) : title));
  body += fmt::format("set xlabel {} noenhanced\n",
                      gnuplot_string(xi >= 0 ? axis_title(plan.axes[std::size_t(xi)].key) : ""));
  body += fmt::format("set ylabel {} noenhanced\n",
                      gnuplot_string(yi >= 0 ? axis_title(plan.axes[std::size_t(yi)].key) : ""));
  body += range_command("x", plan, px) + range_command("y", plan, py);
  std::string plots;
  for (const auto& style : kStyles) {
    const bool present = std::any_of(point_states.begin(), point_states.end(),
                                     [&](const auto& p) { return majority_state(p.second) == style.state; });
    if (!present) continue;  // gnuplot refuses a plot whose every point is undefined
    plots += fmt::format(
        "{}'{}' skip 1 using {}:(strcol({}) eq '{}' ? ${} : NaN) with points pt {} ps 2 lc rgb '{}' "
        "title '{}'",
        plots.empty() ? "plot " : ", \\\n     ", kStatesFile, state_col - 2, state_col, style.state, state_col - 1,
        style.point_type, style.colour, style.state);
  }
  body += plots + "\n";
  std::string script =
      "# Phase diagram of a granclock sweep (paper Fig. 1(d) style): majority state per point.\n"
      "# Data: " +
      std::string(kStatesFile) + " (written by granclock sweep --collect).\n";
  script += "set terminal pngcairo size 1000,700 font 'Sans,12'\nset output 'phase_diagram.png'\n" + body;
  script +=
      "set terminal svg size 1000,700 font 'Sans,12' background rgb 'white'\nset output 'phase_diagram.svg'\n" + body;
  const auto gp = dir / kPlotScript;
  write_file_atomic(gp, script);
  run_gnuplot(gp);
  res.plotted = true;
  return res;
}

}  // namespace granclock::sweep
