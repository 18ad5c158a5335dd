// `granclock reproduce`: re-runs the paper's flux-model results and writes report.md with
// figures. (The MD part of the report arrives with the compartment cell, issue #4 part 2.)
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <map>
#include <thread>

#include "cli/Commands.hpp"
#include "flux/FluxRun.hpp"
#include "flux/Stability.hpp"
#include "io/OutputLayout.hpp"
#include "io/Plot.hpp"
#include "io/RunOutput.hpp"
#include "io/Summary.hpp"

namespace granclock::cli {

namespace {

namespace fs = std::filesystem;

struct ScanPoint {
  double phi_h, v_prime;
  analysis::ClusteringSummary summary;
};

// Deterministic flux model over a (phi_h, v') grid, on all cores; no files.
std::vector<ScanPoint> scan(const Config& base, const std::vector<double>& phis, const std::vector<double>& vs,
                            unsigned workers) {
  std::vector<ScanPoint> pts;
  for (double p : phis)
    for (double v : vs) pts.push_back({p, v, {}});
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < pts.size();) {
      Config c = base;
      c.gas.phi_h = pts[i].phi_h;
      c.drive.v_prime = pts[i].v_prime;
      pts[i].summary = analysis::analyse_clustering(flux::run_flux_model(c).counts, clustering_params(c));
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  return pts;
}

struct Window {
  double lo = 0, hi = 0;  // lowest and highest oscillating v' on the grid
  bool found = false;
};

Window osc_window(const std::vector<ScanPoint>& pts, double phi) {
  Window w;
  for (const auto& p : pts) {
    if (p.phi_h == phi && p.summary.state == analysis::State::OSC) {
      if (!w.found) w.lo = p.v_prime;
      w.hi = p.v_prime;
      w.found = true;
    }
  }
  return w;
}

std::string verdict(bool ok) {
  return ok ? "**reproduced**" : "**not reproduced**";
}

void plot_scan(const fs::path& dir, const std::vector<ScanPoint>& pts) {
  std::string data = "# phi_h v_prime state_code state switches\n";
  const std::map<analysis::State, int> code{
      {analysis::State::ASY, 0}, {analysis::State::HOM, 1}, {analysis::State::OSC, 2}, {analysis::State::Undecided, 3}};
  for (const auto& p : pts) {
    data += fmt::format("{} {} {} {} {}\n", p.phi_h, p.v_prime, code.at(p.summary.state),
                        analysis::to_string(p.summary.state), p.summary.switches);
  }
  write_file_atomic(dir / "scan.dat", data);
  std::string body =
      "set xlabel \"driving velocity v'\"\nset ylabel 'heavy fraction {/Symbol F}_h'\nset key outside right\n"
      "set yrange [0.05:0.65]\nset grid\n"
      "plot 'scan.dat' using ($3==0?$2:1/0):1 with points pt 5 ps 1.3 lc rgb 'black' title 'ASY', \\\n"
      "     '' using ($3==1?$2:1/0):1 with points pt 7 ps 1.3 lc rgb 'forest-green' title 'HOM', \\\n"
      "     '' using ($3==2?$2:1/0):1 with points pt 9 ps 1.6 lc rgb 'red' title 'OSC', \\\n"
      "     '' using ($3==3?$2:1/0):1 with points pt 6 ps 1.3 lc rgb 'gray50' title 'undecided'\n";
  const std::string script =
      "set terminal pngcairo size 1000,520 font 'Sans,11'\nset output 'phase_diagram.png'\n" + body +
      "set terminal svg size 1000,520 background rgb 'white'\nset output 'phase_diagram.svg'\n" + body;
  write_file_atomic(dir / "phase_diagram.gp", script);
  run_gnuplot(dir / "phase_diagram.gp");
}

}  // namespace

void register_reproduce_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("reproduce", "re-run the paper's flux-model results; write report.md and figures");
  auto out = std::make_shared<std::string>("out/reproduce");
  auto jobs = std::make_shared<unsigned>(std::max(1u, std::thread::hardware_concurrency()));
  auto scale = std::make_shared<std::string>("quick");
  cmd->add_option("--out,-o", *out, "report directory")->capture_default_str();
  cmd->add_option("--scale", *scale, "quick: v' scan step 0.05 (minutes); full: step 0.025")
      ->check(CLI::IsMember({"quick", "full"}))
      ->capture_default_str();
  cmd->add_option("-j,--jobs", *jobs, "worker threads for the scans")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1024u));
  cmd->callback([out, jobs, scale] {
    const auto t0 = std::chrono::steady_clock::now();
    const fs::path dir = *out;
    fs::create_directories(dir);
    const Config base;  // docs/MODEL.md defaults: K = 3 ring, N0 = 1600, e = e_w = 0.9, m_h/m_l = 8
    fmt::print("reproduce: scanning v' for phi_h = 0.1 ... 0.6 (deterministic flux model, {} workers)\n", *jobs);
    std::vector<double> vs;
    const int per_unit = *scale == "full" ? 40 : 20;  // v' grid step 0.025 or 0.05 over 0.3 .. 1.5
    for (int i = 0; i <= 12 * per_unit / 10; ++i) vs.push_back(0.3 + i / double(per_unit));
    const std::vector<double> phis{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
    const auto pts = scan(base, phis, vs, *jobs);
    plot_scan(dir, pts);

    const Window w2 = osc_window(pts, 0.2);
    if (!w2.found) throw std::runtime_error("no oscillating v' found at phi_h = 0.2: the report cannot be made");
    Config det = base;
    det.gas.phi_h = 0.2;
    det.drive.v_prime = std::round(20 * 0.5 * (w2.lo + w2.hi)) / 20;  // middle of the window, on a 0.05 grid
    fmt::print("reproduce: phi_h = 0.2 oscillates for v' in [{:.3f}, {:.3f}]; runs at v' = {}\n", w2.lo, w2.hi,
               det.drive.v_prime);
    const auto sd = run_flux_to_dir(det, dir / "fig3a_deterministic", true);
    Config rev = det;
    rev.flux.initial_asymmetry = -1;
    const auto sr = run_flux_to_dir(rev, dir / "deterministic_reversed", false);
    Config noisy = det;
    noisy.flux.noise_K = 2.8;
    // Seed 1 is Fig. 3(b); further seeds show that the irregularity is not one lucky realisation.
    std::vector<nlohmann::json> noisy_runs;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      Config c = noisy;
      c.run.seed = seed;
      noisy_runs.push_back(run_flux_to_dir(
          c, dir / (seed == 1 ? std::string("fig3b_noisy") : fmt::format("noisy_seed{}", seed)), seed == 1));
    }
    const auto& sn = noisy_runs.front();
    const auto stab = flux::homogeneous_stability(det);

    // ---- report.md
    auto rf = [](const nlohmann::json& j) {
      return j["reversal_fraction"].is_null() ? -1.0 : j["reversal_fraction"].get<double>();
    };
    auto steps_sign = [](const nlohmann::json& j) {
      int plus = 0, minus = 0;
      for (int s : j["steps"]) (s > 0 ? plus : minus)++;
      return std::pair{plus, minus};
    };
    const auto [dp, dm] = steps_sign(sd);
    const auto [rp, rm] = steps_sign(sr);
    const bool c1 = sd["state"] == "OSC" && sd["switches"].get<int>() >= 3 && rf(sd) == 0.0;
    const bool c2 = c1 && sr["state"] == "OSC" && rf(sr) == 0.0 && ((dp > 0) != (rp > 0)) && dm == 0 && rp == 0;
    double rsum = 0;
    bool all_irregular = true;
    std::string seed_rows;
    for (std::size_t i = 0; i < noisy_runs.size(); ++i) {
      const auto& j = noisy_runs[i];
      rsum += rf(j);
      all_irregular &= rf(j) > 0.2 && rf(j) < 0.8;  // a random order reverses half the time
      seed_rows += fmt::format(
          "| {} | {} | {} | {:.3f} | {} |\n", i + 1, j["state"].get<std::string>(), j["switches"].get<int>(), rf(j),
          j["mean_dwell"].is_null() ? "n/a" : fmt::format("{:.0f}", j["mean_dwell"].get<double>()));
    }
    const auto nrev = static_cast<double>(noisy_runs.size());
    std::string window_rows;
    std::vector<Window> wins;
    for (double p : phis) {
      wins.push_back(osc_window(pts, p));
      window_rows +=
          fmt::format("| {} | {} |\n", p,
                      wins.back().found ? fmt::format("{:.3f} – {:.3f}", wins.back().lo, wins.back().hi) : "none");
    }
    const bool c4 =
        wins[0].found && wins[1].found && wins[2].found && wins[1].lo < wins[0].lo && wins[2].lo < wins[1].lo;
    const bool c5 = !wins[4].found && !wins[5].found;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::string md = fmt::format(
        R"(# granclock reproduce — flux-model report

Paper: *Irregular Oscillation of Bi-disperse Granular Gas in Cyclic Three Compartments*, Chinese
Physics Letters. Model and units: `docs/MODEL.md` of the granclock sources, §1 and §5–6 (r = m_l = g = 1,
V = 2 v'). Cell: K = 3
ring, 60 × 60 compartments, window at h = 65, H = 6; N0 = 1600, m_h/m_l = 8, e = e_w = 0.9.
Every run below has its resolved `config.toml`; re-run one with `granclock flux DIR/config.toml --out NEW`.
Integration: RK4, dt = {dt}; noise: Euler–Maruyama on each directed window flux, K_i = 2.8.
Analysis (`docs/MODEL.md` §6): cluster threshold f_c = {fc}, transient t_skip = {tskip} skipped, t_end = {tend}.

The MD part of the paper (Figs. 1–2) needs the compartment cell in the event-driven engine
(issue #4 and its part 2) and is not in this report yet.

## Claims and findings

| # | paper's claim | found | verdict |
|---|---|---|---|
| 1 | deterministic flux model oscillates, clusters in a fixed cyclic order (Fig. 3a) | φ_h = 0.2, v' = {v}: {sd_state}, {sd_sw} switches, steps +1: {dp}, −1: {dm}, reversal fraction {sd_rf:.3f} | {v1} |
| 2 | the direction of the cycle is set by the initial (tiny) asymmetry | one light sphere moved to compartment 3 instead of 2: {sr_state}, steps +1: {rp}, −1: {rm} | {v2} |
| 3 | with white noise (K = 2.8) the order becomes irregular (Fig. 3b) | 5 seeds: mean reversal fraction {rmean:.3f} (ordered cycle: 0; random: 1/2) | {v3} |
| 4 | the OSC threshold in v' falls as φ_h grows over 0.1–0.3 | lowest oscillating v': {t1:.3f} (0.1), {t2:.3f} (0.2), {t3:.3f} (0.3) | {v4} |
| 5 | no oscillation for φ_h ≳ 0.5 | OSC points at φ_h = 0.5: {n5}, at 0.6: {n6} | {v5} |

Claims 4–5 are the paper's MD phase diagram (Fig. 1d); here they are tested on the flux model only.

## Oscillating window of the deterministic model

v' grid 0.3–1.5, step {vstep} (`scan.dat`, `--scale {scale}`); OSC = at least two switches after t_skip.
The lower edge depends on t_end: the cycle's period diverges there (docs/SWEEP.md has the
diagram over t = 2e6 … 1e7, whose lower edges lie up to 0.075 lower).

| φ_h | oscillating v' |
|---|---|
{window_rows}
![phase diagram of the flux model](phase_diagram.png)

Linear stability of the homogeneous state at φ_h = 0.2, v' = {v} (`granclock stability`):
prediction **{stab_pred}**, largest growth rate {stab_g:.3e}. The oscillation is not a Hopf
bifurcation of the homogeneous state: the homogeneous state is {stab_pred} here, and the cycle is a
relaxation oscillation through clustered states (light spheres leave first, heavy ones follow).

## Fig. 3(a): deterministic

![deterministic](fig3a_deterministic/counts.png)

Sequence of cluster compartments: `{sd_seq}`.

## Fig. 3(b): with noise K = 2.8

![noisy](fig3b_noisy/counts.png)

Sequence (seed 1): `{sn_seq}`.

| seed | state | switches | reversal fraction | mean dwell |
|---|---|---|---|---|
{seed_rows}
Wall time of this report: {secs:.0f} s (`granclock reproduce --out {out}`).
)",
        fmt::arg("dt", det.flux.dt), fmt::arg("fc", det.analysis.f_c), fmt::arg("tskip", det.run.t_skip),
        fmt::arg("tend", det.run.t_end), fmt::arg("v", det.drive.v_prime),
        fmt::arg("sd_state", sd["state"].get<std::string>()), fmt::arg("sd_sw", sd["switches"].get<int>()),
        fmt::arg("dp", dp), fmt::arg("dm", dm), fmt::arg("sd_rf", rf(sd)), fmt::arg("v1", verdict(c1)),
        fmt::arg("sr_state", sr["state"].get<std::string>()), fmt::arg("rp", rp), fmt::arg("rm", rm),
        fmt::arg("v2", verdict(c2)), fmt::arg("rmean", rsum / nrev), fmt::arg("v3", verdict(all_irregular)),
        fmt::arg("t1", wins[0].lo), fmt::arg("t2", wins[1].lo), fmt::arg("t3", wins[2].lo), fmt::arg("v4", verdict(c4)),
        fmt::arg("n5", std::count_if(pts.begin(), pts.end(),
                                     [](const ScanPoint& p) {
                                       return p.phi_h == 0.5 && p.summary.state == analysis::State::OSC;
                                     })),
        fmt::arg("n6", std::count_if(pts.begin(), pts.end(),
                                     [](const ScanPoint& p) {
                                       return p.phi_h == 0.6 && p.summary.state == analysis::State::OSC;
                                     })),
        fmt::arg("v5", verdict(c5)), fmt::arg("window_rows", window_rows), fmt::arg("stab_pred", stab.prediction),
        fmt::arg("stab_g", stab.growth_rate), fmt::arg("sd_seq", sd["sequence"].dump()),
        fmt::arg("sn_seq", sn["sequence"].dump()), fmt::arg("seed_rows", seed_rows), fmt::arg("secs", secs),
        fmt::arg("out", *out), fmt::arg("vstep", 1.0 / per_unit), fmt::arg("scale", *scale));
    write_file_atomic(dir / "report.md", md);
    fmt::print("reproduce: wrote {}/report.md ({:.0f} s)\n", dir.string(), secs);
  });
}

}  // namespace granclock::cli
