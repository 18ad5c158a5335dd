#include "report/MeasuredFluxSection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <thread>
#include <tuple>
#include <utility>

#include "analysis/Clustering.hpp"
#include "core/ConfigKeys.hpp"
#include "flux/FluxLaws.hpp"
#include "flux/FluxRun.hpp"
#include "flux/Stability.hpp"
#include "io/ConfigFile.hpp"
#include "io/Summary.hpp"
#include "report/Figures.hpp"

namespace granclock::report {

namespace fs = std::filesystem;

namespace {

StatePoint point(double v_prime, double phi_h, std::string state) {
  StatePoint p;
  p.v_prime = v_prime;
  p.phi_h = phi_h;
  p.state = std::move(state);
  return p;
}

// Two points of a phase diagram (any of StatePoint, LifetimePoint) at the same (v', phi_h).
template <class A, class B>
bool same_point(const A& a, const B& b) {
  return std::abs(a.v_prime - b.v_prime) < 1e-9 && std::abs(a.phi_h - b.phi_h) < 1e-9;
}

bool decided(const std::string& s) {
  return s != "undecided" && s != "pending" && !s.empty();
}

bool oscillating(const std::string& s) {
  return s == "OSC" || s == "d-OSC";
}

analysis::ClusteringSummary analyse_model(const Config& c) {
  const auto run = flux::run_flux_model(c);
  return analysis::analyse_clustering(run.counts, clustering_params(c));
}

std::string state_of_model(const Config& c) {
  return analysis::to_string(analyse_model(c).state);
}

// The seeds of the noisy model at one point: the majority of their states (ties: the first state
// reached by the seeds in order), and their ensemble with the pooled cluster lifetime, as the MD's.
struct NoisyPoint {
  StatePoint majority;
  LifetimePoint lifetime;
};

NoisyPoint noisy_point(const Config& c, int seeds, double K) {
  std::map<std::string, int> votes;
  std::vector<std::string> order;
  std::vector<analysis::ReplicaResult> replicas;
  for (int s = 1; s <= seeds; ++s) {
    Config n = c;
    n.flux.noise_K = K;
    n.run.seed = static_cast<std::uint64_t>(s);
    replicas.push_back(analysis::replica_result(analyse_model(n)));
    const std::string& st = replicas.back().state;
    if (votes[st]++ == 0) order.push_back(st);
  }
  StatePoint p = point(c.drive.v_prime, c.gas.phi_h, order.front());
  for (const auto& s : order)
    if (votes[s] > votes[p.state]) p.state = s;
  p.replicas = seeds;
  p.votes = votes[p.state];
  for (const auto& s : order) p.shares.emplace_back(s, votes[s]);
  return {p, {c.drive.v_prime, c.gas.phi_h, analysis::summarise_ensemble(replicas)}};
}

// Runs job(i) for i in [0, n) on `workers` threads.
template <class Job>
void parallel_for(std::size_t n, unsigned workers, const Job& job) {
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < n;) job(i);
  };
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < std::max(1U, workers); ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
}

FigureFiles figure_files(const std::string& stem) {
  const std::string d = std::string(kFigureDir) + "/";
  return {d + stem + ".png", {d + stem + ".svg", d + stem + ".csv", d + stem + ".gp"}};
}

