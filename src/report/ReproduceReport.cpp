#include "report/ReproduceReport.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include <ctime>
#include <iomanip>
#include <sstream>

#include "analysis/Ensemble.hpp"
#include "analysis/Statistics.hpp"
#include "io/ConfigFile.hpp"
#include "io/MdOutputs.hpp"
#include "io/OutputLayout.hpp"
#include "io/Summary.hpp"
#include "io/SummaryKeys.hpp"
#include "render/CellRender.hpp"
#include "render/ViewerPage.hpp"
#include "render/XyzSnapshot.hpp"
#include "report/Figures.hpp"
#include "report/FluxModelTest.hpp"

namespace granclock::report {

namespace fs = std::filesystem;

bool RunResult::has_series() const {
  return has(layout::kCounts.name) && has(layout::kCrossings.name) && has(layout::kProfiles.name);
}

namespace {

std::string verdict_cell(Verdict v) {
  return fmt::format("**{}**", to_string(v));
}

std::vector<int> steps_of(const RunResult& r) {
  if (!r.complete || !r.summary.contains(summary_key::kSteps)) return {};
  return r.summary[summary_key::kSteps].get<std::vector<int>>();
}

std::vector<double> dwell_of(const RunResult& r) {
  if (!r.complete || !r.summary.contains(summary_key::kDwellTimes)) return {};
  return r.summary[summary_key::kDwellTimes].get<std::vector<double>>();
}

std::string state_of(const RunResult& r) {
  return r.complete ? r.summary.value(summary_key::kState, std::string("undecided")) : std::string("pending");
}

std::string sequence_text(const RunResult& r, std::size_t max_items = 40) {
  if (!r.complete || !r.summary.contains(summary_key::kSequence) || r.summary[summary_key::kSequence].empty())
    return "–";
  std::string s;
  std::size_t n = 0;
  for (const auto& c : r.summary[summary_key::kSequence]) {
    if (n++ == max_items) {
      s += "-…";
      break;
    }
    s += (s.empty() ? "" : "-") + std::to_string(c.get<int>());
  }
  return s;
}

std::string num_or_dash(const nlohmann::json& j, const char* key, const char* f = "{:.3g}") {
  if (!j.contains(key) || j[key].is_null()) return "–";
  return fmt::format(fmt::runtime(f), j[key].get<double>());
}

// Why a section drawn from the state runs' time series is empty.
std::string no_series_text(const ReproduceData& d) {
  const bool any = std::any_of(d.md_states.begin(), d.md_states.end(), [](const RunResult& r) { return r.complete; });
  return any ? "No complete MD state run has its time series here (crossings.csv, profiles.csv): runs copied in "
               "with --import hold their summary.json only (and the first replica its counts.csv)."
             : "No MD run of the three states is complete yet.";
}

// The MD run of md_states that oscillates (the middle velocity of the spec), else the one with the most switches.
const RunResult* oscillating_state_run(const ReproduceData& d, bool with_snapshots = false) {
  const RunResult* best = nullptr;
  for (const auto& r : d.md_states) {
    if (!r.complete || (with_snapshots && !r.has(layout::kSnapshots.name))) continue;
    if (state_of(r) == "OSC") return &r;
    if (!best || r.summary.value(summary_key::kSwitches, 0) > best->summary.value(summary_key::kSwitches, 0)) best = &r;
  }
  return best;
}

std::vector<StatePoint> points_at(const std::vector<StatePoint>& pts, double phi) {
  std::vector<StatePoint> out;
  for (const auto& p : pts)
    if (std::abs(p.phi_h - phi) < 1e-9) out.push_back(p);
  return out;
}

// Every complete MD run: states, the grid and the states sweep.
std::vector<const RunResult*> all_md_runs(const ReproduceData& d) {
  std::vector<const RunResult*> out;
  for (const auto* set : {&d.md_states, &d.md_grid}) {
    for (const auto& r : *set) {
      if (r.complete) out.push_back(&r);
    }
  }
  return out;
}

StepStats md_step_stats(const ReproduceData& d) {
  StepStats s;
  for (const auto* r : all_md_runs(d))
    if (state_of(*r) == "OSC") s += step_stats(steps_of(*r));
  return s;
}

StepStats noisy_step_stats(const ReproduceData& d) {
  StepStats s;
  for (const auto& r : d.flux_noisy) s += step_stats(steps_of(r));
  return s;
}

// ---- Fig. 2: snapshots of the oscillating run at its key moments.

struct KeyMoment {
  double t;
  std::string what;
};

std::vector<KeyMoment> key_moments(const RunResult& r) {
  std::vector<KeyMoment> m;
  const auto& dis = r.summary.contains(summary_key::kDissolutions)
                        ? r.summary[summary_key::kDissolutions][summary_key::kList]
                        : nlohmann::json::array();
  const auto seq = r.summary.value(summary_key::kSequence, std::vector<int>{});
  const auto num = [](const nlohmann::json& j, const char* k) {
    return j.contains(k) && !j[k].is_null() ? j[k].get<double>() : std::nan("");
  };
  if (dis.size() >= 2 && seq.size() >= 3) {
    const auto& d0 = dis[0];
    const auto& d1 = dis[1];
    m.push_back({num(d0, "t_full"), fmt::format("clustered in compartment {}", seq[0])});
    m.push_back({num(d0, "t_light_half"), fmt::format("light spheres leaving compartment {}", seq[0])});
    m.push_back({num(d1, "t_full"), fmt::format("the new cluster in compartment {}", seq[1])});
    m.push_back({num(d1, "t_light_half"), fmt::format("light spheres leaving compartment {}", seq[1])});
    m.push_back({dis.size() >= 3 ? num(dis[2], "t_full") : num(d1, "t_switch"),
                 fmt::format("clustered in compartment {}", seq[2])});
  } else {
    const auto t = r.summary.value(summary_key::kTAnalysed, std::vector<double>{0.0, 0.0});
    for (int k = 0; k < 5; ++k)
      m.push_back({t[0] + (t[1] - t[0]) * k / 4.0, "no switch in this run: evenly spaced moments"});
  }
  m.erase(std::remove_if(m.begin(), m.end(), [](const KeyMoment& k) { return std::isnan(k.t); }), m.end());
  return m;
}

// The snapshot nearest to time t (snapshots every md.snapshot_every samples of run.dt_sample).
fs::path nearest_snapshot(const RunResult& r, double t) {
  const long long every = std::max<long long>(1, r.config.md.snapshot_every);
  const double dt = r.config.run.dt_sample * static_cast<double>(every);
  const auto n_last = static_cast<long long>(std::floor(r.config.run.t_end / dt + 1e-9));
  const long long n = std::clamp<long long>(std::llround(t / dt), 0, n_last);
  return r.out / layout::kSnapshots.name / layout::snapshot_name(n * every);
}

// The whole oscillating run in the 3-D viewer (granclock view): every snapshot up to 400 frames,
// so that each dissolution and re-formation of the run can be watched.
void viewer_of_run(Document& doc, const fs::path& dir, const RunResult& r) {
  const std::string page = std::string(kFigureDir) + "/viewer_osc.html";
  render::ViewerOptions opt;
  opt.max_frames = 400;
  const auto info = render::write_viewer_page(r.out, dir / page, opt);
  const double frame_dt = info.frames > 1 ? r.config.run.t_end / static_cast<double>(info.frames - 1) : 0.0;
  doc.embed(page, fmt::format("The same run in 3-D, from t = 0 to {:.0f} ({} switches): {} frames of its {} snapshots "
                              "(about one every {:.0f} time units), {} spheres; drag to orbit, scroll to zoom, play or "
                              "move the slider; the counts plot under it follows the frame. The page is {:.1f} MB, "
                              "three.js inlined (how the positions are packed: the page's footer).",
                              r.config.run.t_end, r.summary.value(summary_key::kSwitches, 0), info.frames,
                              info.snapshots, frame_dt, info.spheres, static_cast<double>(info.page_bytes) / 1e6));
}

void fig2_section(Document& doc, const fs::path& dir, const ReproduceData& d) {
  doc.heading(2, "Fig. 2: snapshots of the oscillating state", "fig2");
  const RunResult* r = oscillating_state_run(d, true);
  if (!r || r->config.md.snapshot_every <= 0) {
    doc.paragraph(oscillating_state_run(d) ? "No complete MD run of the three states has its snapshots here (runs "
                                             "copied in with --import hold no snapshots)."
                                           : "No MD run of the three states is complete yet, so there are no "
                                             "snapshots to show.");
    return;
  }
  const auto moments = key_moments(*r);
  const auto geometry = render::cell_geometry(r->config);
  const double Lx = r->config.cell.Lx;
  const int K = r->config.cell.K;
  doc.paragraph(fmt::format(
      "The MD run at φ_h = {:g}, v' = {:g} (state {}, {} switches), rendered with POV-Ray: light spheres red, heavy "
      "blue; the partition walls are the translucent panes, their window slots ({:g} ≤ z ≤ {:g}) the openings. The "
      "moments are taken from the run's own analysis: when a cluster was fullest, when half of its light spheres "
      "had left, and the next cluster.",
      r->config.gas.phi_h, r->config.drive.v_prime, state_of(*r), r->summary.value(summary_key::kSwitches, 0),
      r->config.cell.window_h, r->config.cell.window_h + r->config.cell.window_H));
  std::string csv = "frame,t,id,species,x,y,z\n";
  char letter = 'a';
  for (const auto& m : moments) {
    const fs::path snap = nearest_snapshot(*r, m.t);
    if (!fs::exists(snap)) {
      doc.paragraph(fmt::format("({}) t ≈ {:.0f}: snapshot {} missing.", letter, m.t, snap.filename().string()));
      ++letter;
      continue;
    }
    const auto s = render::read_xyz_snapshot(snap);
    std::vector<int> nl(static_cast<std::size_t>(K)), nh(static_cast<std::size_t>(K));
    for (const auto& sp : s.spheres) {
      const int c = std::clamp(static_cast<int>(std::floor(sp.position[0] / Lx)), 0, K - 1);
      (sp.species == 0 ? nl : nh)[static_cast<std::size_t>(c)]++;
      csv += fmt::format("{},{},{},{},{},{},{}\n", letter, s.time, sp.id, sp.species == 0 ? "light" : "heavy",
                         sp.position[0], sp.position[1], sp.position[2]);
    }
    const std::string stem = fmt::format("fig2{}", letter);
    render::RenderOptions opt;
    opt.width = 1200;
    opt.height = 560;
    render::render_cell(geometry, s.spheres, opt, dir / kFigureDir / (stem + ".png"));
    std::string counts;
    for (int k = 0; k < K; ++k)
      counts += fmt::format("{}{}: {} + {}", k ? ", " : "", k + 1, nl[std::size_t(k)], nh[std::size_t(k)]);
    doc.figure({std::string(kFigureDir) + "/" + stem + ".png",
                {std::string(kFigureDir) + "/" + stem + ".pov", std::string(kFigureDir) + "/fig2_spheres.csv"}},
               fmt::format("Fig. 2({}). t = {:.0f}: {}. Light + heavy spheres per compartment: {}.", letter, s.time,
                           m.what, counts));
    ++letter;
  }
  write_file_atomic(dir / kFigureDir / "fig2_spheres.csv", csv);
  viewer_of_run(doc, dir, *r);
}

// The oscillating v' of a set of points at phi_h ("none" when none oscillates).
std::string osc_velocities(const std::vector<StatePoint>& pts, double phi) {
  std::set<double> v;
  for (const auto& p : points_at(pts, phi))
    if (p.state == "OSC") v.insert(p.v_prime);
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + fmt::format("{:g}", x);
  return s.empty() ? "none" : s;
}

std::string range_text(std::vector<double> v, const char* f = "{:.2g}") {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return "–";
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return fmt::format(fmt::runtime(std::string(f) + " – " + f), *lo, *hi);
}

// "K in the MD" (MODEL.md §5.8): the noise amplitude of the window crossings of the first complete
// run of each state at phi_h = 0.2, at three interval lengths.
void window_noise_section(Document& doc, const ReproduceData& d) {
  doc.heading(2, "K in the MD: the noise of the window flux", "noise");
  doc.paragraph(
      "The noise of the flux model (Eq. 4) gives the net number of spheres of a species through a window in a time "
      "Δt the variance K² times the mean number of crossings. For independent (Poisson) crossings K = 1; bursts "
      "give more. Measured from each run's crossings.csv (`granclock window-noise DIR`): K² = Σ (net_j − net_j+1)² "
      "/ Σ (total_j + total_j+1) over consecutive intervals, pooled over the windows, its error from 20 blocks; "
      "\"in a cluster\": intervals whose largest compartment holds more than f_c of the gas.");
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> seen;
  const std::vector<double> dts{10, 100, 1000};
  auto text = [](const analysis::NoiseEstimate& e) {
    if (std::isnan(e.K)) return std::string("–");
    if (std::isnan(e.K_ci.lo)) return fmt::format("{:.3f}", e.K);
    return fmt::format("{:.3f} [{:.3f}, {:.3f}]", e.K, e.K_ci.lo, e.K_ci.hi);
  };
  int short_dt = 0, near_one = 0;  // estimates at dt <= 100, and those within 5 % of 1
  for (const auto& r : d.md_states) {
    const std::string state =
        r.complete ? r.summary.value(summary_key::kState, std::string("undecided")) : std::string();
    if (!r.complete || !r.has(layout::kCrossings.name) || std::find(seen.begin(), seen.end(), state) != seen.end())
      continue;
    std::vector<analysis::WindowNoiseRow> noise;
    try {
      noise = run_window_noise(r.out, dts);
    } catch (const ConfigError&) {
      continue;  // a run too short for these intervals
    }
    seen.push_back(state);
    for (const auto& n : noise) {
      if (n.dt <= 100 && std::isfinite(n.all.K)) {
        ++short_dt;
        near_one += std::abs(n.all.K - 1) <= 0.05 ? 1 : 0;
      }
      rows.push_back({fmt::format("v' = {:g} ({})", r.config.drive.v_prime, state), layout::species_name(n.species),
                      fmt::format("{:g}", n.dt), fmt::format("{:.3g}", n.all.mean_total), text(n.all), text(n.cluster),
                      text(n.spread)});
    }
  }
  if (rows.empty()) {
    doc.paragraph(no_series_text(d));
    return;
  }
  doc.table({"run (first replica)", "species", "Δt", "crossings per window and interval", "K (95 %)", "in a cluster",
             "spread"},
            rows);
  doc.paragraph(fmt::format(
      "At Δt = 10 and 100, {} of the {} estimates lie within 5 % of K = 1 (Poisson crossings). At Δt comparable "
      "with the time a cluster takes to empty, neighbouring intervals differ by the cluster's moving mean flux, "
      "which K² then counts, and the model's own dynamics provides. The paper's K = 2.8 (K² = 7.8) is compared "
      "with the MD's dwell times in docs/MODEL.md §5.10.",
      near_one, short_dt));
}

void beyond_section(Document& doc, const fs::path& dir, const ReproduceData& d) {
  doc.heading(2, "Beyond the paper: the flux model against the MD", "beyond");
  doc.paragraph(
      "The flux model assumes that the flux out of a compartment through one window is F_i(N_l, N_h) of Eq. (2), "
      "with one temperature for both species from the energy balance Eq. (3). The MD measures both: every window "
      "crossing is in `crossings.csv`, and the content of each compartment changes only through them, so the "
      "flux per sphere at a given content is the number of crossings out of compartments holding that content "
      "divided by the time they held it (binned by N = N_l + N_h; errors: the larger of the Poisson and a "
      "20-block error). The temperature of a compartment is the mean kinetic energy of all its spheres.");
  const auto& runs = d.flux_comparisons;
  if (runs.empty()) {
    doc.paragraph(no_series_text(d));
    return;
  }
  std::vector<std::vector<std::string>> rows;
  std::vector<double> all_T;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& fc = runs[k];
    std::vector<double> light, heavy;
    for (const auto& r : fc.rows) {
      light.push_back(r.light / r.model_light);
      heavy.push_back(r.heavy > 0 ? r.heavy / r.model_heavy : std::nan(""));
    }
    all_T.push_back(fc.T_ratio);
    rows.push_back(
        {fmt::format("{} {}", k, fc.label), std::to_string(fc.crossings), std::to_string(fc.rows.size()),
         fmt::format("{:.2f}", fc.T_ratio),
         fmt::format("{} / {}", std::isnan(fc.T_light_window) ? "–" : fmt::format("{:.3g}", fc.T_light_window),
                     std::isnan(fc.T_heavy_window) ? "–" : fmt::format("{:.3g}", fc.T_heavy_window)),
         range_text(light), range_text(heavy)});
  }
  doc.table({"run", "crossings", "N bins", "T_MD / T_Eq.3", "T_light / T_heavy at the window", "light flux MD / Eq. 2",
             "heavy flux MD / Eq. 2"},
            rows);
  doc.figure(flux_comparison_figure(dir, "beyond_flux_model", runs),
             "Window flux per sphere (light, heavy) and compartment temperature against the number of spheres in the "
             "compartment: MD (points with errors), the flux model (solid: Eq. 2 with the temperature of Eq. 3) and "
             "Eq. 2 at the temperature measured in the MD (dashed).");
  // Sentences from the numbers, so that they say what this run found.
  int hotter_heavy = 0, with_both = 0;
  for (const auto& fc : runs) {
    if (std::isnan(fc.T_light_window) || std::isnan(fc.T_heavy_window)) continue;
    ++with_both;
    hotter_heavy += fc.T_heavy_window > fc.T_light_window ? 1 : 0;
  }
  std::string found = fmt::format(
      "In these runs the MD's compartment temperature is {} times the flux model's at the same content (1 would "
      "be agreement).",
      range_text(all_T, "{:.2f}"));
  if (with_both > 0) {
    found += fmt::format(
        " At the window height the heavy spheres are {} than the light ones in {} of {} runs (per-species "
        "temperatures from `profiles.csv`); the model assumes one temperature for both.",
        hotter_heavy * 2 > with_both ? "hotter" : "not hotter",
        hotter_heavy * 2 > with_both ? hotter_heavy : with_both - hotter_heavy, with_both);
  }
  doc.paragraph(found);
  // A correction the data suggest: spheres of radius r pass a window of height H only with their centre in
  // [h + r, h + H - r] (docs/MODEL.md): H -> H - 2r.
  auto md_pts = state_points(d.md_grid);
  const auto st = state_points(d.md_states);
  md_pts.insert(md_pts.end(), st.begin(), st.end());
  doc.paragraph(
      "Does a flux model with parameters measured in the MD do better? Two such models, each scanned over v' at "
      "φ_h = 0.2 like the paper's: (1) the window a sphere's centre can pass, H → H − 2r in Eq. (2) (a sphere of "
      "radius r crosses only with its centre in [h + r, h + H − r]); (2) the temperature of Eq. (3) multiplied by "
      "the ratio T_MD / T_Eq.3 measured in the oscillating MD run.");
  const std::vector<std::vector<std::string>> model_rows{
      {"MD", osc_velocities(md_pts, 0.2)},
      {"flux model, the paper's (H = 6)", osc_velocities(d.flux_points, 0.2)},
      {"flux model, H − 2r = 4", d.flux_points_h4.empty() ? "not run" : osc_velocities(d.flux_points_h4, 0.2)},
      {d.T_md_scale > 0 ? fmt::format("flux model, T × {:.2f} (measured at {})", d.T_md_scale, d.T_md_source)
                        : std::string("flux model, T × the MD's ratio"),
       d.T_md_scale > 0 ? osc_velocities(d.flux_points_T_md, 0.2) : "not run: no oscillating MD run to measure it"}};
  doc.table({"model", "oscillating v' at φ_h = 0.2 (each on its own grid)"}, model_rows);
}

bool same_point(const LifetimePoint& p, double v_prime, double phi_h) {
  return std::abs(p.v_prime - v_prime) < 1e-12 && std::abs(p.phi_h - phi_h) < 1e-12;
}

// Runs grouped into points by (v', phi_h), in the order the runs first name them, each with the
// ensemble of its complete replicas (replicas == 0 while none is complete).
std::vector<LifetimePoint> point_ensembles(const std::vector<RunResult>& runs) {
  std::vector<LifetimePoint> out;
  std::vector<std::vector<analysis::ReplicaResult>> replicas;
  for (const auto& r : runs) {
    const double v = r.config.drive.v_prime, phi = r.config.gas.phi_h;
    const auto k = static_cast<std::size_t>(
        std::find_if(out.begin(), out.end(), [&](const LifetimePoint& p) { return same_point(p, v, phi); }) -
        out.begin());
    if (k == out.size()) {
      out.push_back({v, phi, {}});
      replicas.emplace_back();
    }
    if (r.complete) replicas[k].push_back(replica_result(r.summary));
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i].ensemble = analysis::summarise_ensemble(replicas[i]);
  return out;
}

// The MD phase diagram's points: the grid's, then those of the states sweep the grid lacks.
std::vector<LifetimePoint> md_point_ensembles(const ReproduceData& d) {
  auto pts = point_ensembles(d.md_grid);
  for (const auto& p : point_ensembles(d.md_states)) {
    const bool in_grid =
        std::any_of(pts.begin(), pts.end(), [&](const LifetimePoint& q) { return same_point(q, p.v_prime, p.phi_h); });
    if (!in_grid) pts.push_back(p);
  }
  return pts;
}

// A point as the claims and the phase diagram see it: its majority, or "pending" without a complete run.
StatePoint state_point(const LifetimePoint& p) {
  StatePoint s;
  s.v_prime = p.v_prime;
  s.phi_h = p.phi_h;
  s.state = "pending";
  const auto& e = p.ensemble;
  if (e.replicas == 0) return s;
  s.state = e.majority;
  s.replicas = e.replicas;
  s.votes = e.majority_runs;
  s.significant = e.significant;
  for (const auto& sh : e.shares)
    if (sh.runs > 0) s.shares.emplace_back(sh.state, sh.runs);
  return s;
}

// The MD's points with a complete run, as ensembles (Fig. 1(d)'s lifetimes and table).
std::vector<LifetimePoint> md_ensembles(const ReproduceData& d) {
  auto out = md_point_ensembles(d);
  out.erase(std::remove_if(out.begin(), out.end(), [](const LifetimePoint& p) { return p.ensemble.replicas == 0; }),
            out.end());
  return out;
}

// Fig. 1(d) as numbers: per MD point, its replicas' states, the majority, the cluster lifetime.
void ensemble_table(Document& doc, const std::vector<LifetimePoint>& pts) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : pts) {
    const auto& e = p.ensemble;
    std::string shares;
    for (const auto& sh : e.shares) {
      if (sh.runs > 0) {
        shares +=
            fmt::format("{}{} {} [{:.2f}, {:.2f}]", shares.empty() ? "" : "; ", sh.state, sh.runs, sh.ci.lo, sh.ci.hi);
      }
    }
    rows.push_back({fmt::format("{:g}", p.phi_h), fmt::format("{:g}", p.v_prime), std::to_string(e.replicas), shares,
                    fmt::format("{}{}", e.majority, e.significant ? " (significant)" : ""), lifetime_text(e)});
  }
  doc.table({"φ_h", "v'", "runs", "states: runs [95 % Wilson interval of the share]", "majority",
             "mean cluster lifetime [95 %]"},
            rows);
}

