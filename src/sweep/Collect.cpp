#include "sweep/Collect.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/Ensemble.hpp"
#include "io/ConfigFile.hpp"
#include "io/Plot.hpp"
#include "io/Summary.hpp"
#include "io/SummaryKeys.hpp"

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

struct Span {
  double lo = 0, hi = 0;
};

Span span_of(const SweepPlan& plan, const PlotAxis& ax) {
  if (ax.axis < 0) return {-1, 1};
  const auto& vals = plan.axes[static_cast<std::size_t>(ax.axis)].values;
  std::vector<double> v;
  v.reserve(vals.size());
  for (const auto& x : vals) v.push_back(ax.position(plan, x));
  std::sort(v.begin(), v.end());
  const double lo = v.front(), hi = v.back();
  double pad = hi > lo ? 0.06 * (hi - lo) : (lo != 0 ? 0.1 * std::abs(lo) : 0.5);
  for (std::size_t i = 1; i < v.size(); ++i)  // room for a marker (a pie) at the edges
    if (v[i] > v[i - 1]) pad = std::max(pad, std::min(0.5 * (v[i] - v[i - 1]), 0.15 * (hi - lo)));
  return {lo - pad, hi + pad};
}

std::string range_command(const char* which, const SweepPlan& plan, const PlotAxis& ax) {
  if (ax.axis < 0) return fmt::format("set {}range [-1:1]\nunset {}tics\n", which, which);
  const auto& vals = plan.axes[static_cast<std::size_t>(ax.axis)].values;
  std::string s;
  if (!ax.numeric) {
    s += fmt::format("set {}tics (", which);
    for (std::size_t i = 0; i < vals.size(); ++i)
      s += fmt::format("{}{} {}", i ? ", " : "", gnuplot_string(value_text(vals[i])), i);
    s += ")\n";
  }
  const Span span = span_of(plan, ax);
  return s + fmt::format("set {}range [{}:{}]\n", which, span.lo, span.hi);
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
// Paper Fig. 1(d) style: one marker shape and colour per state (analysis::state_names() order).
constexpr StateStyle kStyles[] = {{"ASY", 5, "#d62728"},    {"HOM", 7, "#1f77b4"},   {"OSC", 9, "#2ca02c"},
                                  {"d-OSC", 11, "#9467bd"}, {"SLOW", 13, "#ff7f0e"}, {"undecided", 2, "#7f7f7f"}};

nlohmann::json read_summary(const RunStore& store, const SweepRun& run) {
  try {
    return nlohmann::json::parse(read_file(store.summary_file(run)));
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("run {} is marked complete but its summary cannot be read ({}): {}", run.id,
                                         store.summary_file(run).string(), e.what()));
  }
}

std::string number_or_empty(double v) {
  return std::isfinite(v) ? fmt::format("{}", v) : "";
}

struct Layout {  // the figure's axes: v' across and phi_h up when the plan has them (paper Fig. 1(d))
  int xi = -1, yi = -1;
  PlotAxis px, py;
};

Layout layout_of(const SweepPlan& plan) {
  Layout l;
  l.xi = plan.plot_x.empty() ? axis_index(plan, "drive.v_prime") : axis_index(plan, plan.plot_x);
  l.yi = plan.plot_y.empty() ? axis_index(plan, "gas.phi_h") : axis_index(plan, plan.plot_y);
  for (int a = 0; a < static_cast<int>(plan.axes.size()); ++a) {
    if (l.xi < 0 && a != l.yi) l.xi = a;
    if (l.yi < 0 && a != l.xi) l.yi = a;
  }
  l.px = make_axis(plan, l.xi);
  l.py = make_axis(plan, l.yi);
  return l;
}

struct PointSummary {
  const SweepRun* first = nullptr;  // replica 0 of the point
  double x = 0, y = 0;
  analysis::EnsemblePoint ensemble;
};