// The measured rate per sphere against the light count, at a few heavy counts, with the fit: the
// surfaces the law is made of. Error bars: Poisson (68 %), points without a crossing at the bottom.
FigureFiles surface_figure(const fs::path& dir, const MeasuredFluxData& m) {
  const std::string stem = "measured_flux_surfaces";
  const MeasuredFluxFit* fit = nullptr;
  for (const auto& f : m.fits)
    if (std::abs(f.v_prime - m.figure_v_prime) < 1e-9) fit = &f;
  std::string csv = "kind,species,n_heavy,n_light,rate,lo,hi\n";
  // Heavy counts of the curves: the heavy panel's smallest is 5 (a rate per heavy sphere needs one).
  const std::array<std::vector<int>, 2> heavy_of{std::vector<int>{0, 40, 200, 640}, std::vector<int>{5, 40, 200, 640}};
  for (int s = 0; s < 2; ++s) {
    const auto& heavy = heavy_of[static_cast<std::size_t>(s)];
    for (const auto& r : m.figure_rows) {
      if (r.count(s) == 0 || std::find(heavy.begin(), heavy.end(), r.n_heavy) == heavy.end()) continue;
      const double exposure = 2.0 * r.t_measured * r.count(s), n = static_cast<double>(r.crossings[s]);
      const double rate = n / exposure, lo = std::max(n - std::sqrt(n), 0.0) / exposure;
      const double hi = (n + std::max(std::sqrt(n), 1.0)) / exposure;
      csv +=
          fmt::format("probe,{},{},{},{},{},{}\n", s, r.n_heavy, r.n_light, n > 0 ? rate : 1e-7, n > 0 ? lo : 1e-7, hi);
    }
    if (fit == nullptr) continue;
    for (int h : heavy) {
      for (int k = 0; k <= 60; ++k) {
        const double l = 1600.0 * k / 60.0;
        if (l + h > 1600 || (s == 0 && l < 1)) continue;
        csv += fmt::format("fit,{},{},{},{},NaN,NaN\n", s, h, l, std::exp(fit->fit[s].log_rate(l, h)));
      }
    }
  }
  fs::create_directories(dir / kFigureDir);
  write_file_atomic(dir / kFigureDir / (stem + ".csv"), csv);
  const char* colours[] = {"black", "red", "blue", "dark-green"};
  auto panel = [&](int s) {
    const auto& heavy = heavy_of[static_cast<std::size_t>(s)];
    std::string p;
    for (std::size_t k = 0; k < heavy.size(); ++k) {
      const std::string sel = fmt::format("(strcol(1) eq '{{}}' && $2 == {} && $3 == {} ? ${{}} : NaN)", s, heavy[k]);
      auto col = [&](const char* kind, int c) { return fmt::format(fmt::runtime(sel), kind, c); };
      p += fmt::format(
          "{}'{}.csv' skip 1 using {}:{}:{}:{} with yerrorbars pt 7 ps 0.7 lc rgb '{}' title 'N_h = {}', "
          "'' skip 1 using {}:{} with lines lw 2 lc rgb '{}' notitle",
          p.empty() ? "" : ", \\\n     ", stem, col("probe", 4), col("probe", 5), col("probe", 6), col("probe", 7),
          colours[k], heavy[k], col("fit", 4), col("fit", 5), colours[k]);
    }
    return p;
  };
  const std::string body = fmt::format(
      "set datafile separator ','\nset multiplot layout 1,2\nset grid\nset logscale y\nset format y '10^{{%L}}'\n"
      "set key bottom left\nset xlabel 'light spheres N_l in the compartment'\n"
      "set ylabel 'crossings per sphere per unit time, one window'\nset yrange [1e-7:*]\n"
      "set title \"light spheres, v' = {:g}\"\nplot {}\nset title \"heavy spheres, v' = {:g}\"\nplot {}\n"
      "unset multiplot\n",
      m.figure_v_prime, panel(0), m.figure_v_prime, panel(1));
  draw_gnuplot(dir, stem,
               "# The MD's window fluxes per sphere at fixed content, and the fit. Data: " + stem + ".csv.\n", body,
               1100, 480);
  return figure_files(stem);
}