// Every MD run no rule could name, with what its analysis saw (MODEL.md §6: the rule texts).
void undecided_section(Document& doc, const ReproduceData& d) {
  std::vector<std::vector<std::string>> rows;
  int runs = 0;
  for (const auto* r : all_md_runs(d)) {
    ++runs;
    if (state_of(*r) != "undecided") continue;
    rows.push_back({r->label, r->summary.value(summary_key::kStateRule, std::string("–"))});
  }
  if (runs == 0) return;
  doc.paragraph(fmt::format("Runs the state rules could not name: {} of {} MD runs{}", rows.size(), runs,
                            rows.empty() ? "." : " (what each run's clusters did):"));
  if (!rows.empty()) doc.table({"run", "what the analysis saw"}, rows);
}

// A run's dwells as survival data: the times between switches (ended), and the stretches before the
// first and after the last switch (cut by the run: censored); a run without a switch is one
// censored stretch.
void add_dwells(analysis::SurvivalSample& s, const RunResult& r) {
  if (!r.complete) return;
  const auto sw = r.summary.value(summary_key::kSwitchTimes, std::vector<double>{});
  const auto t = r.summary.value(summary_key::kTAnalysed, std::vector<double>{0.0, 0.0});
  if (t.size() != 2) return;
  if (sw.empty()) {
    s.time.push_back(t[1] - t[0]);
    s.event.push_back(false);
    return;
  }
  s.time.push_back(sw.front() - t[0]);
  s.event.push_back(false);
  for (std::size_t i = 1; i < sw.size(); ++i) {
    s.time.push_back(sw[i] - sw[i - 1]);
    s.event.push_back(true);
  }
  s.time.push_back(t[1] - sw.back());
  s.event.push_back(false);
}