std::string states_table(const SweepPlan& plan, const std::vector<PointSummary>& points) {
  std::string t = "point";
  for (const auto& a : plan.axes) t.append(",").append(csv_field(a.key));
  t += ",x,y,state,votes,replicas_complete,significant";
  for (const auto& name : analysis::state_names()) t += fmt::format(",n_{0},frac_{0},lo_{0},hi_{0}", name);
  t += ",lifetime,lifetime_lo,lifetime_hi,lifetimes_complete,lifetimes_censored,run_length,lifetime_beyond_run,"
       "lifetime_shown,lifetime_is_bound\n";
  for (const auto& p : points) {
    const auto& e = p.ensemble;
    t += std::to_string(p.first->point);
    for (const auto& v : p.first->axis_values) t.append(",").append(csv_field(value_text(v)));
    t += fmt::format(",{},{},{},{},{},{}", p.x, p.y, e.majority, e.majority_runs, e.replicas, e.significant ? 1 : 0);
    for (const auto& sh : e.shares) t += fmt::format(",{},{},{},{}", sh.runs, sh.fraction, sh.ci.lo, sh.ci.hi);
    t += fmt::format(",{},{},{},{},{},{},{},{},{}\n", number_or_empty(e.lifetime.mean),
                     number_or_empty(e.lifetime.ci.lo), number_or_empty(e.lifetime.ci.hi), e.lifetime.completed,
                     e.lifetime.censored, e.run_length, e.lifetime_beyond_run ? 1 : 0,
                     number_or_empty(analysis::shown_lifetime(e)), e.lifetime_is_bound ? 1 : 0);
  }
  return t;
}

// The smallest gap between neighbouring positions of the points along one axis (the span if all
// share one): refined points sit between the plan's values.
double smallest_step(std::vector<double> v, const Span& span) {
  std::sort(v.begin(), v.end());
  double step = span.hi - span.lo;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] > v[i - 1] + 1e-12 * step) step = std::min(step, v[i] - v[i - 1]);
  return step;
}

// Pie wedges: one row per point and state with runs, angles in degrees (gnuplot's circles).
std::string wedges_table(const std::vector<PointSummary>& points, double radius) {
  std::string t = "x,y,radius,angle_from,angle_to,state,significant\n";
  for (const auto& p : points) {
    double a = 90;  // from the top, clockwise in the states' order
    for (const auto& sh : p.ensemble.shares) {
      if (sh.runs == 0) continue;
      // A whole pie as 0 .. 360: gnuplot reduces the angles mod 360, and -270 .. 90 would be empty.
      const double b = sh.runs == p.ensemble.replicas ? a - 360.0 : a - 360.0 * sh.fraction;
      if (sh.runs == p.ensemble.replicas) a = 360.0;
      t += fmt::format("{},{},{},{},{},{},{}\n", p.x, p.y, radius, sh.runs == p.ensemble.replicas ? 0.0 : b, a,
                       sh.state, p.ensemble.significant ? 1 : 0);
      a = b;
    }
  }
  return t;
}

constexpr int kWidth = 1000, kHeight = 700;
constexpr double kPlotWidth = 0.68 * kWidth, kPlotHeight = 0.78 * kHeight;  // the area inside the borders, about

std::string common_header(const SweepPlan& plan, const Layout& l, const std::string& title) {
  std::string body = "set datafile separator ','\nset grid\nset key outside right top box width 2\n";
  body += fmt::format("set title {} noenhanced\n", gnuplot_string(title));
  body += fmt::format("set xlabel {} noenhanced\n",
                      gnuplot_string(l.xi >= 0 ? axis_title(plan.axes[std::size_t(l.xi)].key) : ""));
  body += fmt::format("set ylabel {} noenhanced\n",
                      gnuplot_string(l.yi >= 0 ? axis_title(plan.axes[std::size_t(l.yi)].key) : ""));
  return body + range_command("x", plan, l.px) + range_command("y", plan, l.py);
}

std::string both_terminals(const std::string& stem, const std::string& comment, const std::string& body) {
  std::string script = comment;
  script +=
      fmt::format("set terminal pngcairo size {},{} font 'Sans,12'\nset output '{}.png'\n", kWidth, kHeight, stem) +
      body;
  script += fmt::format("set terminal svg size {},{} font 'Sans,12' background rgb 'white'\nset output '{}.svg'\n",
                        kWidth, kHeight, stem) +
            body;
  return script;
}