// The cluster lifetime against v', one panel per phi_h: the MD's replicas pooled (black) and the
// noisy measured model's seeds pooled (red, drawn a little to the right), 95 % intervals; a
// triangle where no cluster ended (the lower bound); the run length dotted.
FigureFiles lifetime_driving_figure(const fs::path& dir, const std::vector<LifetimePoint>& md,
                                    const std::vector<LifetimePoint>& model, double run_length) {
  const std::string stem = "lifetime_against_driving";
  struct Row {
    int source;
    double v, phi, shown, lo, hi;
    int bound_only;
  };
  std::vector<Row> rows;
  for (int source = 0; source < 2; ++source) {
    for (const auto& p : source == 0 ? md : model) {
      const auto& l = p.ensemble.lifetime;
      const double shown = analysis::shown_lifetime(p.ensemble);
      if (!std::isfinite(shown)) continue;
      const bool bound = l.completed == 0;
      rows.push_back(
          {source, p.v_prime, p.phi_h, shown, bound ? shown : l.ci.lo, bound ? shown : l.ci.hi, bound ? 1 : 0});
    }
  }
  std::sort(rows.begin(), rows.end(),
            [](const Row& a, const Row& b) { return std::tie(a.source, a.phi, a.v) < std::tie(b.source, b.phi, b.v); });
  std::string csv = "source,v_prime,phi_h,lifetime,lo,hi,lower_bound_only\n";
  std::vector<double> phis;
  double vmin = 1e9, vmax = -1e9, ymin = run_length, ymax = run_length;
  for (const auto& r : rows) {
    ymin = std::min(ymin, r.lo);
    ymax = std::max(ymax, r.hi);
    csv += fmt::format("{},{},{},{},{},{},{}\n", r.source, r.v, r.phi, r.shown, r.lo, r.hi, r.bound_only);
    if (std::none_of(phis.begin(), phis.end(), [&](double x) { return std::abs(x - r.phi) < 1e-9; }))
      phis.push_back(r.phi);
    vmin = std::min(vmin, r.v);
    vmax = std::max(vmax, r.v);
  }
  std::sort(phis.begin(), phis.end());
  fs::create_directories(dir / kFigureDir);
  write_file_atomic(dir / kFigureDir / (stem + ".csv"), csv);
  const std::size_t cols = std::min<std::size_t>(3, std::max<std::size_t>(phis.size(), 1));
  const std::size_t lines = std::max<std::size_t>((phis.size() + cols - 1) / cols, 1);
  std::string body = fmt::format(
      "set datafile separator ','\nset grid\nset logscale y\nset format y '10^{{%L}}'\nset xrange [{}:{}]\n"
      "set yrange [{}:{}]\n"
      "set xlabel \"driving velocity v'\"\nset ylabel 'mean cluster lifetime (units of sqrt(r/g))' noenhanced\n"
      "set arrow 1 from graph 0, first {} to graph 1, first {} nohead dt 3 lw 2 lc rgb 'gray40'\n"
      "set multiplot layout {},{}\n",
      vmin - 0.03, vmax + 0.03, std::max(ymin, 1e-3) / 2, std::max(ymax, 1e-3) * 2, run_length, run_length, lines,
      cols);
  struct Layer {
    int source, bound;
    double dx;
    const char* style;
    const char* title;
  };
  const Layer layers[] = {
      {0, 0, 0.0, "with yerrorbars pt 7 ps 1 lw 1.5 lc rgb 'black'", "MD (replicas pooled)"},
      {0, 1, 0.0, "with points pt 9 ps 1.6 lc rgb 'black'", "MD: lower bound"},
      {1, 0, 0.008, "with yerrorbars pt 6 ps 1 lw 1.5 lc rgb 'red'", "measured model (seeds pooled)"},
      {1, 1, 0.008, "with points pt 8 ps 1.6 lc rgb 'red'", "model: lower bound"}};
  for (std::size_t k = 0; k < phis.size(); ++k) {
    const double phi = phis[k];
    body += fmt::format("set title 'φ_h = {:g}' noenhanced\n{}\n", phi, k == 0 ? "set key top right" : "unset key");
    std::string plots;
    for (const auto& L : layers) {
      const bool any = std::any_of(rows.begin(), rows.end(), [&](const Row& r) {
        return r.source == L.source && r.bound_only == L.bound && std::abs(r.phi - phi) < 1e-9;
      });
      if (!any) continue;
      const std::string sel =
          fmt::format("(($1 == {} && $7 == {} && abs($3 - {}) < 1e-9) ? $2 + {} : NaN)", L.source, L.bound, phi, L.dx);
      plots += fmt::format("{}'{}.csv' skip 1 using {}:4{} {} title '{}'", plots.empty() ? "plot " : ", \\\n     ",
                           stem, sel, L.bound == 0 ? ":5:6" : "", L.style, L.title);
    }
    body += plots + "\n";
  }
  if (phis.empty()) body += "set label 1 'no lifetime to show' at graph 0.3, 0.5\nplot NaN notitle\n";
  body += "unset multiplot\n";
  draw_gnuplot(dir, stem,
               "# Cluster lifetime against driving: the MD's replicas (source 0) and the noisy measured flux model's\n"
               "# seeds (source 1), each pooled (censored exponential estimate, 95 %). Data: " +
                   stem + ".csv.\n",
               body, 1300, 420 * static_cast<int>(lines) + 60);
  return figure_files(stem);
}