// The clustering order with its errors: the MD's reversal fraction against the ordered cycle (0),
// random hopping (1/2) and the noisy model; the dwell times of MD and noisy model compared by a
// log-rank test, which keeps the censored first and last dwells of every run.
void order_tests(Document& doc, const ReproduceData& d) {
  const auto ms = md_step_stats(d), ns = noisy_step_stats(d);
  std::vector<std::vector<std::string>> rows;
  for (const auto& [who, st] : {std::pair{"MD (OSC runs, all replicas)", ms}, std::pair{"flux model with noise", ns}}) {
    if (st.pairs == 0) {
      rows.push_back({who, "0", "–", "–", "–"});
      continue;
    }
    const double f = double(st.reversals) / st.pairs;
    const auto ci = analysis::wilson_interval(st.reversals, st.pairs);
    const double z_half = (f - 0.5) / std::sqrt(0.25 / st.pairs);
    rows.push_back({who, std::to_string(st.pairs),
                    fmt::format("{}/{} = {:.2f} [{:.2f}, {:.2f}]", st.reversals, st.pairs, f, ci.lo, ci.hi),
                    st.reversals > 0 ? "excluded (a reversal occurred)" : "not excluded",
                    fmt::format("{:+.1f} σ", z_half)});
  }
  doc.paragraph(
      "The order with its errors: the reversal fraction with its 95 % Wilson interval (step pairs overlap, so the "
      "interval is somewhat optimistic), against the ordered cycle (0: one reversal excludes it) and random "
      "hopping (1/2).");
  doc.table({"source", "step pairs", "reversal fraction [95 %]", "ordered cycle (0)", "against 1/2"}, rows);
  analysis::SurvivalSample md, noisy;
  int md_runs = 0;
  for (const auto* r : all_md_runs(d)) {
    if (state_of(*r) != "OSC") continue;
    add_dwells(md, *r);
    ++md_runs;
  }
  for (const auto& r : d.flux_noisy) add_dwells(noisy, r);
  const auto ended = [](const analysis::SurvivalSample& s) { return std::count(s.event.begin(), s.event.end(), true); };
  if (ended(md) == 0 || ended(noisy) == 0) {
    doc.paragraph("Dwell times, MD against the noisy flux model: not compared (one of them has no complete dwell).");
    return;
  }
  const auto lr = analysis::log_rank_test(md, noisy);
  doc.paragraph(fmt::format(
      "Dwell times, MD ({} OSC runs: {} dwells ended, {} cut by the run) against the noisy flux model ({} seeds: {} "
      "ended, {} cut), by a log-rank test that keeps the censored dwells: χ² = {:.2f}, p = {:.2g} ({}). The two "
      "are compared in the same time units, each at its own oscillating v'.",
      md_runs, ended(md), md.time.size() - ended(md), d.flux_noisy.size(), ended(noisy),
      noisy.time.size() - ended(noisy), lr.chi2, lr.p_value,
      lr.p_value < 0.05 ? "the distributions differ" : "no difference detected"));
}

