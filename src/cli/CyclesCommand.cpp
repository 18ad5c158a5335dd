// `granclock cycles`: the deterministic flux model's limit cycles (both directions), their Floquet
// multipliers, the largest Lyapunov exponent, and the continuation of the cycles in one key with
// the bifurcations at their ends (flux/Attractors.hpp, docs/MODEL.md §5.9). `granclock hopping`:
// the noisy model's hopping between the two cycles against K (flux/Hopping.hpp, §5.10).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "cli/Commands.hpp"
#include "flux/Attractors.hpp"
#include "flux/Hopping.hpp"
#include "io/OutputLayout.hpp"
#include "io/Summary.hpp"
#include "io/SummaryKeys.hpp"
#include "sweep/LocalRunner.hpp"

namespace granclock::cli {

namespace {

struct ContinueSpec {
  std::string key;
  double from = 0, to = 0;
};

ContinueSpec parse_continue(const std::string& text) {
  const auto a = text.find(':'), b = text.rfind(':');
  ContinueSpec s;
  try {
    if (a == std::string::npos || a == b) throw std::invalid_argument("form");
    s.key = text.substr(0, a);
    s.from = std::stod(text.substr(a + 1, b - a - 1));
    s.to = std::stod(text.substr(b + 1));
  } catch (const std::exception&) {
    throw ConfigError(fmt::format("--continue {}: expected KEY:FROM:TO, e.g. drive.v_prime:0.6:1.0", text));
  }
  if (!(s.from < s.to)) throw ConfigError(fmt::format("--continue {}: FROM must be below TO", text));
  return s;
}

std::string multipliers_text(const std::vector<std::complex<double>>& mu) {
  std::string s;
  for (const auto& m : mu) {
    s += fmt::format("{}{:.6g}{}", s.empty() ? "" : ", ", std::abs(m),
                     std::abs(m.imag()) > 1e-12 ? fmt::format(" (arg {:+.4f})", std::arg(m)) : std::string());
  }
  return s;
}

nlohmann::json cycle_json(const flux::FluxCycle& c) {
  nlohmann::json mu = nlohmann::json::array();
  for (const auto& m : c.orbit.multipliers) mu.push_back({{"re", m.real()}, {"im", m.imag()}, {"abs", std::abs(m)}});
  return {{"direction", c.direction},
          {"period", c.orbit.T},
          {"residual", c.orbit.residual},
          {"trivial_multiplier_error", std::abs(c.orbit.trivial_multiplier - 1.0)},
          {"multipliers", mu},
          {"stable", c.orbit.stable()},
          {"amplitude", c.amplitude}};
}

void write_paths(const std::filesystem::path& file, const flux::FluxAttractors& a, int K) {
  std::ofstream out(file);
  out << "direction,phase";
  for (const char* s : {"Nl", "Nh"})
    for (int k = 1; k <= K; ++k) out << ',' << s << '_' << k;
  out << '\n';
  for (const auto& c : a.cycles) {
    for (std::size_t i = 0; i < c.path.size(); ++i) {
      out << c.direction << ',' << fmt::format("{:.6f}", double(i) / double(c.path.size()));
      for (double v : c.path[i]) out << ',' << fmt::format("{:.9g}", v);
      out << '\n';
    }
  }
}

void write_branch(const std::filesystem::path& file, const flux::FluxCycleBranch& b) {
  std::ofstream out(file);
  out << b.key << ",period,size,stable,largest_multiplier\n";
  for (const auto& p : b.points) {
    const double mu = p.spectrum.empty() ? 0 : std::abs(p.spectrum.front());
    out << fmt::format("{:.9g},{:.9g},{:.6g},{},{:.9g}\n", p.p, p.T, p.size, p.unstable == 0 ? 1 : 0, mu);
  }
}

}  // namespace

void register_cycles_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("cycles",
                                 "limit cycles of the deterministic flux model: periods, Floquet multipliers, "
                                 "Lyapunov exponent, continuation and bifurcations");
  auto opt = std::make_shared<RunOptions>();
  add_run_options(*cmd, *opt, false);
  auto cont = std::make_shared<std::string>();
  auto lyapunov = std::make_shared<bool>(false);
  cmd->add_option("--continue", *cont,
                  "continue each cycle in KEY from FROM to TO (KEY:FROM:TO, e.g. drive.v_prime:0.6:1.0) and name "
                  "the bifurcations where the stable cycles end");
  auto period_max = std::make_shared<double>(0);
  cmd->add_option("--period-max", *period_max,
                  "--continue: stop a branch whose period exceeds this (default: 20 periods of the start)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--lyapunov", *lyapunov, "also the Lyapunov spectrum on the attractor (from flux.initial_asymmetry)");
  cmd->callback([opt, cont, lyapunov, period_max] {
    const Config cfg = load_config(opt->source());
    const std::optional<ContinueSpec> spec = cont->empty() ? std::nullopt : std::optional(parse_continue(*cont));
    const auto att = flux::find_flux_cycles(cfg);
    nlohmann::json j{{"v_prime", cfg.drive.v_prime}, {"phi_h", cfg.gas.phi_h}, {"cycles", nlohmann::json::array()}};
    fmt::print("flux model ({}), v' = {}, phi_h = {}: {} limit cycle(s)\n", to_string(cfg.flux.law), cfg.drive.v_prime,
               cfg.gas.phi_h, att.cycles.size());
    for (const auto& n : att.notes) fmt::print("  note: {}\n", n);
    for (const auto& c : att.cycles) {
      fmt::print("  {}: period {:.10g}, {}, amplitude {:.4f} of N0 (compartment 1), shooting residual {:.1e}\n",
                 c.direction, c.orbit.T, c.orbit.stable() ? "stable" : "unstable", c.amplitude, c.orbit.residual);
      fmt::print("    Floquet multipliers |mu|: {} (the trivial one: 1 {:+.1e})\n",
                 multipliers_text(c.orbit.multipliers), std::abs(c.orbit.trivial_multiplier) - 1.0);
      j["cycles"].push_back(cycle_json(c));
    }
    if (*lyapunov) {
      const double T = att.cycles.empty() ? 1e4 : att.cycles.front().orbit.T;
      const auto ly = flux::flux_lyapunov_over_periods(cfg, T);
      fmt::print(
          "  largest Lyapunov exponent on the attractor: {:+.3e} +- {:.1e} (over t = {:.4g}; next {:+.3e} +- {:.1e})\n",
          ly.largest(), ly.error(), ly.spectrum.time, ly.spectrum.exponents[1], ly.spectrum.errors[1]);
      j["lyapunov"] = {
          {"exponents", ly.spectrum.exponents}, {"errors", ly.spectrum.errors}, {"time", ly.spectrum.time}};
    }
    if (spec) {
      const auto hom = flux::homogeneous_bifurcations(cfg, spec->key, spec->from, spec->to);
      fmt::print("  homogeneous state over {} in [{}, {}]: {}\n", spec->key, spec->from, spec->to,
                 hom.empty() ? "no change of stability" : "");
      for (const auto& e : hom) {
        fmt::print("    {} at {} = {:.8g} (eigenvalue {:+.3e}{:+.3e}i; {} unstable directions after)\n", e.kind,
                   spec->key, e.at.p, e.critical.real(), e.critical.imag(), e.at.unstable);
        j["homogeneous"].push_back({{"kind", e.kind}, {"p", e.at.p}, {"unstable_after", e.at.unstable}});
      }
      const auto cluster = flux::continue_cluster_state(cfg, spec->key, spec->from, spec->to);
      fmt::print("  one-cluster state over {} in [{}, {}]: {}; {} points to {} = {:.8g}\n", spec->key, spec->from,
                 spec->to, cluster.note, cluster.branch.points.size(), spec->key,
                 cluster.branch.points.empty() ? std::nan("") : cluster.branch.points.back().p);
      nlohmann::json jc{{"found_at", cluster.p_found},
                        {"note", cluster.note},
                        {"events", nlohmann::json::array()},
                        {"fold", {{"p", cluster.p_fold}, {"state", cluster.fold_state}}}};
      for (const auto& e : cluster.branch.events) {
        fmt::print("    {} at {} = {:.8g} (eigenvalue {:+.3e}{:+.3e}i; {} unstable directions after)\n", e.kind,
                   spec->key, e.at.p, e.critical.real(), e.critical.imag(), e.at.unstable);
        jc["events"].push_back({{"kind", e.kind}, {"p", e.at.p}, {"unstable_after", e.at.unstable}});
      }
      for (const auto& pt : cluster.branch.points) {
        nlohmann::json re = nlohmann::json::array();
        for (const auto& ev : pt.spectrum) re.push_back({ev.real(), ev.imag()});
        jc["points"].push_back({{"p", pt.p}, {"unstable", pt.unstable}, {"eigenvalues", re}});
      }
      j["cluster"] = jc;
      for (const auto& c : att.cycles) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto b = flux::continue_flux_cycle(
            cfg, spec->key, spec->from, spec->to, c,
            [&](const flux::BranchPoint& p) {
              fmt::print(stderr, "cycles: {} {} = {:.6g}, period {:.6g}, size {:.3g}, {} ({:.0f} s)\n", c.direction,
                         spec->key, p.p, p.T, p.size, p.unstable == 0 ? "stable" : "unstable",
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            },
            *period_max);
        fmt::print("  {} continued in {} ({} points):\n", c.direction, spec->key, b.points.size());
        for (const auto* e : {&b.lower, &b.upper}) {
          fmt::print("    {} end: {} at {} = {:.6g}: {}\n", e == &b.lower ? "lower" : "upper", e->kind, spec->key, e->p,
                     e->evidence);
        }
        nlohmann::json jb{{"direction", c.direction}, {"key", spec->key}};
        for (const auto* e : {&b.lower, &b.upper}) {
          jb[e == &b.lower ? "lower" : "upper"] = {{"p", e->p}, {"kind", e->kind}, {"evidence", e->evidence}};
        }
        j["continuation"].push_back(jb);
        if (!opt->out_dir.empty()) {
          std::filesystem::create_directories(opt->out_dir);
          write_branch(std::filesystem::path(opt->out_dir) / fmt::format("branch_{}.csv", c.direction), b);
        }
      }
    }
    if (!opt->out_dir.empty()) {
      std::filesystem::create_directories(opt->out_dir);
      write_paths(std::filesystem::path(opt->out_dir) / "cycle_paths.csv", att, cfg.cell.K);
      std::ofstream(std::filesystem::path(opt->out_dir) / "cycles.json") << j.dump(2) << '\n';
    }
  });
}