// The cluster lifetime against driving: van der Meer et al. computed its shape in a flux model;
// here the model is the measured one, with noise, run as long as the MD at the MD's points.
void lifetime_comparison(Document& doc, const fs::path& dir, const MeasuredFluxData& m,
                         const std::vector<LifetimePoint>& md) {
  std::vector<LifetimePoint> md_here;  // the MD points the measured model ran at
  double run_length = 0;
  for (const auto& p : md) {
    if (std::none_of(m.md.begin(), m.md.end(), [&](const StatePoint& q) { return same_point(p, q); })) continue;
    md_here.push_back(p);
    run_length = std::max(run_length, p.ensemble.run_length);
  }
  const LifetimeAgreement a = compare_lifetimes(md_here, m.noisy_lifetimes);
  doc.heading(3, "Cluster lifetime against driving", "lifetime-driving");
  doc.paragraph(fmt::format(
      "van der Meer, van der Weele and Lohse (Phys. Rev. Lett. 88, 174302, 2002) computed in a flux model how "
      "long a cluster lives as a function of the driving. Here the same question is put to the MD and to the flux "
      "model with the MD's measured fluxes and noise K = {:g}: at each MD point, the mean cluster lifetime over all "
      "runs' cluster episodes (the censored exponential estimate with its 95 % interval, docs/MODEL.md §6.4), from "
      "the MD's replicas and from the model's {} seeds, each run to t = {:g}. Nothing of the model is fitted to "
      "these lifetimes. Points without a cluster (HOM) are not drawn.",
      m.noise_K, m.noisy_seeds, m.t_end));
  doc.figure(lifetime_driving_figure(dir, md_here, m.noisy_lifetimes, run_length),
             fmt::format("Mean cluster lifetime against v', one panel per φ_h: the MD (black, replicas pooled) and "
                         "the noisy measured model (red, seeds pooled, drawn 0.008 to the right); bars: 95 %; "
                         "triangles: lower bounds where no cluster ended; dotted: the analysed run length, {:g}.",
                         run_length));
  doc.paragraph(fmt::format(
      "Point by point over {} points: the two 95 % intervals overlap (or neither has a cluster) at {}; the MD's "
      "clusters live longer than the model's at {}, shorter at {}; one of the two has clusters and the other none "
      "at {}.",
      a.compared, a.overlap, a.md_longer, a.md_shorter, a.one_cluster));
  if (!a.apart.empty()) {
    std::string list;
    for (const auto& x : a.apart) list += (list.empty() ? "" : "; ") + x;
    doc.paragraph("Where they differ: " + list + ".");
  }
}

}  // namespace

ModelScore score_against_md(const std::string& model, const std::vector<StatePoint>& md,
                            const std::vector<StatePoint>& model_points) {
  ModelScore s;
  s.model = model;
  for (const auto& p : md) {
    if (!decided(p.state)) continue;
    ++s.decided;
    const bool osc = oscillating(p.state);
    s.osc_decided += osc ? 1 : 0;
    const auto it =
        std::find_if(model_points.begin(), model_points.end(), [&](const StatePoint& q) { return same_point(p, q); });
    const std::string theirs = it == model_points.end() ? std::string("none") : it->state;
    if (theirs == p.state) {
      ++s.agree;
      s.osc_agree += osc ? 1 : 0;
    } else {
      s.misses.push_back(fmt::format("v' = {:g}, φ_h = {:g}: MD {}, model {}", p.v_prime, p.phi_h, p.state, theirs));
    }
  }
  return s;
}

LifetimeAgreement compare_lifetimes(const std::vector<LifetimePoint>& md, const std::vector<LifetimePoint>& model) {
  LifetimeAgreement a;
  for (const auto& p : md) {
    const auto it = std::find_if(model.begin(), model.end(), [&](const LifetimePoint& q) { return same_point(p, q); });
    if (p.ensemble.replicas == 0 || it == model.end() || it->ensemble.replicas == 0) continue;
    ++a.compared;
    const auto& x = p.ensemble.lifetime;
    const auto& y = it->ensemble.lifetime;
    const bool x_cluster = x.completed + x.censored > 0, y_cluster = y.completed + y.censored > 0;
    if (!x_cluster && !y_cluster) {
      ++a.overlap;
      continue;
    }
    if (x_cluster != y_cluster) {
      ++a.one_cluster;
    } else if (x.ci.lo > y.ci.hi) {
      ++a.md_longer;
    } else if (x.ci.hi < y.ci.lo) {
      ++a.md_shorter;
    } else {
      ++a.overlap;
      continue;
    }
    a.apart.push_back(fmt::format("v' = {:g}, φ_h = {:g}: MD {}, model {}", p.v_prime, p.phi_h,
                                  lifetime_text(p.ensemble), lifetime_text(it->ensemble)));
  }
  return a;
}