// Seconds since the epoch of an ISO 8601 UTC time "YYYY-MM-DDTHH:MM:SSZ"; NaN if it is not one.
double utc_seconds(const std::string& iso) {
  std::tm tm{};
  std::istringstream in(iso);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return in.fail() ? std::nan("") : static_cast<double>(timegm(&tm));
}

std::string age_text(double seconds) {
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.0f} min", seconds / 60);
  if (seconds < 172800) return fmt::format("{:.1f} h", seconds / 3600);
  return fmt::format("{:.1f} days", seconds / 86400);
}

// What the MD cost: the core-hours of its complete runs (each run on one core), and where they ran.
std::string md_cost_text(const ReproduceData& d) {
  double seconds = 0;
  int timed = 0, runs = 0;
  std::vector<std::string> hosts;
  for (const auto* r : all_md_runs(d)) {
    if (!r->complete) continue;
    ++runs;
    if (r->wall_seconds >= 0) {
      seconds += r->wall_seconds;
      ++timed;
    }
    if (!r->host.empty() && std::find(hosts.begin(), hosts.end(), r->host) == hosts.end()) hosts.push_back(r->host);
  }
  if (timed == 0) return fmt::format("**MD cost**: not recorded for its {} complete runs.", runs);
  return fmt::format(
      "**MD cost**: {:.1f} core-hours over {} of its {} complete runs (each run's own duration on one core, "
      "from its complete.json){}.",
      seconds / 3600, timed, runs, hosts.empty() ? std::string() : fmt::format("; hosts: {}", fmt::join(hosts, ", ")));
}