// Fig. 1(d) as a measurement: a pie of the replicas' states at each point; a thick black rim
// where the majority is significant (its 95 % Wilson interval above 1/2).
std::string pies_body(const SweepPlan& plan, const Layout& l, const std::vector<PointSummary>& points) {
  std::string title =
      plan.description.empty() ? fmt::format("granclock sweep: {} model", plan.model) : plan.description;
  int most = 0;
  for (const auto& p : points) most = std::max(most, p.ensemble.replicas);
  title += fmt::format(" - share of replicas per state ({} per point)", most);
  std::string body = common_header(plan, l, title) + "set style fill solid 1.0 border rgb 'white'\n";
  std::string plots;
  const auto add = [&](const std::string& p) { plots += (plots.empty() ? "plot " : ", \\\n     ") + p; };
  for (const auto& style : kStyles) {
    const bool present = std::any_of(points.begin(), points.end(), [&](const PointSummary& p) {
      return std::any_of(p.ensemble.shares.begin(), p.ensemble.shares.end(),
                         [&](const auto& sh) { return sh.state == style.state && sh.runs > 0; });
    });
    if (!present) continue;  // gnuplot refuses a plot whose every point is undefined
    add(fmt::format("'{}' skip 1 using (strcol(6) eq '{}' ? $1 : NaN):2:3:4:5 with circles lc rgb '{}' title '{}'",
                    kWedgesFile, style.state, style.colour, style.state));
  }
  const bool any_significant =
      std::any_of(points.begin(), points.end(), [](const PointSummary& p) { return p.ensemble.significant; });
  if (any_significant) {
    add(
        fmt::format("'{}' skip 1 using ($7 == 1 ? $1 : NaN):2:3 with circles fs empty border lw 3 lc rgb 'black' "
                    "title 'significant majority (95 %)'",
                    kWedgesFile));
  }
  return body + plots + "\n";
}

// The second panel: the mean cluster lifetime (exponential MLE over all replicas' episodes) on a
// log colour scale (where no cluster ended, its lower bound); a triangle where the lower bound is
// longer than a run, a circle where no cluster ended but the bound is shorter (a late cluster cut by
// the run's end), a cross where no replica had a cluster.
std::string lifetime_body(const SweepPlan& plan, const Layout& l, const std::vector<PointSummary>& points) {
  std::string body = common_header(plan, l, "mean cluster lifetime (censored exponential MLE over all replicas)");
  body +=
      "set logscale cb\nset cblabel 'mean cluster lifetime, units of sqrt(r/g)' noenhanced\nset format cb '%g'\n"
      "set palette defined (0 '#fde725', 1 '#21918c', 2 '#440154')\n";
  // Columns of states_table(): point, axes..., x, y, state, votes, replicas, significant, 4 per state,
  // then lifetime, lo, hi, complete, censored, run_length, beyond, shown, bound.
  const int x = static_cast<int>(plan.axes.size()) + 2;
  const int life = x + 6 + 4 * static_cast<int>(analysis::state_names().size());
  std::string plots;
  const auto add = [&](const std::string& p) { plots += (plots.empty() ? "plot " : ", \\\n     ") + p; };
  const bool any_life = std::any_of(points.begin(), points.end(), [](const PointSummary& p) {
    return std::isfinite(analysis::shown_lifetime(p.ensemble));
  });
  const bool any_beyond =
      std::any_of(points.begin(), points.end(), [](const PointSummary& p) { return p.ensemble.lifetime_beyond_run; });
  const bool any_bound = std::any_of(points.begin(), points.end(), [](const PointSummary& p) {
    return analysis::lifetime_bound_within_run(p.ensemble);
  });
  const bool any_none = std::any_of(points.begin(), points.end(), [](const PointSummary& p) {
    return p.ensemble.lifetime.completed + p.ensemble.lifetime.censored == 0;
  });
  // Colour: the estimate, or its lower bound where no cluster ended.
  if (any_life) {
    add(
        fmt::format("'{}' skip 1 using (valid({}) ? ${} : NaN):{}:{} with points pt 5 ps 5 lc palette title "
                    "'lifetime (colour)'",
                    kStatesFile, life + 7, x, x + 1, life + 7));
  }
  if (any_beyond) {
    add(
        fmt::format("'{}' skip 1 using (${} == 1 ? ${} : NaN):{} with points pt 8 ps 3 lw 2 lc rgb 'black' "
                    "title 'exceeds the run: no change seen'",
                    kStatesFile, life + 6, x, x + 1));
  }
  if (any_bound) {
    add(
        fmt::format("'{}' skip 1 using (${} == 1 && ${} == 0 ? ${} : NaN):{} with points pt 6 ps 3 lw 2 lc rgb "
                    "'black' title 'no cluster ended: colour is a lower bound'",
                    kStatesFile, life + 8, life + 6, x, x + 1));
  }
  if (any_none) {
    add(
        fmt::format("'{}' skip 1 using (${} + ${} == 0 ? ${} : NaN):{} with points pt 2 ps 2 lw 2 lc rgb '#7f7f7f' "
                    "title 'no cluster'",
                    kStatesFile, life + 3, life + 4, x, x + 1));
  }
  return body + plots + "\n";
}

}  // namespace