MeasuredFluxData gather_measured_flux(const Config& base, const std::vector<StatePoint>& md_points, double t_end,
                                      double t_skip, double dt_sample, int seeds, double v_step, unsigned workers,
                                      const std::function<void(std::size_t, std::size_t)>& progress) {
  MeasuredFluxData m;
  m.t_end = t_end;
  m.t_skip = t_skip;
  m.noisy_seeds = seeds;
  Config c = base;
  c.flux.law = FluxLawKind::Measured;
  c.run.t_end = t_end;
  c.run.t_skip = t_skip;
  c.run.dt_sample = dt_sample;
  const flux::FluxSurfaceTable* table = nullptr;
  try {
    table = &flux::flux_surface_for(c);
    (void)flux::MeasuredFluxLaw(c);  // refuses a cell the table does not cover
  } catch (const ConfigError& e) {
    m.unavailable = e.what();
    return m;
  }
  m.table_source = c.flux.surface_file.empty() ? "the built-in table, data/flux_surface.csv" : c.flux.surface_file;
  m.probes = table->rows.size();
  m.probe_t_measure = table->rows.empty() ? 0 : table->rows.front().t_measured;
  const std::vector<double> vs = table->v_primes();
  for (double v : vs) {
    std::vector<flux::FluxSurfaceRow> rows;
    for (const auto& r : table->rows)
      if (std::abs(r.v_prime - v) < 1e-9) rows.push_back(r);
    m.fits.push_back({v,
                      {flux::fit_log_rate(rows, 0, flux::MeasuredFluxLaw::kDegree),
                       flux::fit_log_rate(rows, 1, flux::MeasuredFluxLaw::kDegree)}});
  }
  // The surface figure at the measured v' nearest the paper's oscillating point, 0.65.
  m.figure_v_prime = *std::min_element(vs.begin(), vs.end(),
                                       [](double a, double b) { return std::abs(a - 0.65) < std::abs(b - 0.65); });
  for (const auto& r : table->rows)
    if (std::abs(r.v_prime - m.figure_v_prime) < 1e-9) m.figure_rows.push_back(r);

  // The MD points the table covers (v' within its range).
  for (const auto& p : md_points)
    if (p.v_prime >= vs.front() - 1e-9 && p.v_prime <= vs.back() + 1e-9) m.md.push_back(p);
  // The phase-diagram figure: v' over the table's range, the MD's phi_h.
  std::vector<double> phis;
  for (const auto& p : m.md) {
    if (std::find_if(phis.begin(), phis.end(), [&](double x) { return std::abs(x - p.phi_h) < 1e-9; }) == phis.end())
      phis.push_back(p.phi_h);
  }
  std::sort(phis.begin(), phis.end());
  m.scan_v_step = v_step;
  for (double phi : phis) {
    for (int k = 0; vs.front() + k * v_step <= vs.back() + 1e-9; ++k)
      m.scan.push_back(point(vs.front() + k * v_step, phi, ""));
  }
  m.scan_stability = m.scan;
  std::atomic<std::size_t> done{0};
  const std::size_t total = m.md.size() + m.scan.size();
  const auto tick = [&] {
    const std::size_t d = ++done;
    if (progress) progress(d, total);
  };
  m.measured.resize(m.md.size());
  m.measured_noisy.resize(m.md.size());
  m.noisy_lifetimes.resize(m.md.size());
  m.paper.resize(m.md.size());
  parallel_for(m.md.size(), workers, [&](std::size_t i) {
    Config at = c;
    at.drive.v_prime = m.md[i].v_prime;
    at.gas.phi_h = m.md[i].phi_h;
    m.measured[i] = point(at.drive.v_prime, at.gas.phi_h, state_of_model(at));
    auto noisy = noisy_point(at, seeds, m.noise_K);
    m.measured_noisy[i] = std::move(noisy.majority);
    m.noisy_lifetimes[i] = std::move(noisy.lifetime);
    Config paper = at;
    paper.flux.law = FluxLawKind::Paper;
    m.paper[i] = point(at.drive.v_prime, at.gas.phi_h, state_of_model(paper));
    tick();
  });

  parallel_for(m.scan.size(), workers, [&](std::size_t i) {
    Config at = c;
    at.drive.v_prime = m.scan[i].v_prime;
    at.gas.phi_h = m.scan[i].phi_h;
    m.scan[i].state = state_of_model(at);
    m.scan_stability[i].state = flux::homogeneous_stability(at).prediction;
    tick();
  });
  m.computed = true;
  return m;
}