// Who made the report, and when: a report drawn with --no-run says so and gives the age of its MD
// runs, not its own drawing time as if it were the runs' wall time.
std::string made_by_text(const ReproduceData& d) {
  const std::string who = fmt::format("**Made by** granclock {} on {}, {} workers", d.version, d.machine, d.jobs);
  if (!d.drawn_only) return fmt::format("{}, started {}, wall time {:.0f} s.", who, d.started, d.wall_seconds);
  std::vector<double> t;
  for (const auto* r : all_md_runs(d)) {
    const double s = utc_seconds(r->finished);
    if (std::isfinite(s)) t.push_back(s);
  }
  std::string age = "no MD run is complete";
  const double now = utc_seconds(d.started);
  if (!t.empty() && std::isfinite(now)) {
    const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
    const std::string newest = age_text(std::max(0.0, now - *hi)), oldest = age_text(std::max(0.0, now - *lo));
    age = newest == oldest ? fmt::format("its {} MD runs finished {} before", t.size(), newest)
                           : fmt::format("its {} MD runs finished {} to {} before", t.size(), newest, oldest);
  }
  return fmt::format("{}. Drawn with `--no-run` at {} from runs made earlier: {}.", who, d.started, age);
}

std::string run_row_state(const RunResult& r) {
  if (!r.complete) return "pending";
  return fmt::format("{} ({} switches)", state_of(r), r.summary.value(summary_key::kSwitches, 0));
}

}  // namespace

