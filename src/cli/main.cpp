// granclock: compartmentalised granular gases (EDMD and flux model). See README.md.
#include <fmt/format.h>

#include <exception>

#include "cli/Commands.hpp"
#include "cli/Version.hpp"

// Only option registration (a programming error) and printing to a closed stderr can throw past the handlers.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  using namespace granclock;
  CLI::App app{"granclock: granular clock and Maxwell's demon in compartmentalised granular gases"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("granclock ") + version_text());
  cli::register_flux_command(app);
  cli::register_stability_command(app);
  cli::register_cycles_command(app);
  cli::register_hopping_command(app);
  cli::register_analyze_command(app);
  cli::register_window_noise_command(app);
  cli::register_flux_surface_command(app);
  cli::register_plot_command(app);
  cli::register_reproduce_command(app);
  cli::register_sweep_command(app);
  cli::register_md_command(app);
  cli::register_bench_command(app);
  cli::register_config_command(app);
  cli::register_view_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const ConfigError& e) {
    fmt::print(stderr, "granclock: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "granclock: run failed: {}\n", e.what());
    return 1;
  }
  return 0;
}