void measured_flux_section(Document& doc, const fs::path& dir, const MeasuredFluxData& m,
                           const std::vector<LifetimePoint>& md_lifetimes) {
  doc.heading(2, "A flux model measured in the MD", "measured-flux");
  if (!m.computed) {
    doc.paragraph("Not computed: " + m.unavailable);
    return;
  }
  doc.paragraph(fmt::format(
      "The paper's flux law derives each species' window flux from one temperature (Eq. 2, 3). Here the fluxes "
      "are the MD's own: F_l(N_l, N_h) and F_h(N_l, N_h) counted in a compartment of fixed content whose window "
      "opens onto itself (a ring of one compartment: a sphere that leaves comes back in through the other side), "
      "{} probes of t = {:g} each over {} values of v' ({}). At each v' and for each species, ln(crossings per "
      "sphere) is a polynomial of degree {} in sqrt((N_l + 5)/1000) and sqrt((N_h + 5)/1000), fitted once by "
      "Poisson maximum likelihood to the counts, and linear in v' between the measured values. Nothing is fitted to "
      "the phase diagram. The model is then "
      "Eq. (1) with these fluxes, from the MD's start (all spheres in compartment 1).",
      m.probes, m.probe_t_measure, m.fits.size(), m.table_source, flux::MeasuredFluxLaw::kDegree));
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : m.fits) {
    rows.push_back({fmt::format("{:g}", f.v_prime), fmt::format("{}", f.fit[0].crossings),
                    fmt::format("{:.2f}", f.fit[0].deviance / std::max(f.fit[0].dof, 1)),
                    fmt::format("{}", f.fit[1].crossings),
                    fmt::format("{:.2f}", f.fit[1].deviance / std::max(f.fit[1].dof, 1))});
  }
  doc.table({"v'", "light crossings", "light deviance / dof", "heavy crossings", "heavy deviance / dof"}, rows);
  doc.paragraph(
      "Deviance / dof near 1: the polynomial describes the counts within their Poisson noise; above 1: "
      "the counts scatter more (a sphere keeps its energy over several crossings, so crossings come in "
      "bursts, 1-2 times Poisson's variance) or the surface has more structure than the polynomial.");
  doc.figure(surface_figure(dir, m),
             fmt::format("The MD's window fluxes per sphere at fixed content, v' = {:g}: probes (points, Poisson "
                         "68 % bars; a probe without a crossing at the bottom) and the fitted surface (lines).",
                         m.figure_v_prime));

  const ModelScore measured = score_against_md("measured fluxes, deterministic", m.md, m.measured);
  const ModelScore noisy =
      score_against_md(fmt::format("measured fluxes, noise K = {:g} ({} seeds, majority)", m.noise_K, m.noisy_seeds),
                       m.md, m.measured_noisy);
  const ModelScore paper = score_against_md("the paper's law (Eq. 2, 3), deterministic", m.md, m.paper);
  doc.figure(phase_diagrams_figure(dir, "measured_flux_phase_diagram", m.md, m.scan, m.scan_stability,
                                   "MD (majority of its replicas)",
                                   fmt::format("flux model with the measured fluxes, v' step {:g}", m.scan_v_step)),
             fmt::format("The MD (left) and the flux model with the MD's measured fluxes (right, deterministic, "
                         "each point run to t = {:g} with the MD's t_skip = {:g}); pale squares: where its "
                         "homogeneous state is linearly unstable.",
                         m.t_end, m.t_skip));
  std::vector<std::vector<std::string>> score_rows;
  for (const auto* s : {&measured, &noisy, &paper}) {
    score_rows.push_back(
        {s->model, fmt::format("{} / {} ({:.0f} %)", s->agree, s->decided, 100.0 * s->agree / std::max(s->decided, 1)),
         fmt::format("{} / {}", s->osc_agree, s->osc_decided)});
  }
  doc.paragraph(fmt::format(
      "Point by point at the MD's {} decided points (its majority state; each model run as long as the MD, t = {:g}, "
      "the same classifier): a model agrees where its state is the MD's.",
      measured.decided, m.t_end));
  doc.table({"model", "agrees with the MD", "at the MD's oscillating points"}, score_rows);
  for (const auto* s : {&measured, &noisy, &paper}) {
    if (s->misses.empty()) continue;
    std::string list;
    for (const auto& x : s->misses) list += (list.empty() ? "" : "; ") + x;
    doc.paragraph(fmt::format("Where {} fails: {}.", s->model, list));
  }
  lifetime_comparison(doc, dir, m, md_lifetimes);
}

}  // namespace granclock::report