std::vector<StatePoint> state_points(const std::vector<RunResult>& runs) {
  std::vector<StatePoint> pts;
  for (const auto& p : point_ensembles(runs)) pts.push_back(state_point(p));
  return pts;
}

std::vector<StatePoint> md_phase_points(const ReproduceData& d) {
  std::vector<StatePoint> pts;
  for (const auto& p : md_point_ensembles(d)) pts.push_back(state_point(p));
  return pts;
}

std::vector<ClaimRow> evaluate_claims(const ReproduceData& d) {
  std::vector<ClaimRow> rows;
  const auto grid_pts = state_points(d.md_grid);
  const auto states_pts = state_points(d.md_states);
  std::vector<StatePoint> at_02 = points_at(grid_pts, 0.2);
  at_02.insert(at_02.end(), states_pts.begin(), states_pts.end());
  const auto md_pts = md_phase_points(d);
  rows.push_back({"MD: three states, ASY, HOM and OSC, at φ_h = 0.2 as v' varies (Fig. 1a–c)", three_states(at_02)});
  rows.push_back({"MD: the OSC threshold in v' falls as φ_h grows over 0.1–0.3 (Fig. 1d)",
                  threshold_falls(md_pts, {0.1, 0.2, 0.3})});
  rows.push_back({"MD: no oscillation for φ_h > 0.5 (Fig. 1d)", no_oscillation_above(md_pts, 0.5)});
  int light_first = 0, decided = 0;
  for (const auto* r : all_md_runs(d)) {
    if (!r->summary.contains(summary_key::kDissolutions)) continue;
    light_first += r->summary[summary_key::kDissolutions].value(summary_key::kLightHalfFirst, 0);
    decided += r->summary[summary_key::kDissolutions].value(summary_key::kDecided, 0);
  }
  rows.push_back(
      {"MD: light spheres leave a cluster before the heavy ones (Fig. 2)", light_leave_first(light_first, decided)});
  std::vector<std::vector<double>> md_dwells;
  for (const auto* r : all_md_runs(d))
    if (state_of(*r) == "OSC") md_dwells.push_back(dwell_of(*r));
  rows.push_back({"MD: the clustering interval shortens as the run goes on (the experiment the paper cites)",
                  interval_decreases(md_dwells)});
  rows.push_back({"Flux model: deterministic, it oscillates in a fixed cyclic order (Fig. 3a)",
                  deterministic_ordered(state_of(d.flux_det), step_stats(steps_of(d.flux_det)))});
  rows.push_back({"Flux model: the direction of the cycle is set by the initial asymmetry",
                  direction_from_asymmetry(steps_of(d.flux_det), steps_of(d.flux_reversed))});
  rows.push_back({"Flux model: with noise (K = 2.8) the order becomes irregular like the MD's (Fig. 3b)",
                  noise_irregular_like_md(noisy_step_stats(d), md_step_stats(d))});
  rows.push_back(
      {"Flux model: deterministic, it has two stable limit cycles (1-2-3 and 3-2-1) and no chaos",
       two_stable_cycles_no_chaos(cycle_facts(d.attractors), d.attractors.lyapunov, d.attractors.lyapunov_error)});
  rows.push_back({"Flux model: noise makes it hop from one limit cycle to the other",
                  noise_induces_hopping(hopping_facts(d.attractors))});
  rows.push_back({"Flux model: its OSC threshold falls with φ_h over 0.1–0.3 (the MD claim, on the model)",
                  threshold_falls(d.flux_points, {0.1, 0.2, 0.3})});
  rows.push_back({"Flux model: no oscillation for φ_h > 0.5 (the MD claim, on the model)",
                  no_oscillation_above(d.flux_points, 0.5)});
  return rows;
}

namespace {

int complete_runs(const std::vector<RunResult>& runs) {
  return static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const RunResult& r) { return r.complete; }));
}

const Config& base_config(const ReproduceData& d) {
  return d.md_states.empty() ? d.flux_det.config : d.md_states.front().config;
}

// What was re-run, at which scale, on which cell, and how to re-run it.
void introduction(Document& doc, const ReproduceData& d) {
  const auto& base = base_config(d);
  const int md_done = complete_runs(d.md_grid), states_done = complete_runs(d.md_states);

  doc.paragraph(
      "This report re-runs the study *Irregular oscillation of bi-disperse granular gas in cyclic three "
      "compartments* (Chinese Physics Letters): an event-driven molecular dynamics (MD) of inelastic hard "
      "spheres under gravity in a cyclic cell of three compartments joined by windows, and the flux model that "
      "is meant to explain it, deterministic and with noise. Each claim of the paper is checked against the data "
      "below, figure by figure.");
  doc.list(
      {fmt::format("**Scale**: `{}`. {}", d.scale.name, d.scale.summary),
       fmt::format("**MD runs complete**: the three states {} of {}, the phase diagram {} of {} runs{}.", states_done,
                   d.md_states.size(), md_done, d.md_grid.size(), d.md_note.empty() ? "" : " (" + d.md_note + ")"),
       fmt::format("**Cell**: K = {} compartments on a ring, each {:g} × {:g} (units of the sphere radius r), "
                   "windows at h = {:g}, H = {:g} over the full wall width; N0 = {} spheres, m_h/m_l = {:g}, "
                   "e = e_w = {:g}, saw-tooth floor of speed 2 v' (units: r = m_l = g = 1).",
                   base.cell.K, base.cell.Lx, base.cell.Ly, base.cell.window_h, base.cell.window_H, base.gas.N0,
                   base.gas.mass_ratio, base.gas.e, base.gas.e_wall),
       md_cost_text(d), made_by_text(d),
       fmt::format("**Re-run**: `{}` (the MD runs are sweeps under `sweeps/`: an interrupted report resumes "
                   "where it stopped).",
                   d.command)});
}

