#include "report/Figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "io/ConfigFile.hpp"
#include "io/Plot.hpp"

namespace granclock::report {

namespace fs = std::filesystem;

namespace {

std::string rel(const std::string& file) {
  return std::string(kFigureDir) + "/" + file;
}

FigureFiles files_of(const std::string& stem) {
  return {rel(stem + ".png"), {rel(stem + ".svg"), rel(stem + ".csv"), rel(stem + ".gp")}};
}

// The v' axis of a figure: its points' own span, padded; the paper's 0.3 - 1.5 when there is no point.
struct VPrimeSpan {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] std::pair<double, double> padded(double pad) const {
    return lo > hi ? std::pair(0.3 - pad, 1.5 + pad) : std::pair(lo - pad, hi + pad);
  }
};

struct StateStyle {
  const char* state;
  int point_type;
  const char* colour;
  double size;
};
// The paper's three states and ours; HOM green, ASY black, OSC red, d-OSC purple, SLOW orange,
// undecided grey.
constexpr StateStyle kStates[] = {{"ASY", 5, "black", 1.8},         {"HOM", 7, "forest-green", 1.9},
                                  {"OSC", 9, "red", 2.3},           {"d-OSC", 11, "dark-violet", 2.3},
                                  {"SLOW", 13, "dark-orange", 2.1}, {"undecided", 6, "gray50", 1.8}};
// Linear stability of the homogeneous state, drawn as large pale squares behind the states.
constexpr StateStyle kStability[] = {{"clustering", 5, "#d9d9d9", 3.6}, {"oscillation", 5, "#ffd8a8", 3.6}};

std::string layer_plots(const std::string& data, const std::string& model, const std::vector<StatePoint>& pts,
                        const StateStyle* styles, std::size_t n, const std::string& title_prefix) {
  std::string plots;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& st = styles[i];
    if (std::none_of(pts.begin(), pts.end(), [&](const StatePoint& p) { return p.state == st.state; })) continue;
    plots += fmt::format(
        "{}'{}' skip 1 using (strcol(1) eq '{}' && strcol(4) eq '{}' ? $2 : NaN):3 with points pt {} ps {} "
        "lc rgb '{}' title '{}{}'",
        plots.empty() ? "" : ", \\\n     ", data, model, st.state, st.point_type, st.size, st.colour, title_prefix,
        st.state);
  }
  return plots;
}

// Replicas as pies (paper Fig. 1(d) as a measurement): one wedge per state with runs, from the top
// clockwise; a black rim where the majority is significant. Radius in v' units, a fraction of the
// grid's smallest v' step.
std::string pie_plots(const fs::path& report_dir, const std::string& stem, const std::vector<StatePoint>& pts) {
  std::vector<double> v;
  v.reserve(pts.size());
  for (const auto& p : pts) v.push_back(p.v_prime);
  std::sort(v.begin(), v.end());
  double step = 0.05;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] - v[i - 1] > 1e-9) step = std::min(step, v[i] - v[i - 1]);
  const double radius = 0.42 * step;
  const std::string data = stem + "_md_pies.csv";
  std::string csv = "v_prime,phi_h,radius,angle_from,angle_to,state,significant\n";
  for (const auto& p : pts) {
    double a = 90;
    for (const auto& [state, runs] : p.shares) {
      const bool whole = runs == p.replicas;  // 0 .. 360: gnuplot takes the angles mod 360
      const double b = whole ? 0.0 : a - 360.0 * runs / p.replicas;
      csv += fmt::format("{},{},{},{},{},{},{}\n", p.v_prime, p.phi_h, radius, b, whole ? 360.0 : a, state,
                         p.significant ? 1 : 0);
      a = b;
    }
  }
  write_file_atomic(report_dir / kFigureDir / data, csv);
  std::string plots;
  for (const auto& st : kStates) {
    const bool present = std::any_of(pts.begin(), pts.end(), [&](const StatePoint& p) {
      return std::any_of(p.shares.begin(), p.shares.end(), [&](const auto& sh) { return sh.first == st.state; });
    });
    if (!present) continue;
    plots += fmt::format(
        "{}'{}' skip 1 using (strcol(6) eq '{}' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' "
        "lc rgb '{}' title '{}'",
        plots.empty() ? "" : ", \\\n     ", data, st.state, st.colour, st.state);
  }
  if (std::any_of(pts.begin(), pts.end(), [](const StatePoint& p) { return p.significant; })) {
    plots += fmt::format(
        ", \\\n     '{}' skip 1 using ($7 == 1 ? $1 : NaN):2:3 with circles fs empty border lw 2 lc rgb 'black' "
        "title 'significant majority'",
        data);
  }
  return plots;
}

}  // namespace