CollectResult collect(const SweepPlan& plan, const std::vector<SweepRun>& runs, const RunStore& store, bool plot) {
  CollectResult res;
  const fs::path& dir = store.dir();
  fs::create_directories(dir);

  std::string table = "index,point,replica,id";
  for (const auto& a : plan.axes) table.append(",").append(csv_field(a.key));
  table +=
      ",seed,state,switches,reversal_fraction,mean_dwell,clustered_fraction,mean_max_fraction,light_switches,"
      "heavy_switches,lifetimes_complete,lifetimes_censored,runtime_s\n";  // runtime last: it differs between runs

  std::map<int, std::vector<analysis::ReplicaResult>> replicas;  // point -> its complete replicas
  for (const auto& run : runs) {
    const auto st = store.status(run);
    if (st != RunStatus::Complete) {
      ++(st == RunStatus::Failed ? res.failed : res.pending);
      continue;
    }
    const nlohmann::json summary = read_summary(store, run);
    const auto completion = store.completion(run).value_or(nlohmann::json::object());
    const auto replica = replica_result(summary);
    const auto species_switches = [&](const char* name) {
      return summary.contains(name) ? cell(field(summary[name], "switches")) : std::string();
    };
    table += fmt::format("{},{},{},{}", run.index, run.point, run.replica, run.id);
    for (const auto& v : run.axis_values) table.append(",").append(csv_field(value_text(v)));
    table += fmt::format(
        ",{},{},{},{},{},{},{},{},{},{},{},{}\n", run.seed, csv_field(replica.state),
        cell(field(summary, summary_key::kSwitches)), cell(field(summary, summary_key::kReversalFraction)),
        cell(field(summary, summary_key::kMeanDwell)), cell(field(summary, summary_key::kClusteredFraction)),
        cell(field(summary, summary_key::kMeanMaxFraction)), species_switches(summary_key::kLight),
        species_switches(summary_key::kHeavy), replica.complete.size(), replica.censored.size(),
        cell(field(completion, "wall_seconds")));
    replicas[run.point].push_back(replica);
    ++res.rows;
  }
  res.table = dir / kTableFile;
  write_file_atomic(res.table, table);

  const Layout l = layout_of(plan);
  std::vector<PointSummary> points;
  for (const auto& run : runs) {
    if (run.replica != 0 || !replicas.count(run.point)) continue;
    PointSummary p;
    p.first = &run;
    p.x = l.xi >= 0 ? l.px.position(plan, run.axis_values[static_cast<std::size_t>(l.xi)]) : 0.0;
    p.y = l.yi >= 0 ? l.py.position(plan, run.axis_values[static_cast<std::size_t>(l.yi)]) : 0.0;
    p.ensemble = analysis::summarise_ensemble(replicas[run.point]);
    points.push_back(p);
  }
  res.states = dir / kStatesFile;
  write_file_atomic(res.states, states_table(plan, points));

  // Pies of a size that fits the grid on the figure: a fraction of the smaller step, in pixels.
  const Span sx = span_of(plan, l.px), sy = span_of(plan, l.py);
  const double px_per_x = kPlotWidth / (sx.hi - sx.lo), px_per_y = kPlotHeight / (sy.hi - sy.lo);
  std::vector<double> xs, ys;
  for (const auto& p : points) xs.push_back(p.x), ys.push_back(p.y);
  const double r_px = 0.42 * std::min(smallest_step(xs, sx) * px_per_x, smallest_step(ys, sy) * px_per_y);
  write_file_atomic(dir / kWedgesFile, wedges_table(points, std::min(r_px, 60.0) / px_per_x));

  if (!plot) return res;
  if (plan.axes.size() > 2) {
    res.plot_note = fmt::format("no figure: the plan has {} axes, a phase diagram shows one or two", plan.axes.size());
    return res;
  }
  if (points.empty()) {
    res.plot_note = "no figure: no run is complete";
    return res;
  }
  const std::string data_note =
      fmt::format("# Data: {} and {} (written by granclock sweep --collect).\n", kStatesFile, kWedgesFile);
  const auto gp = dir / kPlotScript;
  write_file_atomic(gp, both_terminals("phase_diagram",
                                       "# Phase diagram of a granclock sweep (paper Fig. 1(d)): the share of replicas "
                                       "in each state, per point.\n" +
                                           data_note,
                                       pies_body(plan, l, points)));
  run_gnuplot(gp);
  const auto gp_life = dir / kLifetimeScript;
  write_file_atomic(gp_life, both_terminals("phase_diagram_lifetime",
                                            "# Mean cluster lifetime per point of a granclock sweep.\n" + data_note,
                                            lifetime_body(plan, l, points)));
  run_gnuplot(gp_life);
  res.plotted = true;
  return res;
}

}  // namespace granclock::sweep