// The paper's claims, each with its verdict and the rule it follows.
void claims_section(Document& doc, const ReproduceData& d) {
  doc.heading(2, "The paper's claims", "claims");
  doc.paragraph(
      "Each verdict follows from the data by a stated rule: **reproduced** when the data show it, **not "
      "reproduced** when they contradict it, **not determined** when there are too few data (points pending or "
      "undecided, too few switches, a grid too coarse).");
  std::vector<std::vector<std::string>> claim_rows;
  int k = 1;
  for (const auto& c : evaluate_claims(d))
    claim_rows.push_back({std::to_string(k++), c.claim, c.result.found, verdict_cell(c.result.verdict)});
  doc.table({"#", "claim", "found here", "verdict"}, claim_rows);
  doc.paragraph(
      "Rules: an MD point's state is the state of more than half of its replicas (else undecided; d-OSC and SLOW "
      "never count as OSC or ASY). The OSC threshold at a given φ_h lies between the highest ASY v' and the lowest "
      "OSC v' of the grid; it falls when these intervals are strictly ordered. Light-first uses a sign test "
      "(p < 0.05) over every cluster dissolution of every MD run. The order comparison pools the step pairs of all "
      "oscillating MD runs and of all noisy flux-model seeds (two-proportion z test: |z| < 2 agree, |z| > 3 "
      "disagree). The shortening interval pools the Mann–Kendall statistics of the dwell times of every "
      "oscillating MD run (p < 0.05).");
}

// Fig. 1(a-c): the counts of the three state runs (the first replica of each) and their table.
void fig1_states_section(Document& doc, const fs::path& dir, const ReproduceData& d) {
  doc.heading(2, "Fig. 1(a–c): the three states of the MD", "fig1");
  doc.paragraph(fmt::format(
      "Number of light (top) and heavy (bottom) spheres per compartment (1 black, 2 red, 3 blue) at φ_h = 0.2, "
      "all spheres starting in compartment 1; the analysis skips t < {:g}.",
      d.scale.md_states.t_skip));
  std::vector<std::vector<std::string>> state_rows;
  const char* letters = "abc";
  for (const auto& r : d.md_states) {
    state_rows.push_back({r.label, run_row_state(r), r.complete ? num_or_dash(r.summary, "clustered_fraction") : "–",
                          r.complete ? num_or_dash(r.summary, "mean_max_fraction") : "–", sequence_text(r)});
    if (!r.complete || r.replica != 0) continue;  // one figure per state: the first replica
    const char letter = letters[r.point % 3];
    if (!r.has(layout::kCounts.name)) {
      doc.paragraph(
          fmt::format("Fig. 1({}), v' = {:g}: not drawn, {} holds no counts.csv (a run copied in with "
                      "--import may hold its summary.json only; its state is in the table).",
                      letter, r.config.drive.v_prime, fs::relative(r.out, dir).string()));
      continue;
    }
    const std::string stem = fmt::format("fig1{}_md_v{:g}", letter, r.config.drive.v_prime);
    doc.figure(counts_figure(dir, r.out / layout::kCounts.name, stem,
                             fmt::format("MD, phi_h = {:g}, v' = {:g}: {}", r.config.gas.phi_h, r.config.drive.v_prime,
                                         state_of(r)),
                             r.config.cell.K),
               fmt::format("Fig. 1({}). MD at v' = {:g}: {}.", letter, r.config.drive.v_prime, run_row_state(r)));
  }
  doc.table({"run", "state", "clustered fraction", "mean largest share", "cluster sequence"}, state_rows);
}

// Fig. 1(d): the phase diagrams of the MD and of the flux model, the cluster lifetimes, the
// ensembles and the undecided points.
void fig1d_section(Document& doc, const fs::path& dir, const ReproduceData& d) {
  const int md_done = complete_runs(d.md_grid);
  doc.heading(2, "Fig. 1(d): phase diagram", "fig1d");
  const auto md_pts = md_phase_points(d);
  std::vector<StatePoint> md_done_pts;
  for (const auto& p : md_pts)
    if (p.state != "pending") md_done_pts.push_back(p);
  doc.figure(phase_diagrams_figure(
                 dir, "fig1d_phase_diagrams", md_done_pts, d.flux_points, d.stability_points,
                 fmt::format("MD: {} of {} runs, t = {:g}", md_done, d.md_grid.size(), d.scale.md_grid.t_end),
                 fmt::format("flux model (deterministic), v' step {:g}", d.flux_v_step)),
             fmt::format("Fig. 1(d). States over the driving v' and the heavy fraction φ_h: the MD (left, {} of {} "
                         "runs complete, {}, t_end = {:g}) and the deterministic flux model (right). {}"
                         "Pale squares behind the flux model's states: where the homogeneous state is linearly "
                         "unstable (grey: to clustering, orange: to oscillation).",
                         md_done, d.md_grid.size(),
                         d.scale.md_grid.replicas > 1 ? fmt::format("{} replicas per point", d.scale.md_grid.replicas)
                                                      : std::string("one run per point"),
                         d.scale.md_grid.t_end,
                         d.scale.md_grid.replicas > 1
                             ? "Each MD point is a pie of its replicas' states; a black rim marks a significant "
                               "majority (its 95 % Wilson interval above 1/2). "
                             : "") +
                 (md_pts.size() > state_points(d.md_grid).size()
                      ? fmt::format(" The MD panel also holds the points of the three-state runs the grid lacks "
                                    "(φ_h = 0.2, {} replicas, t_end = {:g}).",
                                    d.scale.md_states.replicas, d.scale.md_states.t_end)
                      : std::string()));

  const auto ensembles = md_ensembles(d);
  doc.figure(lifetime_figure(dir, "fig1d_lifetimes", ensembles, "MD: mean cluster lifetime over all replicas"),
             "Fig. 1(d), second panel. The mean lifetime of the MD's clusters (from the first sample above f_c to the "
             "first below f_dissolve), estimated per point from the clusters of all its replicas: the exponential "
             "maximum-likelihood estimate with the clusters cut by the start or end of a run as censored (colour; "
             "where no cluster ended, its 95 % lower bound). A triangle marks a point where that lower bound is longer "
             "than a run: there \"ASY\" only says that no change was seen. A circle marks a point where no cluster "
             "ended but the bound is shorter than a run (a cluster that formed late and was cut by the run's end).");
  ensemble_table(doc, ensembles);
  undecided_section(doc, d);
}