std::string gnuplot_quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

void draw_gnuplot(const fs::path& report_dir, const std::string& stem, const std::string& header_comment,
                  const std::string& body, int width, int height) {
  const fs::path dir = report_dir / kFigureDir;
  fs::create_directories(dir);
  std::string script = header_comment;
  script += fmt::format("set terminal pngcairo size {},{} font 'Sans,11'\nset output '{}.png'\n", width, height, stem);
  script += body + "\nunset output\n";
  script += fmt::format("set terminal svg size {},{} font 'Sans,11' background rgb 'white'\nset output '{}.svg'\n",
                        width, height, stem);
  script += body + "\n";
  write_file_atomic(dir / (stem + ".gp"), script);
  run_gnuplot(dir / (stem + ".gp"));
}

FigureFiles counts_figure(const fs::path& report_dir, const fs::path& counts_csv, const std::string& stem,
                          const std::string& title, int K) {
  const fs::path dir = report_dir / kFigureDir;
  fs::create_directories(dir);
  fs::copy_file(counts_csv, dir / (stem + ".csv"), fs::copy_options::overwrite_existing);
  plot_counts_file(dir, stem + ".csv", stem, title, K);
  return files_of(stem);
}

FigureFiles phase_diagrams_figure(const fs::path& report_dir, const std::string& stem,
                                  const std::vector<StatePoint>& md, const std::vector<StatePoint>& flux,
                                  const std::vector<StatePoint>& stability, const std::string& md_title,
                                  const std::string& flux_title) {
  const std::string data = stem + ".csv";
  std::string csv = "model,v_prime,phi_h,state\n";
  VPrimeSpan span;
  for (const auto* set : {&md, &flux, &stability}) {
    const char* model = set == &md ? "md" : set == &flux ? "flux" : "stability";
    for (const auto& p : *set) {
      csv += fmt::format("{},{},{},{}\n", model, p.v_prime, p.phi_h, p.state);
      span.add(p.v_prime);
    }
  }
  const auto [x_lo, x_hi] = span.padded(0.05);
  fs::create_directories(report_dir / kFigureDir);
  write_file_atomic(report_dir / kFigureDir / data, csv);
  const std::string axes = fmt::format(
      "set datafile separator ','\nset grid\nset xrange [{}:{}]\nset yrange [0.03:0.67]\n"
      "set xlabel \"driving velocity v'\"\nset ylabel 'heavy fraction {{/Symbol F}}_h'\n"
      "set key outside below center horizontal maxrows 2 samplen 1 spacing 1.2 width 1\nset bmargin 9\n",
      x_lo, x_hi);
  std::string body = axes + "set multiplot layout 1,2\n";
  body += fmt::format("set title {} noenhanced\n", gnuplot_quoted(md_title));
  const bool pies = std::any_of(md.begin(), md.end(), [](const StatePoint& p) { return p.replicas > 1; });
  const std::string md_plots =
      pies ? pie_plots(report_dir, stem, md) : layer_plots(data, "md", md, kStates, std::size(kStates), "");
  body += md_plots.empty()
              ? "set label 1 'no MD point complete yet' at graph 0.3, 0.5\nplot NaN notitle\nunset label 1\n"
              : "plot " + md_plots + "\n";
  body += fmt::format("set title {} noenhanced\n", gnuplot_quoted(flux_title));
  std::string flux_plots = layer_plots(data, "stability", stability, kStability, std::size(kStability), "unstable: ");
  const std::string states = layer_plots(data, "flux", flux, kStates, std::size(kStates), "");
  if (!states.empty()) flux_plots += (flux_plots.empty() ? "" : ", \\\n     ") + states;
  body += flux_plots.empty() ? "plot NaN notitle\n" : "plot " + flux_plots + "\n";
  body += "unset multiplot\n";
  draw_gnuplot(report_dir, stem,
               "# Fig. 1(d): MD phase diagram (left) and the deterministic flux model's (right), same axes.\n"
               "# Data: " +
                   data + " (model, v', phi_h, state).\n",
               body, 1400, 660);  // the bottom margin holds up to four rows of the flux panel's key
  auto files = files_of(stem);
  if (pies) files.more.push_back(rel(stem + "_md_pies.csv"));
  return files;
}

