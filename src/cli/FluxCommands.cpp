// `granclock flux` (run the flux model) and `granclock stability` (linear stability of HOM).
#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "cli/Commands.hpp"
#include "cli/ProgressLine.hpp"
#include "flux/FluxRun.hpp"
#include "flux/Stability.hpp"
#include "io/Plot.hpp"
#include "io/RunOutput.hpp"
#include "io/SummaryKeys.hpp"
#include "sweep/LocalRunner.hpp"

namespace granclock::cli {

nlohmann::json run_flux_to_dir(const Config& cfg, const std::filesystem::path& dir, bool plot, bool progress) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last = start;
  const double interval = cfg.md.progress_interval;
  ProgressLine line;
  bool estimated = false;
  flux::FluxProgress tell;
  if (progress) {
    tell = [&](double t, const flux::State& y) {
      const auto now = clock::now();
      const double wall = std::chrono::duration<double>(now - start).count();
      const double eta = t > 0 ? wall * (cfg.run.t_end - t) / t : std::nan("");
      // The cost of the whole run, once, when it is long: so that a run of a day can be stopped now.
      if (!estimated && wall >= 1.0 && t > 0) {
        estimated = true;
        if (eta > 600) line.note(fmt::format("flux: this run will take about {} more\n", sweep::duration_text(eta)));
      }
      if (interval <= 0 || std::chrono::duration<double>(now - last).count() < interval) return;
      last = now;
      std::string n_text;
      for (int s = 0; s < cfg.cell.K; ++s)
        n_text += fmt::format("{}{:.1f}+{:.1f}", s ? " " : "", y[static_cast<std::size_t>(s)],
                              y[static_cast<std::size_t>(cfg.cell.K + s)]);
      line.show(fmt::format("flux: t = {:.6g} / {:.6g} ({:.1f}%), ETA {}, N_l+N_h [{}]", t, cfg.run.t_end,
                            100.0 * t / cfg.run.t_end, sweep::duration_text(eta), n_text));
    };
  }
  const auto res = flux::run_flux_model(cfg, flux::make_flux_law(cfg), tell);
  line.close();
  auto summary = write_run_outputs(dir, cfg, res.counts, "flux:" + to_string(cfg.flux.law), flux_run_stats(res.stats));
  if (plot) {
    plot_counts(dir,
                fmt::format("flux model ({}), v'={}, phi_h={}, noise K={}", to_string(cfg.flux.law), cfg.drive.v_prime,
                            cfg.gas.phi_h, cfg.flux.noise_K),
                cfg.cell.K);
  }
  return summary;
}

void register_flux_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("flux", "integrate the flux model (deterministic or noisy)");
  auto opt = std::make_shared<RunOptions>();
  auto no_plot = std::make_shared<bool>(false);
  add_run_options(*cmd, *opt);
  auto force = std::make_shared<bool>(false);
  cmd->add_flag("--no-plot", *no_plot, "do not draw counts.png/svg");
  cmd->add_flag("--force", *force, "overwrite the outputs of a run already in --out DIR");
  cmd->callback([opt, no_plot, force] {
    const Config cfg = load_config(opt->source());
    refuse_used_out_dir(opt->out_dir, cfg, *force, false);
    const auto s = run_flux_to_dir(cfg, opt->out_dir, !*no_plot, true);
    fmt::print("{}: state {}, {} switches, sequence {}\n", opt->out_dir, s[summary_key::kState].get<std::string>(),
               s[summary_key::kSwitches].get<int>(), s[summary_key::kSequence].dump());
  });
}

void register_stability_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("stability", "linear stability of the homogeneous state of the flux model");
  auto opt = std::make_shared<RunOptions>();
  auto json = std::make_shared<bool>(false);
  add_run_options(*cmd, *opt, false);
  cmd->add_flag("--json", *json, "print JSON instead of text");
  cmd->callback([opt, json] {
    const Config cfg = load_config(opt->source());
    const auto r = flux::homogeneous_stability(cfg);
    nlohmann::json j{{"Nl", r.Nl},
                     {"Nh", r.Nh},
                     {"T", r.T},
                     {"G", {{r.G.ll, r.G.lh}, {r.G.hl, r.G.hh}}},
                     {"growth_rate", r.growth_rate},
                     {"oscillatory", r.oscillatory},
                     {"onset_period", r.onset_period},
                     {"prediction", r.prediction}};
    for (const auto& m : r.modes) {
      j["modes"].push_back({{"j", m.j},
                            {"laplacian", m.laplacian_eigenvalue},
                            {"re", m.eigenvalue.real()},
                            {"im", m.eigenvalue.imag()}});
    }
    if (*json) {
      fmt::print("{}\n", j.dump(2));
      return;
    }
    fmt::print("homogeneous state: N_l = {:.6g}, N_h = {:.6g} per compartment, T = {:.6g}\n", r.Nl, r.Nh, r.T);
    fmt::print("flux Jacobian G = dF_i/dN_j (T's dependence included):\n  [{:+.6e} {:+.6e}]\n  [{:+.6e} {:+.6e}]\n",
               r.G.ll, r.G.lh, r.G.hl, r.G.hh);
    fmt::print("eigenvalues of the system Jacobian J = -(L x G), Laplacian mode j:\n");
    for (const auto& m : r.modes) {
      fmt::print("  j={} lambda_L={:.4f}: {:+.6e} {:+.6e}i\n", m.j, m.laplacian_eigenvalue, m.eigenvalue.real(),
                 m.eigenvalue.imag());
    }
    fmt::print("prediction: {}", r.prediction);
    if (r.prediction == "oscillation") fmt::print(" (onset period {:.4g})", r.onset_period);
    fmt::print(" (max growth rate {:+.4e})\n", r.growth_rate);
  });
}

}  // namespace granclock::cli