namespace {

// The dwell times of MD runs (summary.json of each run directory), pooled.
std::vector<double> md_dwell_times(const std::vector<std::string>& dirs) {
  std::vector<double> all;
  for (const auto& d : dirs) {
    const auto file = std::filesystem::path(d) / layout::kSummary.name;
    std::ifstream in(file);
    nlohmann::json j;
    try {
      in >> j;
    } catch (const std::exception& e) {
      throw ConfigError(fmt::format("--md-runs: cannot read {} ({})", file.string(), e.what()));
    }
    if (!j.contains(summary_key::kDwellTimes) || !j[summary_key::kDwellTimes].is_array())
      throw ConfigError(fmt::format("--md-runs: {} has no dwell_times (not a run's summary)", file.string()));
    for (const auto& x : j[summary_key::kDwellTimes]) all.push_back(x.get<double>());
  }
  if (!dirs.empty() && all.empty()) throw ConfigError("--md-runs: the runs have no dwell times (no two switches)");
  return all;
}

// Mean with its 95 % normal interval, or "-".
std::string mean_text(const std::vector<double>& x) {
  if (x.size() < 2) return "-";
  double m = 0, ss = 0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  for (double v : x) ss += (v - m) * (v - m);
  const double half = 1.96 * std::sqrt(ss / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
  return fmt::format("{:.4g} +- {:.2g} ({})", m, half, x.size());
}

}  // namespace

void register_hopping_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("hopping",
                                 "the noisy flux model against K: reversal fraction and residence on one cycle "
                                 "before hopping to the other (several seeds per K)");
  auto opt = std::make_shared<RunOptions>();
  add_run_options(*cmd, *opt, false);
  auto Ks = std::make_shared<std::vector<double>>(std::vector<double>{0, 0.5, 1, 1.5, 2, 2.8, 4, 5});
  auto seeds = std::make_shared<int>(5);
  auto md = std::make_shared<std::string>();
  cmd->add_option("--K", *Ks, "noise amplitudes, comma-separated (default 0,0.5,1,1.5,2,2.8,4,5)")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seeds", *seeds, "runs per K (seeds run.seed, run.seed + 1, ...)")->check(CLI::Range(1, 1000));
  cmd->add_option("--md-reversals", *md,
                  "R/N: the MD's reversals among its step pairs; prints the K whose reversal fraction agrees");
  auto md_runs = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--md-runs", *md_runs,
                  "MD run directories (comma-separated): their dwell times (summary.json) against each K's, by a "
                  "two-sample Kolmogorov-Smirnov test; prints the K whose dwell distribution agrees")
      ->delimiter(',')
      ->check(CLI::ExistingDirectory);
  cmd->callback([opt, Ks, seeds, md, md_runs] {
    const Config cfg = load_config(opt->source());
    int md_r = -1, md_n = 0;
    if (!md->empty()) {
      const auto slash = md->find('/');
      try {
        if (slash == std::string::npos) throw std::invalid_argument("form");
        md_r = std::stoi(md->substr(0, slash));
        md_n = std::stoi(md->substr(slash + 1));
      } catch (const std::exception&) {
        md_n = 0;
      }
      if (md_n <= 0 || md_r < 0 || md_r > md_n)
        throw ConfigError(fmt::format("--md-reversals {}: expected R/N with 0 <= R <= N, N > 0 (e.g. 24/48)", *md));
    }
    const std::vector<double> md_dwells = md_dwell_times(*md_runs);
    const auto map = flux::hopping_map(cfg, *Ks, *seeds, clustering_params(cfg), sweep::available_cpus());
    fmt::print("noisy flux model, v' = {}, phi_h = {}, t = {:g} (skip {:g}), {} seeds per K\n", cfg.drive.v_prime,
               cfg.gas.phi_h, cfg.run.t_end, cfg.run.t_skip, *seeds);
    fmt::print("{:>5} {:>8} {:>11} {:>22} {:>28} {:>14} {:>22}\n", "K", "switches", "step pairs", "reversal fraction",
               "mean residence on a cycle", "exponential p", "mean dwell");
    const double md_f = md_n > 0 ? double(md_r) / md_n : 0;
    std::vector<double> agree, dwell_agree;
    std::string ks_lines;
    for (const auto& p : map) {
      const auto& r = p.residence;
      fmt::print("{:>5g} {:>8} {:>11} {:>22} {:>28} {:>14} {:>22}\n", p.K, p.pooled.switches, p.pooled.step_pairs,
                 p.pooled.step_pairs
                     ? fmt::format("{:.3f} [{:.3f}, {:.3f}]", p.reversal_fraction, p.reversal_ci.lo, p.reversal_ci.hi)
                     : std::string("-"),
                 r.completed
                     ? fmt::format("{:.4g} [{:.4g}, {:.4g}] ({}+{})", r.mean, r.ci.lo, r.ci.hi, r.completed, r.censored)
                     : fmt::format("> {:.4g} (0+{})", r.ci.lo, r.censored),
                 std::isnan(p.exponential.p_value) ? std::string("-") : fmt::format("{:.3f}", p.exponential.p_value),
                 mean_text(p.pooled.dwells));
      if (!md_dwells.empty() && !p.pooled.dwells.empty()) {
        const auto ks = analysis::ks_two_sample(md_dwells, p.pooled.dwells);
        ks_lines += fmt::format("  K = {:g}: D = {:.3f}, p = {:.3f} ({} against {} dwells)\n", p.K, ks.D, ks.p_value,
                                ks.n, ks.m);
        if (ks.p_value > 0.05) dwell_agree.push_back(p.K);
      }
      if (md_n > 0 && p.pooled.step_pairs > 0) {
        // Two-proportion z test, pooled variance: |z| < 2 agrees.
        const double n1 = md_n, n2 = p.pooled.step_pairs, pool = (md_r + p.pooled.reversals) / (n1 + n2);
        const double se = std::sqrt(pool * (1 - pool) * (1 / n1 + 1 / n2));
        if (se == 0 ? md_f == p.reversal_fraction : std::abs(md_f - p.reversal_fraction) / se < 2) agree.push_back(p.K);
      }
    }
    if (md_n > 0) {
      std::string ks;
      for (double k : agree) ks += fmt::format("{}{:g}", ks.empty() ? "" : ", ", k);
      fmt::print("MD reversal fraction {}/{} = {:.3f}: agrees (two-proportion |z| < 2) at K = {}\n", md_r, md_n, md_f,
                 ks.empty() ? "none of these" : ks);
    }
    if (!md_runs->empty()) {
      std::string ks;
      for (double k : dwell_agree) ks += fmt::format("{}{:g}", ks.empty() ? "" : ", ", k);
      fmt::print(
          "MD dwell times ({} from {} runs, mean {}) against each K (two-sample Kolmogorov-Smirnov):\n{}"
          "agrees (p > 0.05) at K = {}\n",
          md_dwells.size(), md_runs->size(), mean_text(md_dwells), ks_lines, ks.empty() ? "none of these" : ks);
    }
  });
}

}  // namespace granclock::cli