FigureFiles lifetime_figure(const fs::path& report_dir, const std::string& stem,
                            const std::vector<LifetimePoint>& points, const std::string& title) {
  const std::string data = stem + ".csv";
  std::string csv =
      "v_prime,phi_h,lifetime,lifetime_lo,lifetime_hi,complete,censored,run_length,beyond_run,shown,bound\n";
  const auto num = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string("NaN"); };
  bool any_life = false, any_beyond = false, any_bound = false, any_none = false;
  VPrimeSpan span;
  for (const auto& p : points) {
    const auto& e = p.ensemble;
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", p.v_prime, p.phi_h, num(e.lifetime.mean),
                       num(e.lifetime.ci.lo), num(e.lifetime.ci.hi), e.lifetime.completed, e.lifetime.censored,
                       e.run_length, e.lifetime_beyond_run ? 1 : 0, num(analysis::shown_lifetime(e)),
                       e.lifetime_is_bound ? 1 : 0);
    any_life = any_life || std::isfinite(analysis::shown_lifetime(e));
    any_beyond = any_beyond || e.lifetime_beyond_run;
    any_bound = any_bound || analysis::lifetime_bound_within_run(e);
    any_none = any_none || e.lifetime.completed + e.lifetime.censored == 0;
    span.add(p.v_prime);
  }
  const auto [x_lo, x_hi] = span.padded(0.05);
  fs::create_directories(report_dir / kFigureDir);
  write_file_atomic(report_dir / kFigureDir / data, csv);
  std::string body = fmt::format(
      "set datafile separator ','\nset grid\nset xrange [{}:{}]\nset yrange [0.03:0.67]\n"
      "set xlabel \"driving velocity v'\"\nset ylabel 'heavy fraction {{/Symbol F}}_h'\n"
      "set title {} noenhanced\nset key outside below center horizontal\nset bmargin 7\nset logscale cb\n"
      "set format cb '%g'\n"
      "set cblabel 'mean cluster lifetime (units of sqrt(r/g))' noenhanced\n"
      "set palette defined (0 '#fde725', 1 '#21918c', 2 '#440154')\n",
      x_lo, x_hi, gnuplot_quoted(title));
  std::string plots;
  const auto add = [&](const std::string& p) { plots += (plots.empty() ? "plot " : ", \\\n     ") + p; };
  // Colour: the estimate, or its lower bound where no cluster ended. A triangle where that bound
  // exceeds the run, a circle where it does not (a late cluster cut by the run's end).
  if (any_life) {
    add(fmt::format("'{}' skip 1 using ($10 == $10 ? $1 : NaN):2:10 with points pt 5 ps 3 lc palette title 'lifetime'",
                    data));
  }
  if (any_beyond) {
    add(
        fmt::format("'{}' skip 1 using ($9 == 1 ? $1 : NaN):2 with points pt 8 ps 2.5 lw 2 lc rgb 'black' "
                    "title 'exceeds the run: no change seen'",
                    data));
  }
  if (any_bound) {
    add(
        fmt::format("'{}' skip 1 using ($11 == 1 && $9 == 0 ? $1 : NaN):2 with points pt 6 ps 2.5 lw 2 lc rgb "
                    "'black' title 'no cluster ended: colour is a lower bound'",
                    data));
  }
  if (any_none) {
    add(
        fmt::format("'{}' skip 1 using ($6 + $7 == 0 ? $1 : NaN):2 with points pt 2 ps 2 lw 2 lc rgb 'gray50' "
                    "title 'no cluster'",
                    data));
  }
  body += plots.empty() ? "set label 1 'no MD point complete yet' at graph 0.3, 0.5\nplot NaN notitle\n" : plots + "\n";
  draw_gnuplot(report_dir, stem,
               "# Fig. 1(d), second panel: the mean cluster lifetime of the MD (censored exponential estimate over\n"
               "# all replicas' cluster episodes, docs/MODEL.md 6.4).\n# Data: " +
                   data + ".\n",
               body, 900, 640);
  return files_of(stem);
}