// Fig. 3: the flux model's counts, deterministic and with noise.
void fig3_section(Document& doc, const fs::path& dir, const ReproduceData& d) {
  doc.heading(2, "Fig. 3: the flux model, deterministic and with noise", "fig3");
  doc.paragraph(d.fig3_choice);
  if (d.flux_det.complete) {
    doc.figure(counts_figure(dir, d.flux_det.out / layout::kCounts.name, "fig3a_flux_deterministic",
                             fmt::format("flux model, deterministic, v' = {:g}", d.flux_det.config.drive.v_prime),
                             d.flux_det.config.cell.K),
               fmt::format("Fig. 3(a). Deterministic flux model (RK4): {}; cluster sequence {}.",
                           run_row_state(d.flux_det), sequence_text(d.flux_det)));
  }
  if (!d.flux_noisy.empty() && d.flux_noisy.front().complete) {
    const auto& n = d.flux_noisy.front();
    doc.figure(
        counts_figure(dir, n.out / layout::kCounts.name, "fig3b_flux_noisy",
                      fmt::format("flux model with noise K = {:g}, seed {}", n.config.flux.noise_K, n.config.run.seed),
                      n.config.cell.K),
        fmt::format("Fig. 3(b). Flux model with white noise, K_i = {:g} (seed {}): {}; cluster sequence {}.",
                    n.config.flux.noise_K, n.config.run.seed, run_row_state(n), sequence_text(n)));
  }
}

// The clustering order of every oscillating run, MD and flux model, and the dwell times; returns
// the MD's pooled step statistics.
StepStats order_section(Document& doc, const fs::path& dir, const ReproduceData& d) {
  doc.heading(2, "Clustering order: MD, noisy and deterministic flux model", "order");
  doc.paragraph(
      "On a ring of three compartments each switch of the cluster is a step +1 or −1; a fixed cyclic order never "
      "reverses, a random one reverses half of the time. Dwell time: the time between successive switches.");
  std::vector<std::vector<std::string>> order_rows;
  std::vector<DwellSeries> dwell;
  const auto order_row = [&](const std::string& who, const RunResult& r) {
    const auto s = step_stats(steps_of(r));
    const auto dw = dwell_of(r);
    order_rows.push_back(
        {who, state_of(r), sequence_text(r, 30),
         s.pairs ? fmt::format("{}/{} = {:.2f}", s.reversals, s.pairs, double(s.reversals) / s.pairs) : "–",
         dw.empty()
             ? "–"
             : fmt::format("{:.0f}", std::accumulate(dw.begin(), dw.end(), 0.0) / static_cast<double>(dw.size()))});
  };
  DwellSeries md_dw{"MD (oscillating runs)", {}}, noisy_dw{"flux model with noise", {}},
      det_dw{"deterministic flux model", {}};
  for (const auto* r : all_md_runs(d)) {
    if (state_of(*r) != "OSC") continue;
    order_row(fmt::format("MD, φ_h = {:g}, v' = {:g}, t = {:g}", r->config.gas.phi_h, r->config.drive.v_prime,
                          r->config.run.t_end),
              *r);
    const auto dw = dwell_of(*r);
    md_dw.dwell.insert(md_dw.dwell.end(), dw.begin(), dw.end());
  }
  if (md_dw.dwell.empty() && oscillating_state_run(d)) order_row("MD (no run oscillates)", *oscillating_state_run(d));
  for (const auto& r : d.flux_noisy) {
    order_row(fmt::format("flux model, noise K = {:g}, seed {}", r.config.flux.noise_K, r.config.run.seed), r);
    const auto dw = dwell_of(r);
    noisy_dw.dwell.insert(noisy_dw.dwell.end(), dw.begin(), dw.end());
  }
  order_row("flux model, deterministic", d.flux_det);
  order_row("flux model, deterministic, reversed asymmetry", d.flux_reversed);
  det_dw.dwell = dwell_of(d.flux_det);
  doc.table({"run", "state", "cluster sequence", "reversals / step pairs", "mean dwell"}, order_rows);
  const auto ms = md_step_stats(d), ns = noisy_step_stats(d);
  doc.paragraph(
      fmt::format("Pooled: MD {} reversals in {} step pairs, noisy flux model {} in {}. Dwell times are drawn as "
                  "distributions of dwell / mean dwell, with the exponential law of memoryless hopping for comparison.",
                  ms.reversals, ms.pairs, ns.reversals, ns.pairs));
  order_tests(doc, d);
  doc.figure(dwell_figure(dir, "order_dwell_times", {md_dw, noisy_dw, det_dw}),
             "Dwell-time distributions. A deterministic cycle has one dwell time (a step at 1); random hopping "
             "between attractors gives a broad distribution.");
  return ms;
}

// Where the files are and how to redraw or re-run them.
void files_section(Document& doc, const ReproduceData& d) {
  const auto& base = base_config(d);
  doc.heading(2, "How this report was made", "files");
  doc.list(
      {"Every figure is a PNG with its SVG, its data (CSV) and the gnuplot script (or POV-Ray scene) that "
       "drew it, in `figures/`; re-draw one with `cd figures && gnuplot NAME.gp`.",
       "MD runs: `sweeps/md_states/` and `sweeps/md_phase_diagram/` (one directory per run, with its "
       "`config.toml`, `counts.csv`, `crossings.csv`, `profiles.csv`, `summary.json`); the plans in `plans/`.",
       "Flux-model runs: `flux/` (each with its `config.toml`; re-run one with `granclock flux "
       "flux/NAME/config.toml --out NEW`).",
       "Definitions (states, switches, dwell times, the cluster threshold f_c = " +
           fmt::format("{:g}", base.analysis.f_c) + "): the project's docs/MODEL.md and docs/RESULTS.md."});
}

}  // namespace

Document write_reproduce_report(const fs::path& dir, const ReproduceData& d) {
  fs::create_directories(dir / kFigureDir);
  Document doc("Irregular oscillation of a bidisperse granular gas in three cyclic compartments: a reproduction");
  introduction(doc, d);
  claims_section(doc, d);
  fig1_states_section(doc, dir, d);
  fig1d_section(doc, dir, d);
  fig2_section(doc, dir, d);
  fig3_section(doc, dir, d);
  const StepStats ms = order_section(doc, dir, d);
  attractors_section(doc, dir, d.attractors, ms.reversals, ms.pairs);
  beyond_section(doc, dir, d);
  window_noise_section(doc, d);
  measured_flux_section(doc, dir, d.measured_flux, md_ensembles(d));
  files_section(doc, d);
  write_file_atomic(dir / "report.md", doc.markdown());
  write_file_atomic(dir / "index.html", doc.html());
  return doc;
}

}  // namespace granclock::report