std::string lifetime_text(const analysis::EnsemblePoint& e) {
  const auto& l = e.lifetime;
  if (l.completed + l.censored == 0) return "no cluster";
  if (l.completed == 0) {
    return fmt::format("> {:.3g} (no cluster ended; {} censored){}", l.ci.lo, l.censored,
                       e.lifetime_beyond_run ? ": beyond the run" : "");
  }
  return fmt::format("{:.3g} [{:.3g}, {:.3g}] ({} ended, {} censored){}", l.mean, l.ci.lo, l.ci.hi, l.completed,
                     l.censored, e.lifetime_beyond_run ? ": beyond the run" : "");
}

FigureFiles dwell_figure(const fs::path& report_dir, const std::string& stem, const std::vector<DwellSeries>& series) {
  const std::string data = stem + ".csv";
  std::string csv = "source,dwell,dwell_over_mean,ecdf\n";
  std::string plots;
  static const char* colours[] = {"red", "blue", "black", "dark-green"};
  int k = 0;
  for (const auto& s : series) {
    if (s.dwell.empty()) continue;
    std::string label = s.label;  // a CSV field
    std::replace(label.begin(), label.end(), ',', ';');
    auto d = s.dwell;
    std::sort(d.begin(), d.end());
    const double mean = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
    for (std::size_t i = 0; i < d.size(); ++i)
      csv += fmt::format("{},{},{},{}\n", label, d[i], d[i] / mean, double(i + 1) / static_cast<double>(d.size()));
    plots += fmt::format(
        "{}'{}' skip 1 using (strcol(1) eq {} ? $3 : NaN):4 with steps lw 2 lc rgb '{}' title {} noenhanced",
        plots.empty() ? "" : ", \\\n     ", data, gnuplot_quoted(label), colours[k % 4],
        gnuplot_quoted(fmt::format("{} ({} dwells, mean {:.0f})", label, d.size(), mean)));
    ++k;
  }
  fs::create_directories(report_dir / kFigureDir);
  write_file_atomic(report_dir / kFigureDir / data, csv);
  std::string body =
      "set datafile separator ','\nset grid\nset key right bottom\nset xrange [0:4]\nset yrange [0:1.05]\n"
      "set xlabel 'dwell time / mean dwell time'\nset ylabel 'fraction of dwells shorter'\n"
      "set samples 400\nplot ";
  body += plots.empty()
              ? "1 - exp(-x) lw 1.5 dt 2 lc rgb 'gray40' title 'memoryless: 1 - exp(-x)'\n"
              : plots + ", \\\n     1 - exp(-x) lw 1.5 dt 2 lc rgb 'gray40' title 'memoryless: 1 - exp(-x)'\n";
  draw_gnuplot(report_dir, stem,
               "# Dwell-time distributions (empirical CDF of dwell / mean dwell) of the MD and the flux model.\n"
               "# Data: " +
                   data + ".\n",
               body, 900, 560);
  return files_of(stem);
}

}  // namespace granclock::report
